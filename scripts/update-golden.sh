#!/usr/bin/env bash
# Regenerates the golden image library (tests/golden/golden.json and tests/golden/thumbs/) from
# the current code and scenes, and prints what changed: added, removed and changed entries with
# their hash distances and thumbnail pixel counts. Nothing else writes tests/golden/.
#   scripts/update-golden.sh              # build golden_update, rewrite the library
#   scripts/update-golden.sh --dry-run    # only print what would change
#   scripts/update-golden.sh --convert    # rewrite golden.json in the current format, no render
#   scripts/update-golden.sh --renders /tmp/golden   # also write every render to look at
# BUILD_DIR (default: build) is the CMake build folder to use; it is configured if needed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j2 --target golden_update
"$build/tests/golden/golden_update" --source "$here" "$@"
