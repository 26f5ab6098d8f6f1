#!/usr/bin/env bash
# The figure set's wall time (issue 10's goal: the whole set in < 60 s on 2 cores), median of N
# runs (default 3) of `toptrace figures` into a scratch folder, with peak resident memory.
#   bench/figure_set.sh [BUILD_DIR] [RUNS]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
runs="${2:-3}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
times=()
for ((i = 0; i < runs; i++)); do
  /usr/bin/time -f "%e %M" -o "$out/time" "$build/toptrace" figures -o "$out/paper" --quiet \
      --scenes "$here/scenes/paper"
  read -r seconds kb < "$out/time"
  times+=("$seconds")
  echo "run $((i + 1)): ${seconds} s, peak ${kb} kB"
  rm -rf "$out/paper"
done
median="$(printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')"
echo "figure set: median ${median} s over ${runs} runs on $(nproc) cores (load $(cut -d' ' -f1 /proc/loadavg))"
