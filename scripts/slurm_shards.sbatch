#!/usr/bin/env bash
# One shard of an `mpcb run` per task of a Slurm job array; the shard is the task's index in the
# array, the number of shards the array's size. OUT must be on a file system every node sees.
#
#   OUT=/shared/results sbatch --array=0-39 scripts/slurm_shards.sbatch --drives 10000 --seed 1000
#   # then, once every task has ended:
#   sbatch --dependency=afterok:<job id> --wrap "build/bin/mpcb merge /shared/results /shared/results/shard-*"
#
# A task that is requeued (preempted, node failure) runs the same command into the same shard
# directory and continues it: finished drives are not driven again (docs/batch.md).
#SBATCH --job-name=mpcb-shards
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
: "${OUT:?set OUT to the results directory (shards go to OUT/shard-<i>)}"
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-<N-1> $0}"
# Under sbatch the script runs from a spool copy: find mpcb from the submit directory.
mpcb="${MPCB:-${SLURM_SUBMIT_DIR:-.}/build/bin/mpcb}"
first=${SLURM_ARRAY_TASK_MIN:-0}
count=${SLURM_ARRAY_TASK_COUNT:?Slurm did not say how many tasks the array has}
shard=$((SLURM_ARRAY_TASK_ID - first))
exec "$mpcb" run "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$shard/$count" --out "$OUT/shard-$shard"
