#!/usr/bin/env bash
# Installs the missing Debian packages of the sets named, from deps/debian-packages.txt:
#   scripts/install-deps.sh                  the build set: what building and running needs
#   scripts/install-deps.sh test cluster-test   any sets (build, test, cluster-test, bench, all)
#   scripts/install-deps.sh path/to/list.txt    every package of another list file
# Idempotent: does nothing (and needs no network) when all are present.
# INSTALL_DEPS_DRY_RUN=1 only prints the packages the sets name, one per line.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
list_file="$here/deps/debian-packages.txt"
[ $# -eq 0 ] && set -- build

# The packages of SET ("all": of every set) in FILE, one per line.
packages_of() {
  local file="$1" set="$2"
  sed -e 's/#.*//' -e 's/[[:space:]]//g' "$file" | awk -v want="$set" '
    /^\[.*\]$/ { section = substr($0, 2, length($0) - 2); next }
    $0 != "" && (want == "all" || section == want) { print }'
}

wanted=()
for arg in "$@"; do
  if [ -f "$arg" ]; then
    mapfile -t -O "${#wanted[@]}" wanted < <(packages_of "$arg" all)
    continue
  fi
  mapfile -t found < <(packages_of "$list_file" "$arg")
  if [ ${#found[@]} -eq 0 ]; then
    sets="$(sed -n 's/^\[\(.*\)\][[:space:]]*$/\1/p' "$list_file" | tr '\n' ' ')"
    echo "install-deps: no package set '$arg' in $list_file; the sets: ${sets}all" >&2
    exit 2
  fi
  wanted+=("${found[@]}")
done
mapfile -t wanted < <(printf '%s\n' "${wanted[@]}" | awk '!seen[$0]++')

if [ "${INSTALL_DEPS_DRY_RUN:-0}" = "1" ]; then
  printf '%s\n' "${wanted[@]}"
  exit 0
fi
# A name is present when a package of that name is installed or an installed one provides it
# (NodeSource's nodejs provides npm and conflicts with Debian's: asking apt for npm there would
# remove node).
mapfile -t present < <(dpkg-query -W -f='${Status}\t${Package}, ${Provides}\n' 2>/dev/null |
  awk -F'\t' '$1 == "install ok installed" { print $2 }' | tr ',' '\n' |
  sed -e 's/([^)]*)//g' -e 's/:.*//' -e 's/[[:space:]]//g' | awk 'NF && !seen[$0]++')
declare -A is_present=()
for name in "${present[@]}"; do is_present[$name]=1; done
missing=()
for pkg in "${wanted[@]}"; do
  [ -n "${is_present[$pkg]:-}" ] || missing+=("$pkg")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#wanted[@]} packages of $* present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
