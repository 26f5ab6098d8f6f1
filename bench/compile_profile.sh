#!/usr/bin/env bash
# Where the build time goes: builds TARGETS (default: all) in a fresh folder, without ccache, and
# times every compile and link on its own (user + sys CPU seconds, robust against other load on
# the machine, and wall), then prints the totals, the CPU seconds per target and the heaviest
# steps. Nothing else is changed; the folder is left for a look (its log: profile.tsv).
#   bench/compile_profile.sh [-B DIR] [-j N] [TARGET...] [-- CMAKE CONFIGURE ARGS...]
#   bench/compile_profile.sh toptrace_program -- -DTOPTRACE_BUILD_TESTS=OFF -DTOPTRACE_BUILD_BENCH=OFF
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="$(mktemp -d /tmp/toptrace-profile.XXXXXX)"
jobs=2
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    -B) dir="$2"; shift 2 ;;
    -j) jobs="$2"; shift 2 ;;
    --) shift; break ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=(all)
log="$dir/profile.tsv"
mkdir -p "$dir"
: >"$log"
# The launcher CMake puts before every compile and link: times the command into the log.
launcher="$dir/timed"
cat >"$launcher" <<'LAUNCH'
#!/usr/bin/env bash
out=unknown
prev=""
for a in "$@"; do [ "$prev" = "-o" ] && out="$a"; prev="$a"; done
t="$(mktemp)"
/usr/bin/time -q -o "$t" -f '%U\t%S\t%e' "$@"
rc=$?
printf '%s\t%s\n' "$(tail -n 1 "$t")" "${PWD}/${out}" >>"$TOPTRACE_PROFILE_LOG"
rm -f "$t"
exit $rc
LAUNCH
chmod +x "$launcher"
export TOPTRACE_PROFILE_LOG="$log" CCACHE_DISABLE=1
cmake -S "$here" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" \
  -DCMAKE_CXX_LINKER_LAUNCHER="$launcher" "$@" >/dev/null
start=$(date +%s.%N)
/usr/bin/time -o "$dir/build.time" -f '%U %S %e' cmake --build "$dir" -j"$jobs" --target "${targets[@]}" >"$dir/build.log"
end=$(date +%s.%N)
read -r bu bs be <"$dir/build.time"
python3 - "$log" "$dir" "$bu" "$bs" "$be" <<'PY'
import collections, os, sys
log, root, bu, bs, be = sys.argv[1], sys.argv[2], *map(float, sys.argv[3:])
rows = []
for line in open(log):
    u, s, e, path = line.rstrip("\n").split("\t")
    rows.append((float(u) + float(s), float(e), os.path.relpath(os.path.normpath(path), root)))
def target(p):
    parts = p.split("/")
    for i, part in enumerate(parts):
        if part.endswith(".dir") and parts[i - 1] == "CMakeFiles":
            return part[:-4]
    return p  # a link: the file made
links = [r for r in rows if "CMakeFiles" not in r[2]]
compiles = [r for r in rows if "CMakeFiles" in r[2]]
print(f"whole build: {bu + bs:.0f} s CPU (user+sys of make and all it ran), {be:.0f} s wall")
print(f"{len(compiles)} compiles {sum(r[0] for r in compiles):.0f} s CPU; "
      f"{len(links)} links and archives {sum(r[0] for r in links):.0f} s CPU")
per = collections.defaultdict(lambda: [0.0, 0])
for c, _, p in compiles:
    per[target(p)][0] += c; per[target(p)][1] += 1
print("\nCPU s per target (compiles):")
for t, (c, n) in sorted(per.items(), key=lambda kv: -kv[1][0]):
    print(f"  {c:7.1f}  {n:3d} TUs  {t}")
print("\nheaviest compiles (CPU s, wall s):")
for c, e, p in sorted(compiles, reverse=True)[:25]:
    print(f"  {c:6.1f} {e:6.1f}  {p.replace('CMakeFiles/', '').replace('.dir/', ': ')}")
print("\nheaviest links (CPU s, wall s):")
for c, e, p in sorted(links, reverse=True)[:10]:
    print(f"  {c:6.1f} {e:6.1f}  {p}")
PY
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg); folder $dir"
