#!/usr/bin/python3
"""Measures toptrace on this machine and prints one table (bench/run calls this; see
docs/performance.md). Timings are medians of --runs runs; competing jobs (toptrace against the
matplotlib peer, PNG sequences against MP4) alternate run by run so that both see the same load.
"""
import argparse
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "scenes" / "awakened_n10.toml"
SIZES = [("720p", 1280, 720), ("1080p", 1920, 1080), ("4K", 3840, 2160)]
STAGES = [("simulate", "simulate"), ("compose frame", "compose"), ("render", "render"),
          ("resolve", "resolve"), ("read-back", "read_back"), ("convert", "convert"),
          ("encode", "encode"), ("PNG (encode + write, one thread)", "png")]


def log(text):
    print(text, file=sys.stderr, flush=True)


def timed(cmd, cwd=None):
    """Runs cmd under /usr/bin/time: (wall s, peak MB). Raises on failure."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as t:
        full = ["/usr/bin/time", "-f", "%e %M", "-o", t.name] + [str(c) for c in cmd]
        proc = subprocess.run(full, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                              text=True)
        if proc.returncode != 0:
            raise RuntimeError(f"{' '.join(map(str, cmd))} failed:\n{proc.stderr}")
        wall, kb = t.read().split()[-2:]
        return float(wall), float(kb) / 1024


def median(values):
    return statistics.median(values) if values else math.nan


class Bench:
    def __init__(self, build, runs, quick):
        self.build, self.runs, self.quick = build, runs, quick
        self.toptrace = build / "toptrace"
        self.tmp = Path(tempfile.mkdtemp(prefix="toptrace-bench-"))

    def render(self, w, h, frames, out_flag, name):
        """toptrace render of `frames` frames at 60 fps: (wall s, peak MB)."""
        out = self.tmp / name
        if out.is_dir():
            shutil.rmtree(out)
        duration = (frames - 1) / 60
        return timed([self.toptrace, "render", SCENE, out_flag, out, "--fps", "60", "--speed", "1",
                      "--duration", f"{duration:.6f}", "--size", f"{w}x{h}", "-q"])

    # -- per stage -------------------------------------------------------------------------
    def stages(self):
        rows = {}
        for label, w, h in SIZES:
            frames = 30 if self.quick else (30 if w > 2000 else 120)
            runs = []
            for _ in range(self.runs):
                out = subprocess.run([self.build / "bench" / "app" / "bench_stages", "--size",
                                      f"{w}x{h}", "--frames", str(frames), "--scene", SCENE],
                                     check=True, capture_output=True, text=True).stdout
                runs.append(json.loads(out))
            rows[label] = {key: median([r["ms_per_frame"][key] for r in runs]) for _, key in STAGES}
            rows[label]["frames"] = frames
            log(f"stages {label}: " + ", ".join(f"{k} {v:.2f}" for k, v in rows[label].items()))
        return rows

    # -- end to end ------------------------------------------------------------------------
    def end_to_end(self):
        rows = {}
        for label, w, h in SIZES:
            frames = 60 if (w > 2000 or self.quick) else 601
            walls, peaks = [], []
            for _ in range(self.runs):
                wall, peak = self.render(w, h, frames, "--mp4", "e2e.mp4")
                walls.append(wall)
                peaks.append(peak)
            rows[label] = {"frames": frames, "fps": frames / median(walls), "peak": median(peaks)}
            log(f"end to end {label}: {rows[label]}")
        return rows

    def png_vs_mp4(self):
        frames = 60 if self.quick else 300
        png, mp4, png_peak = [], [], []
        for _ in range(self.runs):  # alternating
            wall, peak = self.render(1280, 720, frames, "--frames", "png")
            png.append(wall)
            png_peak.append(peak)
            mp4.append(self.render(1280, 720, frames, "--mp4", "png-vs.mp4")[0])
        result = {"frames": frames, "png_fps": frames / median(png), "mp4_fps": frames / median(mp4),
                  "ratio": median(png) / median(mp4), "png_peak": median(png_peak)}
        log(f"PNG vs MP4: {result}")
        return result

    # -- the figure set --------------------------------------------------------------------
    def figures(self):
        help_text = subprocess.run([self.toptrace, "figures", "--help"], capture_output=True,
                                   text=True)
        # CLI11 answers --help for an unknown word with the main help: look for the command's own.
        if help_text.returncode != 0 or not re.search(r"Usage: \S+ figures", help_text.stdout):
            return None
        walls = []
        for i in range(self.runs):
            out = self.tmp / f"figures{i}"
            shutil.rmtree(out, ignore_errors=True)  # a second call (compare_builds.py) starts clean
            out.mkdir()
            cmd = [self.toptrace, "figures", "-o", out, "--quiet", "--scenes",
                   ROOT / "scenes" / "paper"]
            walls.append(timed(cmd, cwd=out)[0])
        return median(walls)

    # -- the matplotlib peer ---------------------------------------------------------------
    def peer(self):
        duration = 1 if self.quick else 5
        ours, theirs = [], []
        for i in range(self.runs):  # alternating
            ours.append(timed([self.toptrace, "render", SCENE, "--mp4", self.tmp / "ours.mp4",
                               "--fps", "60", "--speed", "1", "--duration", str(duration),
                               "--size", "1280x720", "-q"])[0])
            theirs.append(timed(["/usr/bin/python3", ROOT / "bench" / "peer" / "matplotlib_top.py",
                                 SCENE, self.tmp / "peer.mp4", "--size", "1280x720", "--fps", "60",
                                 "--duration", str(duration)])[0])
            log(f"peer run {i}: toptrace {ours[-1]:.2f} s, matplotlib {theirs[-1]:.2f} s")
        return {"duration": duration, "frames": round(duration * 60) + 1, "toptrace": median(ours),
                "matplotlib": median(theirs), "ratio": median(theirs) / median(ours)}

    # -- start-up ---------------------------------------------------------------------------
    def startup(self, toptrace=None):
        """The commands that draw nothing, and --version (which loads the drawing module to name the
        libraries' versions), whole processes: {command: (median wall ms, median peak MB, shared
        libraries loaded)}. Wall from runs of the bare command, peak resident memory
        from runs under /usr/bin/time -f %M, alternating; at least 20 of each."""
        toptrace = toptrace or self.toptrace
        runs = max(20, self.runs)
        out = self.tmp / "startup.json"
        commands = {"--help": ["--help"],
                    "--version": ["--version"],
                    "check": ["check", ROOT / "scenes" / "sleeping.toml"],
                    "simulate": ["simulate", ROOT / "scenes" / "sleeping.toml", "--duration",
                                 "0.1", "-o", out.with_suffix(".csv")],
                    "table1": ["table1", "-o", out]}
        rows = {}
        for name, args in commands.items():
            cmd = [str(toptrace)] + [str(a) for a in args]
            walls, peaks = [], []
            for _ in range(runs):
                t0 = time.perf_counter()
                subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
                walls.append((time.perf_counter() - t0) * 1000)
                with tempfile.NamedTemporaryFile("r", suffix=".time") as t:
                    subprocess.run(["/usr/bin/time", "-f", "%M", "-o", t.name] + cmd, check=True,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                    peaks.append(float(t.read().split()[-1]) / 1024)
            ld = subprocess.run(cmd, env=dict(os.environ, LD_DEBUG="libs"), check=True,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True).stderr
            libraries = len(set(re.findall(r"calling init: (\S+)", ld)))
            rows[name] = (median(walls), median(peaks), libraries)
            log(f"start-up {name}: {rows[name][0]:.1f} ms, {rows[name][1]:.1f} MB, "
                f"{libraries} shared libraries")
        rows["runs"] = runs
        return rows

    # -- integrators -----------------------------------------------------------------------
    def work_precision(self):
        ours = subprocess.run([self.build / "bench" / "physics" / "work_precision"], check=True,
                              capture_output=True, text=True).stdout
        scipy = subprocess.run(["/usr/bin/python3",
                                ROOT / "bench" / "peer" / "scipy_work_precision.py"],
                               input=ours, check=True, capture_output=True, text=True).stdout
        runs = json.loads(ours)["runs"] + json.loads(scipy)["runs"]
        methods = {}
        for r in runs:
            methods.setdefault(r["method"], []).append(r)
        return methods


def at_error(points, target):
    """(rhs, ms) at `target` error, by log-log interpolation between the two runs that bracket
    it (runs ordered by work); None when no two runs do."""
    pts = sorted((p for p in points if p["error"] > 0), key=lambda p: p["rhs"])
    for a, b in zip(pts, pts[1:]):
        if (a["error"] - target) * (b["error"] - target) <= 0 and a["error"] != b["error"]:
            f = (math.log(target) - math.log(a["error"])) / (math.log(b["error"]) - math.log(a["error"]))
            lerp = lambda x, y: math.exp(math.log(x) + f * (math.log(y) - math.log(x)))  # noqa: E731
            return lerp(a["rhs"], b["rhs"]), lerp(max(a["ms"], 1e-3), max(b["ms"], 1e-3))
    return None


def machine():
    cpu = "unknown CPU"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    mem = int(re.search(r"MemTotal:\s+(\d+)", Path("/proc/meminfo").read_text()).group(1))
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip() or "?"
    return (f"{cpu}, {os.cpu_count()} cores, {mem / 1024 / 1024:.0f} GiB, "
            f"{platform.system()} {platform.release()}, toptrace {commit}")


def startup_rows(startup):
    """The start-up rows: each command's wall ms, peak MB and shared libraries loaded (in the
    three value columns)."""
    if startup is None:
        return []
    out = [f"| **start-up, whole process** (median of {startup['runs']}): wall, peak resident "
           "memory, shared libraries loaded | | | |"]
    for name, row in startup.items():
        if name != "runs":
            out.append(f"| `toptrace {name}` | {row[0]:.1f} ms | {row[1]:.1f} MB | {row[2]} |")
    return out


def table(stages, e2e, png, figures, peer, wp, load, runs, startup=None):
    def cells(values):
        return " | ".join(values)

    def fmt(x, digits=1):
        return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"

    heads = [label for label, _, _ in SIZES]
    out = [f"| measure (median of {runs}) | {cells(heads)} |", "|---|---|---|---|",
           f"| **per frame, ms, each stage alone** ({', '.join(str(stages[h]['frames']) for h in heads)} frames) | | | |"]
    for name, key in STAGES:
        out.append(f"| {name} | {cells(fmt(stages[h][key], 2) for h in heads)} |")
    out.append(f"| **end to end: `toptrace render --mp4`** ({', '.join(str(e2e[h]['frames']) for h in heads)} frames, 60 fps) | | | |")
    out.append(f"| fps, whole process | {cells(fmt(e2e[h]['fps']) for h in heads)} |")
    out.append(f"| peak resident memory, MB | {cells(fmt(e2e[h]['peak'], 0) for h in heads)} |")
    out.append(f"| **PNG sequence (`--frames`), {png['frames']} frames** | | | |")
    out.append(f"| fps, and its time / the same as MP4 | {fmt(png['png_fps'])} fps, "
               f"{fmt(png['ratio'], 2)}× the MP4 ({fmt(png['mp4_fps'])} fps) | | |")
    out.append(f"| peak resident memory, MB | {fmt(png['png_peak'], 0)} | | |")
    out.append(f"| **the figure set (`toptrace figures`)**, wall s | "
               f"{'not built' if figures is None else fmt(figures, 2)} | | |")
    out.append(f"| **the matplotlib way** (SciPy + mplot3d + FFMpegWriter), {peer['frames']} frames 720p60 "
               f"| toptrace {fmt(peer['toptrace'], 2)} s, matplotlib {fmt(peer['matplotlib'], 2)} s: "
               f"toptrace {fmt(peer['ratio'])}× faster | | |")
    targets = [1e-6, 1e-8, 1e-10]
    out.append("| **work–precision**, horizontal top (an23) to 5 s: RHS evaluations (ms) at error "
               f"| {cells(f'{t:.0e}' for t in targets)} |")
    for method, points in wp.items():
        vals = []
        for t in targets:
            hit = at_error(points, t)
            vals.append("—" if hit is None else f"{hit[0]:,.0f} ({hit[1]:.1f})")
        out.append(f"| {method} | {cells(vals)} |")
    out += startup_rows(startup)
    out.append(f"| load average before / after | {load[0]} / {load[1]} | | |")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--build", type=Path, default=ROOT / "build")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="fewer frames (checks the script)")
    ap.add_argument("--startup-only", action="store_true",
                    help="only the start-up rows (--help, --version, check, simulate, table1)")
    ap.add_argument("--toptrace", type=Path, help="with --startup-only: this executable "
                    "instead of BUILD/toptrace (e.g. an older one, to compare)")
    args = ap.parse_args()
    bench = Bench(args.build.resolve(), args.runs, args.quick)
    if args.startup_only:
        try:
            rows = bench.startup(args.toptrace)
        finally:
            shutil.rmtree(bench.tmp, ignore_errors=True)
        print(f"toptrace start-up — {machine()}\n")
        print("| command | wall, ms | peak resident memory, MB | shared libraries loaded |")
        print("|---|---|---|---|")
        for name, row in rows.items():
            if name != "runs":
                print(f"| `toptrace {name}` | {row[0]:.1f} | {row[1]:.1f} | {row[2]} |")
        return
    load_before = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    started = time.time()
    try:
        stages = bench.stages()
        e2e = bench.end_to_end()
        png = bench.png_vs_mp4()
        figures = bench.figures()
        peer = bench.peer()
        wp = bench.work_precision()
        startup = bench.startup()
    finally:
        shutil.rmtree(bench.tmp, ignore_errors=True)
    load_after = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    print(f"toptrace benchmark — {machine()} — {time.time() - started:.0f} s\n")
    print(table(stages, e2e, png, figures, peer, wp, (load_before, load_after), args.runs,
                startup))


if __name__ == "__main__":
    main()
