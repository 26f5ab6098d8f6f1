#!/usr/bin/python3
"""Two builds of toptrace measured in alternation on the rows a refactoring must not slow: the
start-up of the commands that draw nothing, `render --mp4` end to end at 720p, 1080p and 4K (the
frames bench/run's end-to-end rows use), and the paper's figure set. Each round runs every row
with build A, then with build B (the order swapped every other round), so both see the same load;
the table gives each row's median, its spread (min–max) and the ratio B / A of the medians.
  bench/compare_builds.py A/toptrace B/toptrace [--rounds N] [--quick]
Each executable must have its drawing module beside it (toptrace-draw.so), as a build folder does.
"""
import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from measure import ROOT, SCENE, SIZES, log, timed  # noqa: E402

STARTUP = {"--help": ["--help"],
           "check": ["check", ROOT / "scenes" / "sleeping.toml"],
           "table1": ["table1", "-o", "{tmp}/table1.md"]}


def startup_ms(exe, args, tmp, runs=20):
    """Median wall ms of `runs` bare runs."""
    cmd = [str(exe)] + [str(a).format(tmp=tmp) for a in args]
    walls = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        walls.append((time.perf_counter() - t0) * 1000)
    return statistics.median(walls)


def render_s(exe, w, h, frames, tmp):
    duration = (frames - 1) / 60
    return timed([exe, "render", SCENE, "--mp4", Path(tmp) / "e2e.mp4", "--fps", "60", "--speed",
                  "1", "--duration", f"{duration:.6f}", "--size", f"{w}x{h}", "-q"])[0]


def figures_s(exe, tmp, round_no):
    out = Path(tmp) / f"figures{round_no}"
    out.mkdir()
    wall = timed([exe, "figures", "-o", out, "--quiet", "--scenes", ROOT / "scenes" / "paper"],
                 cwd=out)[0]
    subprocess.run(["rm", "-rf", str(out)], check=True)
    return wall


def rows(quick):
    """(name, unit, function(exe, tmp, round))."""
    out = [(f"start-up `toptrace {name}`", "ms",
            lambda exe, tmp, r, args=args: startup_ms(exe, args, tmp, 5 if quick else 20))
           for name, args in STARTUP.items()]
    for label, w, h in SIZES:
        frames = 30 if quick else (60 if w > 2000 else 601)
        out.append((f"`render --mp4` {label}, {frames} frames", "s",
                    lambda exe, tmp, r, w=w, h=h, frames=frames: render_s(exe, w, h, frames, tmp)))
    if not quick:
        out.append(("`figures` (the paper's set)", "s", figures_s))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("a", type=Path, help="build A's toptrace (before)")
    ap.add_argument("b", type=Path, help="build B's toptrace (after)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="few frames, no figure set (checks it)")
    args = ap.parse_args()
    measures = rows(args.quick)
    values = {(name, which): [] for name, _, _ in measures for which in "ab"}
    load_before = Path("/proc/loadavg").read_text().split()[:3]
    with tempfile.TemporaryDirectory(prefix="toptrace-compare-") as tmp:
        for r in range(args.rounds):
            order = "ab" if r % 2 == 0 else "ba"
            for name, unit, measure in measures:
                for which in order:
                    exe = args.a if which == "a" else args.b
                    values[(name, which)].append(measure(exe.resolve(), tmp, r))
                log(f"round {r + 1} {name}: A {values[(name, 'a')][-1]:.3f}, "
                    f"B {values[(name, 'b')][-1]:.3f} {unit}")
    load_after = Path("/proc/loadavg").read_text().split()[:3]
    print(f"| row (median of {args.rounds}, alternated; min–max) | A: {args.a} | B: {args.b} | B / A |")
    print("|---|---|---|---|")
    for name, unit, _ in measures:
        a, b = values[(name, "a")], values[(name, "b")]
        ma, mb = statistics.median(a), statistics.median(b)
        digits = 1 if unit == "ms" else 2
        print(f"| {name}, {unit} | {ma:.{digits}f} ({min(a):.{digits}f}–{max(a):.{digits}f}) | "
              f"{mb:.{digits}f} ({min(b):.{digits}f}–{max(b):.{digits}f}) | {mb / ma:.3f} |")
    print(f"| load average before / after | {' '.join(load_before)} | {' '.join(load_after)} | |")


if __name__ == "__main__":
    main()
