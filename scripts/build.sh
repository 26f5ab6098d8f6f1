#!/usr/bin/env bash
# Installs what building and running needs (the build set of deps/debian-packages.txt), configures
# a Release build in build/ and builds the program only: `toptrace`, its drawing module
# toptrace-draw.so, its man page and bash completion (no tests, no benchmarks). Extra arguments go
# to cmake's configure step. A new build folder is a Ninja unity build (TOPTRACE_UNITY_BUILD:
# each target's files compiled in batches, cmake/unity.cmake); one configured before (e.g. by
# scripts/test.sh, with the tests on, or by hand) keeps its settings. Under CI (CI=true) warnings
# are errors.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh" build
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
first=()
[ -f "$here/build/CMakeCache.txt" ] ||
  first=(-G Ninja -DTOPTRACE_UNITY_BUILD=ON -DCMAKE_BUILD_TYPE=Release -DTOPTRACE_BUILD_TESTS=OFF
         -DTOPTRACE_BUILD_BENCH=OFF)
cmake -S "$here" -B "$here/build" "${first[@]}" -DTOPTRACE_WERROR="$werror" "$@"
cmake --build "$here/build" -j2 --target toptrace_program
