#!/usr/bin/env bash
# Makes toptrace's man page and bash completion from the commands' own --help at build time
# (cmake/install.cmake), so that neither can drift from the program:
#   cmake/help_files.sh TOPTRACE VERSION INCLUDE OUT_DIR
# runs `TOPTRACE --help` and `TOPTRACE COMMAND --help` for every command it lists, and writes
#   OUT_DIR/toptrace.1, OUT_DIR/toptrace.1.gz  toptrace(1), by help2man, with INCLUDE's sections
#   OUT_DIR/toptrace.bash                      the bash completion: commands, flags, flag values
#                                              ({a,b} in --help), scene files for scene arguments
# SOURCE_DATE_EPOCH, when set, dates the page (reproducible builds); else the commit's date.
set -euo pipefail
exe="$1" version="$2" include="$3" out="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

"$exe" --help >"$work/root.help"
mapfile -t commands < <(awk '/^Subcommands:$/ { on = 1; next }
  on && /^  [a-z0-9-]+ / { print $1; next }
  on && !/^ / { on = 0 }' "$work/root.help")
if [ ${#commands[@]} -eq 0 ]; then
  echo "help_files.sh: $exe --help lists no commands (no 'Subcommands:' block)" >&2
  exit 1
fi
for c in "${commands[@]}"; do "$exe" "$c" --help >"$work/$c.help"; done

# --- the man page --------------------------------------------------------------------------
# help2man reads one --help text; this one is the root's with every command's help in a section
# COMMANDS, its headings renamed so that help2man keeps them there (it files "Options:" and
# "Examples:" into sections of their own), and examples marked ("$ ") so that they stay verbatim.
# CLI11 starts descriptions at column 30 and leaves a single space after an option of 27
# characters; help2man needs two.
to_man_text() {  # FILE MODE(root-head|root-tail|command) [COMMAND]
  awk -v mode="$2" -v cmd="${3:-}" '
    function heading(h) { if (last != "") print ""; print h; last = h }
    function emit(s) { print s; last = s }
    mode == "command" && NR == 1 { emit("toptrace " cmd ":"); emit("  " $0); print ""; last = ""; next }
    /^(Options|Positionals|Subcommands|Examples?):$/ {
      block = $0
      if (mode == "root-head" && block == "Subcommands:") { heading("*Commands*"); next }
      if (mode == "command") {
        # A title of its own paragraph (help2man would file Options: and Examples: elsewhere)
        name = block == "Positionals:" ? "Arguments" : block == "Options:" ? "Options" : "Examples"
        heading("@" name "@"); print ""; last = ""; next
      }
      heading(block); next
    }
    block ~ /^Examples?:$/ && /^  / { sub(/^ +/, ""); emit("  $ " $0); next }
    block ~ /^Examples?:$/ && !/^  / && $0 != "" { block = ""; if (last != "") print "" }
    mode == "root-tail" && /^Exit codes: / { heading("*Exit status*") }
    (block == "Options:" || block == "Positionals:") && /^  / && length($0) > 30 &&
      substr($0, 30, 1) == " " && substr($0, 29, 1) != " " && substr($0, 31, 1) != " " {
      $0 = substr($0, 1, 29) " " substr($0, 30)
    }
    # Free text ending in ":" before an indented line would become a subsection title.
    block == "" && /:$/ { emit($0); print ""; last = ""; next }
    !/^ / { block = "" }
    { emit($0) }' "$1"
}
split="$(grep -n '^Examples:$' "$work/root.help" | head -n 1 | cut -d: -f1)"
split="${split:-$(($(wc -l <"$work/root.help") + 1))}"
head -n "$((split - 1))" "$work/root.help" >"$work/root-head.help"
tail -n "+$split" "$work/root.help" >"$work/root-tail.help"
{
  to_man_text "$work/root-head.help" root-head
  for c in "${commands[@]}"; do
    echo
    to_man_text "$work/$c.help" command "$c"
  done
  echo
  to_man_text "$work/root-tail.help" root-tail
} >"$work/man.txt"
if ! command -v help2man >/dev/null; then
  echo "help_files.sh: no help2man (apt-get install help2man): no man page" >&2
else
  printf '#!/bin/sh\ncat "%s"\n' "$work/man.txt" >"$work/toptrace"
  chmod +x "$work/toptrace"
  if [ -z "${SOURCE_DATE_EPOCH:-}" ] && git -C "$here" rev-parse HEAD >/dev/null 2>&1; then
    SOURCE_DATE_EPOCH="$(git -C "$here" log -1 --format=%ct)"
    export SOURCE_DATE_EPOCH
  fi
  help2man --no-info --no-discard-stderr --version-string="$version" --include="$include" \
    --name="simulate and render the heavy top with a fixed point" "$work/toptrace" >"$work/toptrace.1"
  # The headings renamed above, back to what they say: a command's own subsection, and bold
  # paragraph titles inside it.
  sed -e 's/^\.SS "\(toptrace [a-z0-9-]*\):"$/.SS "\1"/' -e 's/^@\([A-Za-z]*\)@$/.B \1/' \
    "$work/toptrace.1" >"$out/toptrace.1"
  gzip -9n -c "$out/toptrace.1" >"$out/toptrace.1.gz"
fi

# --- the bash completion ---------------------------------------------------------------------
# Per command: its flags; the flags that take a value, by what the value is (one of the {a,b} of
# its type, a folder, a file, or anything); and what its arguments are (scene files *.toml,
# videos *.mp4, pictures *.png, other files), by the words of their help.
{
  echo "# bash completion for toptrace(1): generated from its --help by cmake/help_files.sh."
  echo "_toptrace_commands='${commands[*]}'"
  for c in "${commands[@]}" ""; do
    var="${c:-root}"
    awk -v var="$var" -v q="'" '
      function finish() {
        if (names == "") return
        n = split(names, each, ",")
        for (i = 1; i <= n; i++) flags = flags " " each[i]
        if (type != "") {
          kind = type ~ /\{/ ? "values" : desc ~ /[Ff]older|DIR/ ? "dir" : \
                 desc ~ /FILE|[^a-z]file|LIB|PNG|MP4|JSON/ ? "file" : "any"
          for (i = 1; i <= n; i++) {
            key = each[i]; gsub(/-/, "_", key)
            print "_toptrace_" var "_value" key "=" q kind q
            if (kind == "values") {
              match(type, /\{[^}]*\}/)
              choices = substr(type, RSTART + 1, RLENGTH - 2)
              gsub(/,/, " ", choices)
              print "_toptrace_" var "_values" key "=" q choices q
            }
          }
        }
        names = ""
      }
      /^(Options|Positionals|Subcommands|Examples?):$/ { finish(); block = $0; next }
      !/^ / { finish(); block = "" }
      block == "Options:" && /^  -/ {
        finish()
        names = $1
        # A flag that takes a value has its type after one space: TEXT, FLOAT, LIB, TEXT:{a,b}=a
        type = match($0, /^  [^ ]+ [A-Z][A-Z0-9]*([:={ ]|$)/) ? $2 : ""
        desc = $0
        next
      }
      block == "Options:" && /^      / { desc = desc " " $0; next }
      block == "Positionals:" { arguments = arguments " " $0 }
      END {
        finish()
        kind = arguments ~ /TOML/ ? "toml" : arguments ~ /MP4/ ? "mp4" : \
               arguments ~ /PNG/ ? "png" : arguments != "" ? "file" : ""
        print "_toptrace_" var "_flags=" q substr(flags, 2) q
        print "_toptrace_" var "_arguments=" q kind q
      }' "$work/$var.help"
  done
  cat "$here/cmake/completion.bash"
} >"$out/toptrace.bash"
