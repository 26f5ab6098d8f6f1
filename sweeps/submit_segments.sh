#!/bin/sh
# Renders one long animation on a Slurm cluster: an N-task array renders its segments
# (sweeps/segments.sbatch), then a merge job that starts only when every task succeeded
# (--dependency=afterok) joins them into OUT.mp4 without re-encoding. Prints both job ids.
# Run from the repository root; the segments and the logs go to OUT.parts/.
#
#   sweeps/submit_segments.sh SCENE OUT.mp4 [N [render flags...]]
#   sweeps/submit_segments.sh scenes/fast_top.toml output/fast.mp4 8 --size 1920x1080 --fps 60
#
# Resume after a failed task: run the same command again (segments already rendered are kept).
set -eu
if [ $# -lt 2 ]; then
  echo "usage: $0 SCENE OUT.mp4 [N [render flags...]]" >&2
  exit 2
fi
scene=$1
out=$2
n=${3:-8}
if [ $# -ge 3 ]; then shift 3; else shift $#; fi
parts="${out%.mp4}.parts"
mkdir -p "$parts"
toptrace=${TOPTRACE:-./build/toptrace}
array=$(sbatch --parsable --array=1-"$n" --output="$parts/slurm-%A_%a.out" \
  "$(dirname "$0")/segments.sbatch" "$scene" "$parts" "$n" "$@")
array=${array%%;*}
merge=$(sbatch --parsable --job-name=toptrace-merge --dependency=afterok:"$array" \
  --output="$parts/slurm-%j-merge.out" \
  --wrap "exec '$toptrace' merge '$out' '$parts'/seg-*.mp4")
echo "segments: job array $array ($n tasks); merge: job ${merge%%;*} into $out"
