#!/usr/bin/env bash
# Builds a libFuzzer target with Debian's clang into build-fuzz/ and runs it for SECONDS.
#   scripts/fuzz.sh scene       [SECONDS] [libFuzzer flags...]  the scene loader and validator
#   scripts/fuzz.sh png         [SECONDS] [libFuzzer flags...]  the PNG reader of `toptrace hash`
#   scripts/fuzz.sh library     [SECONDS] [libFuzzer flags...]  a hash library's JSON
#   scripts/fuzz.sh result      [SECONDS] [libFuzzer flags...]  a sweep job's result.json
#   scripts/fuzz.sh sweep       [SECONDS] [libFuzzer flags...]  a sweep file and its jobs' scenes
#   scripts/fuzz.sh segment_tag [SECONDS] [libFuzzer flags...]  a segment MP4's tag
#   scripts/fuzz.sh plot_ticks  [SECONDS] [libFuzzer flags...]  a plot's axis ranges and ticks
#   scripts/fuzz.sh figures_toml [SECONDS] [libFuzzer flags...] a figure set's figures.toml
#   scripts/fuzz.sh figure_scene [SECONDS] [libFuzzer flags...] a figure set's scene: caption,
#                                                               [figure], markup, variants
# SECONDS defaults to 600. The working corpus (build-fuzz/corpus-TARGET/) grows across runs; it is
# seeded from the shipped scenes (or fuzz/png_seeds/) and tests/fuzz/TARGET/. An input that
# crashes, hangs (> 10 s), leaks or trips a sanitizer is written to tests/fuzz/TARGET/crashes/:
# fix the bug and commit the file, which tests/fuzz replays in every normal build. At the end the
# corpus is merged into the small committed one, tests/fuzz/TARGET/corpus/ (only inputs that add
# coverage). The statistics line is what docs/robustness.md quotes.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
target="${1:-}"
layers="util;options;physics;scene;media"  # what the readers stand on (no drawing, mostly)
seconds="${2:-600}"
[ $# -gt 0 ] && shift
[ $# -gt 0 ] && shift
case "$target" in
  scene)
    seeds=("$here/scenes" "$here/tests/golden/scenes")
    limits=()
    ;;
  png)
    seeds=("$here/fuzz/png_seeds")  # every colour type, depth, interlace (make_png_seeds.py)
    limits=(-max_len=4096)
    ;;
  library)
    seeds=("$here/fuzz/library_seeds")  # versions 1 and 2
    limits=(-max_len=8192)
    # The hash library's reader is in the regression layer, which stands on render and media.
    layers="util;options;physics;plot;viz;scene;render;media;regression"
    ;;
  result)
    seeds=("$here/fuzz/result_seeds")
    limits=(-max_len=4096)
    ;;
  sweep)
    seeds=("$here/fuzz/sweep_seeds")  # product, zip, tables made by the sweep
    limits=(-max_len=2048)
    ;;
  segment_tag)
    seeds=("$here/fuzz/segment_tag_seeds")
    limits=(-max_len=256)
    ;;
  plot_ticks)
    seeds=()  # tests/fuzz/plot_ticks/corpus/: constant, ulp-wide, huge, denormal data
    limits=(-max_len=4200)
    layers="util;plot"
    ;;
  figures_toml)
    seeds=("$here/fuzz/figures_toml_seeds")  # the shipped sets' and some of each key
    limits=(-max_len=4096)
    ;;
  figure_scene)
    # The shipped figure scenes, and scenes with markup in labels and titles.
    seeds=("$here/scenes/paper" "$here/scenes/textbook" "$here/fuzz/figure_scene_seeds")
    limits=(-max_len=8192)
    ;;
  *)
    echo "usage: scripts/fuzz.sh scene|png|library|result|sweep|segment_tag|plot_ticks|figures_toml|figure_scene" \
      "[SECONDS] [flags...]" >&2
    exit 2
    ;;
esac

clang="$(command -v clang++-14 || command -v clang++ || true)"
if [ -z "$clang" ]; then
  echo "fuzz.sh: no clang++ found; libFuzzer needs clang: apt-get install clang-14" >&2
  exit 2
fi
if [ ! -e "$("$clang" -print-runtime-dir)/libclang_rt.fuzzer-x86_64.a" ]; then
  echo "fuzz.sh: $clang has no libFuzzer runtime (libclang_rt.fuzzer); apt-get install" \
    "libclang-common-14-dev" >&2
  exit 2
fi

build="$here/build-fuzz"
cmake -S "$here" -B "$build" -DCMAKE_CXX_COMPILER="$clang" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" -DTOPTRACE_LAYERS="$layers" \
  -DTOPTRACE_BUILD_TESTS=OFF -DTOPTRACE_BUILD_BENCH=OFF -DTOPTRACE_BUILD_FUZZ=ON \
  -DTOPTRACE_SANITIZE=fuzzer-no-link,address,undefined >/dev/null
cmake --build "$build" -j2 --target "${target}_fuzz"

corpus="$build/corpus-$target"
kept="$here/tests/fuzz/$target"
mkdir -p "$corpus" "$kept/corpus" "$kept/crashes"
dict=()
[ -f "$here/fuzz/$target.dict" ] && dict=(-dict="$here/fuzz/$target.dict")

echo "fuzz.sh: $target for $seconds s; corpus $corpus; new crash inputs go to $kept/crashes/"
status=0
"$build/fuzz/${target}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$kept/crashes/" "${dict[@]}" "${limits[@]}" "$@" \
  "$corpus" "${seeds[@]}" "$kept/corpus" "$kept/crashes" || status=$?
echo "fuzz.sh: corpus $(find "$corpus" -type f | wc -l) inputs," \
  "$(du -sk "$corpus" | cut -f1) KiB"

# Keep a minimal corpus in the repository: inputs of the working corpus that add coverage.
"$build/fuzz/${target}_fuzz" -merge=1 -timeout=10 -rss_limit_mb=2048 "${limits[@]}" "$kept/corpus" "$corpus" \
  >/dev/null 2>&1 || true
echo "fuzz.sh: tests/fuzz/$target/corpus: $(find "$kept/corpus" -type f | wc -l) inputs;" \
  "tests/fuzz/$target/crashes: $(find "$kept/crashes" -type f | wc -l) inputs"
exit "$status"
