#!/usr/bin/env bash
# Package.DebInstallsRunsAndRemoves: `cpack -G DEB` builds toptrace_VERSION_ARCH.deb, whose
# Depends dpkg-shlibdeps found; `apt-get install ./toptrace_*.deb` installs it on this machine;
# the installed toptrace, run from a folder outside the repository, prints its versions and
# writes the paper's figure set into -o DIR; `apt-get purge` removes it again. Needs root and apt;
# skips, saying so, without them or when a toptrace package is installed already (not ours to
# replace). With lintian: no error in the package (warnings are printed).
# Where the build has the Python package (PYTHON = 1, -DTOPTRACE_BUILD_PYTHON=ON): the .deb ships
# it in /usr/lib/python3/dist-packages/toptrace/, and Debian's python3, run outside the
# repository with no PYTHONPATH, imports it, prints the program's version and draws a still.
#   deb_package_test.sh BUILD VERSION [PYTHON]
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/testing.sh"
build="$1" version="$2" python="${3:-0}"
[ "$(id -u)" -eq 0 ] || skip "installing a .deb needs root (CI runs this test as root)"
command -v apt-get >/dev/null && command -v dpkg-deb >/dev/null || skip "no apt-get or dpkg-deb"
command -v cpack >/dev/null || skip "no cpack"
tmp="$(mktemp -d)"
installed=0
cleanup() {
  if [ "$installed" = 1 ]; then
    DEBIAN_FRONTEND=noninteractive apt-get purge -y -q -o DPkg::Lock::Timeout=300 toptrace \
      >"$tmp/purge.log" 2>&1 || cat "$tmp/purge.log" >&2
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
# One package test at a time on a machine (several build folders may run their suites at once).
exec 9>/var/lock/toptrace-deb-test.lock
flock -w 900 9 || skip "another toptrace package test held /var/lock/toptrace-deb-test.lock for 15 min"
if [ "$(dpkg-query -W -f='${Status}' toptrace 2>/dev/null)" = "install ok installed" ]; then
  skip "a toptrace package is installed on this machine already: not ours to replace"
fi

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/cpack" >"$tmp/cpack.log" 2>&1 ||
  fail "cpack -G DEB: $(cat "$tmp/cpack.log")"
arch="$(dpkg --print-architecture)"
deb="$tmp/cpack/toptrace_${version}_${arch}.deb"
[ -f "$deb" ] || fail "cpack made no $deb: $(ls "$tmp/cpack")"
depends="$(dpkg-deb -f "$deb" Depends)"
# From dpkg-shlibdeps: the libraries the program and its module link, with versions.
for lib in "libc6 (>=" "libstdc++6 (>=" "libosmesa6 (>=" "libavcodec59 (>=" "libplplot17 (>=" \
  "libcairo2 (>=" "libtinygltf2d (>=" "fonts-dejavu-core" "plplot-driver-cairo" "libjs-three"; do
  expect_contains "$depends" "$lib" "Depends of the .deb"
done
listing="$(dpkg-deb -c "$deb")"
for f in ./usr/bin/toptrace ./usr/share/man/man1/toptrace.1.gz \
  ./usr/share/bash-completion/completions/toptrace ./usr/share/toptrace/scenes/paper/fig-heavy.toml \
  ./usr/share/doc/toptrace/copyright ./usr/share/doc/toptrace/changelog.gz /toptrace-draw.so; do
  expect_contains "$listing" "$f" "the .deb's files"
done
if [ "$python" = 1 ]; then
  for f in ./usr/lib/python3/dist-packages/toptrace/__init__.py \
    ./usr/lib/python3/dist-packages/toptrace/pytest_plugin.py \
    "./usr/lib/python3/dist-packages/toptrace/_toptrace.cpython-" \
    ./usr/lib/python3/dist-packages/toptrace-${version}.dist-info/entry_points.txt; do
    expect_contains "$listing" "$f" "the .deb's files (the Python package)"
  done
  expect_contains "$depends" "python3-numpy" "Depends of the .deb"
fi
if command -v lintian >/dev/null; then
  # Not 0: an error in the package (--fail-on error), or lintian could not run.
  status=0
  lintian --fail-on error --tag-display-limit 0 "$deb" >"$tmp/lintian.log" 2>&1 || status=$?
  cat "$tmp/lintian.log"
  [ "$status" -eq 0 ] || fail "lintian found errors in the .deb (exit $status)"
  echo "lintian: $(grep -c '^E: ' "$tmp/lintian.log" || true) errors, $(grep -c '^W: ' "$tmp/lintian.log" || true) warnings"
else
  echo "lintian is not installed (the test set of deps/debian-packages.txt has it): not linted"
fi

cd "$tmp/cpack"
DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
  -o DPkg::Lock::Timeout=300 "./$(basename "$deb")" >"$tmp/install.log" 2>&1 ||
  fail "apt-get install ./$(basename "$deb"): $(cat "$tmp/install.log")"
installed=1
[ "$(command -v toptrace)" = /usr/bin/toptrace ] || fail "toptrace on PATH is $(command -v toptrace)"

mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
v="$(toptrace --version)" || fail "toptrace --version exited $?"
[ "$(head -n 1 <<<"$v")" = "toptrace $version" ] || fail "--version's first line: $(head -n 1 <<<"$v")"
for piece in "drawing module /usr/lib/" $'\nMesa ' $'\nlibavcodec ' $'\nx264 core ' $'\nPLplot '; do
  expect_contains "$v" "$piece" "toptrace --version (from the .deb)"
done
if command -v man >/dev/null; then
  [ "$(man -w toptrace)" = /usr/share/man/man1/toptrace.1.gz ] || fail "man -w toptrace: $(man -w toptrace)"
fi

if [ "$python" = 1 ]; then
  py="$(env -u PYTHONPATH /usr/bin/python3 -c '
import toptrace
s = toptrace.load("/usr/share/toptrace/scenes/textbook_top.toml")
print(toptrace.__file__)
print(toptrace.__version__, s.still(size="160x90", quiet=True).shape)' 2>&1)" ||
    fail "import toptrace (from the .deb): $py"
  expect_contains "$py" "/usr/lib/python3/dist-packages/toptrace/__init__.py" "import toptrace"
  expect_contains "$py" "$version (90, 160, 3)" "import toptrace"
fi
toptrace figures -o paper --quiet 2>"$tmp/figures.err" || fail "toptrace figures -o paper: $(cat "$tmp/figures.err")"
wrote="$(sed -n 's/^figures: wrote \([0-9]*\) files into paper .*/\1/p' "$tmp/figures.err")"
[ -n "$wrote" ] || fail "figures said: $(cat "$tmp/figures.err")"
# Every file figures.json lists is there, whole: each kind starts as its format does.
mapfile -t files < <(grep -o '"[^"]*\.\(png\|pdf\|svg\|csv\|mp4\|md\|json\|html\)"' paper/figures.json | tr -d '"' | sort -u)
[ ${#files[@]} -ge 20 ] || fail "figures.json lists ${#files[@]} files: ${files[*]}"
for f in "${files[@]}" figures.json index.html; do
  [ -s "paper/$f" ] || fail "figures.json lists $f, which is not in paper/ or empty"
  case "$f" in
    *.png) [ "$(head -c 8 "paper/$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$f is no PNG" ;;
    *.pdf) [ "$(head -c 5 "paper/$f")" = "%PDF-" ] || fail "$f is no PDF" ;;
    *.mp4) [ "$(head -c 8 "paper/$f" | tail -c 4)" = ftyp ] || fail "$f is no MP4" ;;
  esac
done
for f in index.html table1.md fig-heavy.png fig-potential.pdf awakened.mp4 equivalence.json; do
  [ -s "paper/$f" ] || fail "the figure set has no $f"
done
# The set's records (.toptrace-figures, in paper/ and paper/three/) list its files and are no file of the set.
n_written="$(find paper -type f ! -name .toptrace-figures | wc -l)"
[ -s paper/.toptrace-figures ] || fail "the figure set has no record paper/.toptrace-figures"
[ "$n_written" -eq "$wrote" ] || fail "figures said it wrote $wrote files; paper/ has $n_written"

cd /
DEBIAN_FRONTEND=noninteractive apt-get purge -y -q -o DPkg::Lock::Timeout=300 toptrace >"$tmp/purge.log" 2>&1 ||
  fail "apt-get purge toptrace: $(cat "$tmp/purge.log")"
installed=0
[ ! -e /usr/bin/toptrace ] && [ ! -e /usr/share/toptrace ] || fail "apt-get purge left /usr/bin/toptrace or /usr/share/toptrace"
echo "the .deb: $(du -k "$deb" | cut -f1) KiB; installed, ran --version and figures ($wrote files), removed"
