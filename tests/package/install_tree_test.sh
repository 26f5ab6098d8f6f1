#!/usr/bin/env bash
# Install.TreeRunsFromAnywhere: `cmake --install BUILD --prefix P` installs the program, its
# drawing module, every shipped scene, the man page, the completion and the docs; P/bin/toptrace,
# run from a folder outside the repository, finds its module (--version names it and the
# libraries' versions) and the paper's scenes (figures reads and checks all of them, then stops
# at an output folder that cannot be made); without P/share it says where it looked.
#   install_tree_test.sh BUILD SOURCE VERSION BINDIR MODULEDIR DATADIR MANDIR DOCDIR
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/testing.sh"
build="$1" source="$2" version="$3" bindir="$4" moduledir="$5" datadir="$6" mandir="$7" docdir="$8"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" || fail "cmake --install: $(cat "$tmp/install.log")"

for f in "$bindir/toptrace" "$moduledir/toptrace-draw.so" "$mandir/man1/toptrace.1.gz" \
  share/bash-completion/completions/toptrace "$datadir/sweeps/awakened_spins.toml" \
  "$docdir/README.md" "$docdir/docs/scenes.md" "$docdir/copyright" "$docdir/changelog.gz"; do
  [ -s "$prefix/$f" ] || fail "cmake --install did not install $f"
done
[ -x "$prefix/$bindir/toptrace" ] || fail "$bindir/toptrace is not executable"
shipped="$(cd "$source/scenes" && find . -name '*.toml' | sort)"
installed="$(cd "$prefix/$datadir/scenes" && find . -name '*.toml' | sort)"
[ "$shipped" = "$installed" ] || fail "installed scenes differ from scenes/:"$'\n'"$(diff <(echo "$shipped") <(echo "$installed"))"
gzip -t "$prefix/$mandir/man1/toptrace.1.gz" || fail "toptrace.1.gz is no gzip file"

mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"  # no scenes/ here: what is found comes from the install tree
exe="$prefix/$bindir/toptrace"
v="$("$exe" --version)" || fail "toptrace --version exited $?"
[ "$(head -n 1 <<<"$v")" = "toptrace $version" ] || fail "--version's first line: $(head -n 1 <<<"$v")"
for piece in $'\ncommit ' "drawing module $prefix/$moduledir/toptrace-draw.so" $'\nMesa ' \
  $'\nlibavcodec ' $'\nx264 core ' $'\nPLplot '; do
  expect_contains "$v" "$piece" "toptrace --version (installed)"
done
"$exe" check "$prefix/$datadir"/scenes/*.toml "$prefix/$datadir"/scenes/paper/*.toml \
  "$prefix/$datadir"/scenes/textbook/*.toml >"$tmp/check.log" ||
  fail "toptrace check of the installed scenes: $(cat "$tmp/check.log")"
n_scenes="$(grep -c '^ok: ' "$tmp/check.log")"
[ "$n_scenes" -eq "$(wc -l <<<"$installed")" ] || fail "check said ok to $n_scenes scenes"

# figures reads and checks every installed paper scene before it makes its output folder.
: >blocker
status=0
"$exe" figures -o blocker/paper 2>"$tmp/figures.err" || status=$?
[ "$status" -eq 2 ] || fail "figures -o blocker/paper exited $status: $(cat "$tmp/figures.err")"
expect_contains "$(cat "$tmp/figures.err")" "blocker/paper: cannot create the output folder" "figures"

# Without the data the installed program says where it looked.
mkdir -p "$tmp/bare"
cp -a "$prefix/$bindir" "$tmp/bare/"
mkdir -p "$tmp/bare/$(dirname "$moduledir")"
cp -a "$prefix/$moduledir" "$tmp/bare/$moduledir"
status=0
"$tmp/bare/$bindir/toptrace" figures -o out 2>"$tmp/bare.err" || status=$?
[ "$status" -eq 2 ] || fail "figures without the data exited $status: $(cat "$tmp/bare.err")"
expect_contains "$(cat "$tmp/bare.err")" "no --scenes given, and the paper's scenes are neither installed with this toptrace ($tmp/bare/$datadir/scenes/paper)" "figures without the data"
[ ! -e out ] || fail "figures without the data made out/"
echo "install tree: $n_scenes scenes, the module, the man page, the completion; runs from $tmp/elsewhere"
