#!/bin/sh
# A sweep as a Slurm job array: each array task runs its shard of the sweep's jobs (task k of N
# runs shard k+1 of N: jobs k, k+N, k+2N, ...), toptrace reading SLURM_ARRAY_TASK_ID and
# SLURM_ARRAY_TASK_COUNT itself. Submit from the repository root; resubmitting resumes (complete
# jobs are skipped). Then merge: ./build/toptrace sweep SWEEP -o OUT --merge
#
#   sbatch sweeps/sweep.sbatch [SWEEP.toml [OUT]]
#
# Options given to sbatch override these.
#SBATCH --job-name=toptrace-sweep
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%A_%a.out
set -eu
sweep=${1:-sweeps/awakened_spins.toml}
out=${2:-output/sweep}
exec "${TOPTRACE:-./build/toptrace}" sweep "$sweep" -o "$out" --quiet
