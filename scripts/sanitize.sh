#!/usr/bin/env bash
# The sanitizer pass: the whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (leaks on, UB fatal; cmake/sanitizers.cmake) in build-asan/, and run once through ctest. CI runs
# it after scripts/test.sh; docs/robustness.md says what it has found. Installs what the tests
# need first. Extra arguments go to cmake's configure step. Under CI (CI=true) warnings are errors.
# A new build-asan/ is a Ninja unity build, like scripts/test.sh's. The tests labelled
# normal_pass_only are not run again here: the full-size figure set (figure_set.generate and the
# checks of its files), whose code the golden and app tests run under the sanitizers at small
# sizes; CI's first pass has just run them (docs/robustness.md, "CI time").
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh" build test cluster-test
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
first=()
[ -f "$here/build-asan/CMakeCache.txt" ] || first=(-G Ninja -DTOPTRACE_UNITY_BUILD=ON)
# -O1 -g1: fast enough to run the whole suite, with file:line in every report.
cmake -S "$here" -B "$here/build-asan" "${first[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DTOPTRACE_SANITIZE=address,undefined \
  -DTOPTRACE_BUILD_TESTS=ON -DTOPTRACE_BUILD_BENCH=OFF -DTOPTRACE_WERROR="$werror" "$@"
cmake --build "$here/build-asan" -j2
ctest --test-dir "$here/build-asan" --output-on-failure -j2 -LE normal_pass_only
