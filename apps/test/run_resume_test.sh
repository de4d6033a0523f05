#!/usr/bin/env bash
# A run killed (kill -9) or stopped (SIGINT) keeps every finished drive; running the same command
# again (or with --resume) drives only the rest, and the summary equals that of one uninterrupted
# run with other --jobs, timings aside.
# Usage: run_resume_test.sh MPCB WORKDIR OUTCOME_JQ
set -euo pipefail
mpcb=$1 work=$2 outcome=$3
rm -rf "$work" && mkdir -p "$work"
run=("$mpcb" run --scenario SD --drives 2 --seed 0 --jobs 1)
fail() { echo "FAIL: $*" >&2; exit 1; }
wait_for() {  # wait_for CONDITION...: up to 120 s
  for _ in $(seq 1200); do "$@" && return 0; sleep 0.1; done
  fail "timed out waiting for: $*"
}
records() { ls "$1/records" 2>/dev/null | wc -l; }
has_record() { (($(records "$1") >= 1)); }

# kill -9 while the second drive runs: the first one's record is whole, there is no summary.
"${run[@]}" --out "$work/killed" >"$work/killed.out" 2>"$work/killed.err" &
pid=$!
wait_for has_record "$work/killed"
kill -9 $pid
wait $pid 2>/dev/null || true
[[ $(records "$work/killed") == 1 ]] || fail "kill -9: expected 1 record, found $(records "$work/killed")"
[[ ! -e $work/killed/summary.json ]] || fail "kill -9 left a summary of an unfinished run"
jq -e '.format == "mpcb-drive/1"' "$work"/killed/records/*.json >/dev/null || fail "the record is not whole"
"${run[@]}" --out "$work/killed" >"$work/killed2.out" 2>"$work/killed2.err" || fail "resume after kill -9 failed"
grep -q "1 of 2 drives were recorded in $work/killed by an earlier run" "$work/killed2.err" ||
  fail "resume after kill -9 did not say it continued: $(cat "$work/killed2.err")"

# SIGINT during the first drive: it ends, no other starts, the run says what it kept. (On a loaded
# machine the signal can arrive before the first drive has started: then none is kept.)
"${run[@]}" --out "$work/stopped" >"$work/stopped.out" 2>"$work/stopped.err" &
pid=$!
wait_for grep -q "^mpcb run:" "$work/stopped.err"
kill -INT $pid
status=0
wait $pid || status=$?
[[ $status == 130 ]] || fail "SIGINT: exit $status, expected 130; $(cat "$work/stopped.err")"
kept=$(sed -n 's/.*stopped; \([0-9]*\) of 2 drives are kept in .*/\1/p' "$work/stopped.err")
[[ $kept == 0 || $kept == 1 ]] || fail "SIGINT: $(cat "$work/stopped.err")"
[[ $(records "$work/stopped") == "$kept" ]] || fail "SIGINT: said $kept kept, found $(records "$work/stopped") records"
[[ ! -e $work/stopped/summary.json ]] || fail "SIGINT left a summary of an unfinished run"
"${run[@]}" --resume --out "$work/stopped" >/dev/null 2>"$work/stopped2.err" || fail "--resume failed"

# One uninterrupted run on two jobs: the same summary, timings aside.
"$mpcb" run --scenario SD --drives 2 --seed 0 --jobs 2 --out "$work/whole" >/dev/null 2>&1 || fail "whole run failed"
for d in killed stopped; do
  diff <(jq -S -f "$outcome" "$work/whole/summary.json") <(jq -S -f "$outcome" "$work/$d/summary.json") ||
    fail "$d: the resumed summary differs from the uninterrupted one"
  diff <(ls "$work/whole/drives") <(ls "$work/$d/drives") || fail "$d: other replays than the uninterrupted run's"
done
# A different run into a directory that holds one is refused, naming what differs.
if "$mpcb" run --scenario SD --drives 2 --seed 5 --out "$work/whole" 2>"$work/other.err"; then
  fail "another run was accepted into a results directory"
fi
grep -q "holds another run: base_seed is 0 there, 5 here" "$work/other.err" || fail "$(cat "$work/other.err")"
echo "resume test passed"
