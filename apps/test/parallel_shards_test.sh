#!/usr/bin/env bash
# Four shards run by GNU parallel (scripts/parallel_shards.sh) and merged give the summary of one
# run of the same drives, timings aside; so do four "Slurm array tasks" (scripts/slurm_shards.sbatch,
# run here with the variables Slurm sets).
# Usage: parallel_shards_test.sh MPCB WORKDIR OUTCOME_JQ SOURCE_DIR
set -euo pipefail
mpcb=$1 work=$2 outcome=$3 src=$4
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
run=(--scenario SD --drives 4 --seed 0)

MPCB=$mpcb "$src/scripts/parallel_shards.sh" -j 2 4 "$work/sharded" "${run[@]}" --jobs 1 >"$work/sharded.out" 2>&1 ||
  fail "parallel shards: $(cat "$work/sharded.out")"
[[ $(jq -c .shards "$work/sharded/summary.json") == '["0/4","1/4","2/4","3/4"]' ]] || fail "shards not merged"
"$mpcb" run "${run[@]}" --jobs 2 --out "$work/whole" >/dev/null 2>&1 || fail "the run of the whole failed"
diff <(jq -S -f "$outcome" "$work/whole/summary.json" | jq 'del(.shards)') \
     <(jq -S -f "$outcome" "$work/sharded/summary.json" | jq 'del(.shards)') ||
  fail "the merged shards differ from one run"
diff <(ls "$work/whole/drives") <(ls "$work/sharded/drives") || fail "other replays than the one run's"

# Slurm's array tasks 10..13 (as with sbatch --array=10-13): shards 0/4..3/4, no drive needed.
for task in 10 11 12 13; do
  OUT="$work/slurm" MPCB=$mpcb SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_COUNT=4 \
    SLURM_CPUS_PER_TASK=2 bash "$src/scripts/slurm_shards.sbatch" --scenario SD --drives 0 >/dev/null 2>&1 ||
    fail "slurm task $task"
done
"$mpcb" merge "$work/slurm" "$work"/slurm/shard-{0,1,2,3} >/dev/null || fail "merging the slurm shards"
[[ $(jq -c .shards "$work/slurm/summary.json") == '["0/4","1/4","2/4","3/4"]' ]] || fail "slurm shards"
echo "parallel shards test passed"
