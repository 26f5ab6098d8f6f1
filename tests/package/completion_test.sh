#!/usr/bin/env bash
# Install.CompletionOffersCommandsFlagsValuesAndFiles: the bash completion made from --help
# completes the commands, every flag of each command, the values of a flag with a list, folders
# for a folder and the right files for a command's arguments (scenes *.toml, videos *.mp4,
# pictures *.png).
#   completion_test.sh TOPTRACE COMPLETION
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/testing.sh"
exe="$1" completion="$2"
[ -f "$completion" ] || fail "$completion was not made"
# shellcheck disable=SC1090
. "$completion"
# complete WORD... : what TAB offers after the words (the last one is being typed), sorted.
complete() {
  COMP_WORDS=(toptrace "$@")
  COMP_CWORD=$#
  COMPREPLY=()
  _toptrace 2>/dev/null
  printf '%s\n' "${COMPREPLY[@]}" | sed '/^$/d' | sort | tr '\n' ' ' | sed 's/ $//'
}
expect() {  # EXPECTED WORD...: EXPECTED in any order
  local expected
  expected="$(tr ' ' '\n' <<<"$1" | sed '/^$/d' | sort | tr '\n' ' ' | sed 's/ $//')"
  shift
  local got
  got="$(complete "$@")"
  [ "$got" = "$expected" ] || fail "toptrace $* <TAB>: got '$got', expected '$expected'"
}

commands="$(commands_of "$exe" | sort | tr '\n' ' ' | sed 's/ $//')"
expect "$commands" ""
expect "render" "ren"
expect "--help --version" "--"
for c in $commands; do
  flags="$("$exe" "$c" --help | flags_of_help | grep -- '^--' | sort | tr '\n' ' ' | sed 's/ $//')"
  [ -n "$flags" ] || fail "$c --help has no --flags"
  expect "$flags" "$c" "--"
done
expect "csv json" simulate s.toml --format ""
expect "md csv json" table1 --format ""
expect "text json" hash --format ""

dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
cd "$dir"
mkdir sub
touch a.toml b.png c.mp4 d.txt
expect "a.toml sub" check ""
expect "a.toml sub" render --png x.png ""
expect "b.png sub" hash ""
expect "c.mp4 sub" merge ""
expect "sub" figures --scenes ""
expect "sub" render a.toml -o ""
expect "a.toml b.png c.mp4 d.txt sub" simulate a.toml -o ""
expect "" render a.toml --fps ""  # a number: nothing to offer
echo "completion: $(wc -w <<<"$commands") commands, their flags, values and files"
