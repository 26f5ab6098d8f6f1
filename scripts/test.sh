#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test through ctest. Then a second pass: the
# same suite built with AddressSanitizer + UndefinedBehaviorSanitizer (leaks on) in build-asan/.
# TOPTRACE_SANITIZERS=0 skips the second pass, for the local edit loop; CI always runs it.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/build.sh" "$@"
ctest --test-dir "$here/build" --output-on-failure -j2

if [ "${TOPTRACE_SANITIZERS:-1}" = "0" ]; then
  echo "test.sh: sanitizer pass skipped (TOPTRACE_SANITIZERS=0)"
  exit 0
fi
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
# -O1 -g1: fast enough to run the whole suite, with file:line in every report.
cmake -S "$here" -B "$here/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DTOPTRACE_SANITIZE=address,undefined \
  -DTOPTRACE_BUILD_BENCH=OFF -DTOPTRACE_WERROR="$werror" "$@"
cmake --build "$here/build-asan" -j2
ctest --test-dir "$here/build-asan" --output-on-failure -j2
