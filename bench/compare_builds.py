#!/usr/bin/python3
"""Two builds of toptrace measured in alternation on the rows a refactoring must not slow: the
start-up of the commands that draw nothing, `render --mp4` end to end at 720p, 1080p and 4K (the
frames bench/run's end-to-end rows use), and the paper's figure set. Each round runs every row
with build A, then with build B (the order swapped every other round), so both see the same load;
the table gives each row's median, its spread (min–max) and the ratio B / A of the medians.
  bench/compare_builds.py A/toptrace B/toptrace [--rounds N] [--quick]
Each executable must have its drawing module beside it (toptrace-draw.so), as a build folder does.
The measurements are bench/run's own (measure.py's Bench), one run of each per round.
"""
import argparse
import shutil
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from measure import SIZES, Bench, log  # noqa: E402

STARTUP = ["--help", "check", "table1"]  # of Bench.startup's commands


def measurements(quick):
    """(function(bench) -> {row name: value}, {row name: unit}): one run of each for one build;
    the start-up rows come from one Bench.startup call."""
    units = {f"start-up `toptrace {name}`": "ms" for name in STARTUP}
    steps = [lambda bench: {f"start-up `toptrace {name}`": row[0]
                            for name, row in bench.startup().items() if name in STARTUP}]
    for label, w, h in SIZES:
        frames = 30 if quick else (60 if w > 2000 else 601)
        name = f"`render --mp4` {label}, {frames} frames"
        units[name] = "s"
        steps.append(lambda bench, w=w, h=h, frames=frames, name=name:
                     {name: bench.render(w, h, frames, "--mp4", "e2e.mp4")[0]})
    if not quick:
        units["`figures` (the paper's set)"] = "s"
        steps.append(lambda bench: {"`figures` (the paper's set)": bench.figures()})
    return steps, units


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("a", type=Path, help="build A's toptrace (before)")
    ap.add_argument("b", type=Path, help="build B's toptrace (after)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="few frames, no figure set (checks it)")
    args = ap.parse_args()
    # Bench runs BUILD/toptrace: the folder of each executable is its "build".
    benches = {which: Bench(exe.resolve().parent, 1, args.quick)
               for which, exe in (("a", args.a), ("b", args.b))}
    steps, units = measurements(args.quick)
    values = {(name, which): [] for name in units for which in "ab"}
    load_before = Path("/proc/loadavg").read_text().split()[:3]
    try:
        for r in range(args.rounds):
            order = "ab" if r % 2 == 0 else "ba"
            for step in steps:
                for which in order:
                    for name, value in step(benches[which]).items():
                        values[(name, which)].append(value)
            for name, unit in units.items():
                log(f"round {r + 1} {name}: A {values[(name, 'a')][-1]:.3f}, "
                    f"B {values[(name, 'b')][-1]:.3f} {unit}")
    finally:
        for bench in benches.values():
            shutil.rmtree(bench.tmp, ignore_errors=True)
    load_after = Path("/proc/loadavg").read_text().split()[:3]
    print(f"| row (median of {args.rounds}, alternated; min–max) | A: {args.a} | B: {args.b} | B / A |")
    print("|---|---|---|---|")
    for name, unit in units.items():
        a, b = values[(name, "a")], values[(name, "b")]
        ma, mb = statistics.median(a), statistics.median(b)
        digits = 1 if unit == "ms" else 2
        print(f"| {name}, {unit} | {ma:.{digits}f} ({min(a):.{digits}f}–{max(a):.{digits}f}) | "
              f"{mb:.{digits}f} ({min(b):.{digits}f}–{max(b):.{digits}f}) | {mb / ma:.3f} |")
    print(f"| load average before / after | {' '.join(load_before)} | {' '.join(load_after)} | |")


if __name__ == "__main__":
    main()
