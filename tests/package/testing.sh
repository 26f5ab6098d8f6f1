# Shared by the tests of this folder (sourced): a failure names what differs and exits 1; a skip
# says why and exits 77 (ctest's SKIP_RETURN_CODE).
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
skip() {
  echo "SKIPPED: $*"
  exit 77
}
# expect_contains TEXT PIECE WHAT: PIECE must be in TEXT.
expect_contains() {
  case "$1" in
    *"$2"*) ;;
    *) fail "$3: '$2' not found in:"$'\n'"$1" ;;
  esac
}
# The commands `toptrace --help` lists, one per line.
commands_of() {
  "$1" --help | awk '/^Subcommands:$/ { on = 1; next } on && /^  [a-z0-9-]+ / { print $1; next }
    on && !/^ / { on = 0 }'
}
# The flags (-o, --output-dir, ...) of the Options: block of a --help text on stdin, one per line.
flags_of_help() {
  awk '/^[A-Za-z]+:$/ { block = $0; next } !/^ / { block = "" }
    block == "Options:" && /^  -/ { n = split($1, names, ","); for (i = 1; i <= n; i++) print names[i] }'
}
