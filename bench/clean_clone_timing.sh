#!/usr/bin/env bash
# The README's quick-start numbers: the two commands, each from a clean clone of COMMIT (default:
# HEAD) with nothing built and ccache off, as on a fresh machine whose packages are installed
# (apt's share is measured apart: docs/performance.md, "A fresh machine's packages").
#   bench/clean_clone_timing.sh [--only build|test] [COMMIT]
# Prints, per step, wall seconds and CPU seconds (user + sys of everything it ran) and the load
# average before and after: compare CPU seconds across machines and days, wall only on a quiet
# machine. The clones are made in a temporary folder and removed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
only=""
if [ "${1:-}" = "--only" ]; then
  only="$2"
  shift 2
fi
commit="$(git -C "$here" rev-parse --short=12 "${1:-HEAD}")"
work="$(mktemp -d /tmp/toptrace-clean-clone.XXXXXX)"
trap 'rm -rf "$work"' EXIT
export CCACHE_DISABLE=1
load() { cut -d' ' -f1-3 /proc/loadavg; }
# step NAME DIR COMMAND...: runs it in DIR, prints "NAME: wall W s, CPU C s".
step() {
  local name="$1" dir="$2"
  shift 2
  (cd "$dir" && /usr/bin/time -o "$work/$name.time" -f '%e %U %S' "$@" >"$work/$name.log" 2>&1) || {
    tail -n 30 "$work/$name.log" >&2
    echo "clean_clone_timing: $name failed" >&2
    exit 1
  }
  read -r wall user sys <"$work/$name.time"
  printf '%-28s wall %7.1f s   CPU %7.1f s (user %.1f + sys %.1f)\n' "$name:" "$wall" \
    "$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')" "$user" "$sys"
}
clone() {
  git clone -q "$here" "$work/$1"
  git -C "$work/$1" checkout -q "$commit"
}
echo "toptrace $commit, $(nproc) cores, load average before: $(load)"
if [ "$only" != "test" ]; then
  clone a
  step "scripts/build.sh" "$work/a" ./scripts/build.sh
  step "build/toptrace figures" "$work/a" ./build/toptrace figures --quiet
  echo "  (figures: $(find "$work/a/output/paper" -type f | wc -l) files in output/paper)"
fi
if [ "$only" != "build" ]; then
  clone b
  step "scripts/test.sh" "$work/b" ./scripts/test.sh
  grep -E '^[0-9]+% tests passed|tests failed out of' "$work/scripts/test.sh.log" | sed 's/^/  /'
fi
echo "load average after: $(load)"
