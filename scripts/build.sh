#!/usr/bin/env bash
# Installs what is missing, configures and builds toptrace (Release) into build/.
# Extra arguments go to cmake's configure step. Under CI (CI=true) warnings are errors.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/install-deps.sh"
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DTOPTRACE_WERROR="$werror" "$@"
cmake --build "$here/build" -j2
