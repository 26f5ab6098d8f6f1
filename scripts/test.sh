#!/usr/bin/env bash
# The README's test command: installs what the tests need (the build, test and cluster-test sets
# of deps/debian-packages.txt), configures build/ (Release) with the tests and the Python package on, builds the program
# and the tests, and runs every test once through ctest. A new build folder is a Ninja unity build
# (cmake/unity.cmake); one configured before keeps its settings. Extra arguments go to cmake's
# configure step. Under CI (CI=true) warnings are errors. The sanitizer pass is scripts/sanitize.sh.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh" build test cluster-test
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
first=()
[ -f "$here/build/CMakeCache.txt" ] ||
  first=(-G Ninja -DTOPTRACE_UNITY_BUILD=ON -DCMAKE_BUILD_TYPE=Release -DTOPTRACE_BUILD_BENCH=OFF)
cmake -S "$here" -B "$here/build" "${first[@]}" -DTOPTRACE_BUILD_TESTS=ON -DTOPTRACE_BUILD_PYTHON=ON \
  -DTOPTRACE_WERROR="$werror" "$@"
cmake --build "$here/build" -j2
ctest --test-dir "$here/build" --output-on-failure -j2
