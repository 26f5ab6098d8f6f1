#!/usr/bin/env bash
# Install.ManPageHasEveryCommandAndFlag: toptrace(1), made by cmake/help_files.sh from --help,
# has a subsection for every command --help lists, with its description and every flag of its
# own --help, and man renders it.
#   man_page_test.sh TOPTRACE MAN_PAGE
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/testing.sh"
exe="$1" page="$2"
[ -f "$page" ] || skip "$page was not made (no help2man when configured: apt-get install help2man)"
# The page's text, its roff escapes of '-' and fonts undone.
text="$(sed -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' -e 's/\\(aq/'"'"'/g' "$page")"
mapfile -t commands < <(commands_of "$exe")
[ ${#commands[@]} -ge 8 ] || fail "toptrace --help lists ${#commands[@]} commands: ${commands[*]}"
for c in "${commands[@]}"; do
  expect_contains "$text" ".SS \"toptrace $c\"" "toptrace(1), the subsection of $c"
  description="$("$exe" "$c" --help | head -n 1)"
  expect_contains "$text" "$description" "toptrace(1), the description of $c"
  mapfile -t flags < <("$exe" "$c" --help | flags_of_help)
  [ ${#flags[@]} -ge 2 ] || fail "$c --help has no flags: ${flags[*]}"
  # Each flag as a tagged item of the subsection between this .SS and the next.
  section="$(printf '%s\n' "$text" | awk -v h=".SS \"toptrace $c\"" '$0 == h { on = 1; next }
    on && /^\.S[SH] / { on = 0 } on')"
  for f in "${flags[@]}"; do
    grep -Eq -- "(^|[ ,])$f([ ,=]|$)" <<<"$section" ||
      fail "toptrace(1), $c: no $f (its --help has it)"
  done
done
for piece in ".SH SYNOPSIS" ".SH COMMANDS" ".SH \"EXIT STATUS\"" ".SH FILES" ".SH EXAMPLES" \
  "Exit codes: 0 success"; do
  expect_contains "$text" "$piece" "toptrace(1)"
done
if command -v man >/dev/null; then
  rendered="$(MANWIDTH=100 man -l "$page" 2>&1)" || fail "man -l $page: $rendered"
  expect_contains "$rendered" "toptrace render" "man -l $page"
fi
echo "toptrace(1): ${#commands[@]} commands, each with its description and every flag"
