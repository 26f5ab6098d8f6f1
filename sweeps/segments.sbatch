#!/bin/sh
# One long animation as a Slurm job array: array task I renders segment I of N (whole GOPs,
# starting on a key frame) into PARTS/seg-I.mp4. A segment already there is complete (every MP4
# is written under a temporary name and renamed when whole), so a resubmitted array renders only
# the missing ones. Submit it with sweeps/submit_segments.sh, which adds the dependent merge job;
# by hand:
#
#   sbatch --array=1-N sweeps/segments.sbatch SCENE PARTS N [render flags...]
#
# Options given to sbatch override these.
#SBATCH --job-name=toptrace-segment
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%A_%a.out
set -eu
scene=$1
parts=$2
n=$3
shift 3
i=${SLURM_ARRAY_TASK_ID:?run as an array task: sbatch --array=1-N}
mkdir -p "$parts"
if [ -f "$parts/seg-$i.mp4" ]; then
  echo "segment $i/$n: $parts/seg-$i.mp4 is already there"
  exit 0
fi
exec "${TOPTRACE:-./build/toptrace}" render "$scene" --mp4 "$parts/seg-$i.mp4" --segment "$i/$n" \
  --quiet "$@"
