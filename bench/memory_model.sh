#!/usr/bin/env bash
# The memory estimate against the measured peak (resident set, GNU time's %M) of real renders:
# stills, MP4s at each size and several x264 presets, PNG sequences, a long trajectory. Prints one
# row per render: what, estimate, measured, estimate / measured. The estimate must stay above
# the peak (ratio > 1) and not far above it. Used to fit the constants in
# media/x264_tuning.cpp, media/png*.cpp, render/renderer.cpp (docs/performance.md).
#   bench/memory_model.sh [build-dir]     (default: build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$here/build}/toptrace"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
scene="$here/scenes/fast_top.toml"
for preset in ultrafast veryfast medium slower veryslow; do
  sed "s/^plot = .*/&\npreset = \"$preset\"/" "$scene" > "$work/$preset.toml"
done
sed 's/^duration = 5.0/duration = 60.0/' "$scene" > "$work/long.toml"

measure() {  # scene, flags...
  local s="$1"; shift
  local estimate peak
  estimate=$("$bin" render "$s" "$@" -o "$work/out" --estimate-memory | sed -E 's/.* = ([0-9]+) bytes.*/\1/')
  peak=$( { /usr/bin/time -f '%M' "$bin" render "$s" "$@" -o "$work/out" -q >/dev/null; } 2>&1 | tail -1)
  awk -v what="$(basename "$s" .toml) $*" -v e="$estimate" -v p="$peak" \
    'BEGIN { printf "%-58s %8.0f MiB %8.0f MiB %6.2f\n", what, e / 1048576, p / 1024, e / (p * 1024) }'
}

printf "%-58s %12s %12s %6s\n" "render" "estimate" "measured" "ratio"
for size in 640x360 1280x720 1920x1080 3840x2160; do
  measure "$work/veryfast.toml" --png a.png --size "$size"
  for preset in ultrafast veryfast medium slower veryslow; do
    [ "$size" = 3840x2160 ] && [ "$preset" = veryslow ] && continue
    measure "$work/$preset.toml" --mp4 a.mp4 --size "$size" --duration 3
  done
  measure "$work/veryfast.toml" --frames f --size "$size" --duration 1
done
measure "$scene" --png a.png --size 8192x8192
measure "$work/long.toml" --png a.png --size 640x360
