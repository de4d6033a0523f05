#!/usr/bin/env bash
# Bad inputs that need files or directories to set up, each refused with a message naming the
# file, option or shard, and before any drive. No drive is run (--drives 0, or merge only).
# Usage: refusals_test.sh MPCB WORKDIR SOURCE_DIR CASE
set -uo pipefail
mpcb=$1 work=$2/$4 src=$3 case=$4
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL ($case): $*" >&2; exit 1; }
# expect_error PATTERN COMMAND...: the command fails and its stderr matches PATTERN (grep -E).
expect_error() {
  local pattern=$1
  shift
  if "$@" >"$work/out" 2>"$work/err"; then fail "accepted: $*"; fi
  grep -Eq -- "$pattern" "$work/err" || fail "expected /$pattern/, got: $(cat "$work/err")"
  ! grep -q "drives done" "$work/err" || fail "drove before refusing"
}
# A summary of a run of no drives, edited by jq: what merge reads.
shard() {  # shard NAME JQ_EDIT
  "$mpcb" run --scenario SD --drives 0 --out "$work/$1" >/dev/null 2>&1 || fail "run of no drives failed"
  jq "$2" "$work/$1/summary.json" >"$work/$1/s" && mv "$work/$1/s" "$work/$1/summary.json"
}

case $case in
  out_empty) expect_error "results directory: the name is empty" "$mpcb" run --drives 1 --out "" ;;
  out_is_a_file)
    touch "$work/file"
    expect_error "results directory $work/file: exists and is not a directory" "$mpcb" run --drives 1 --out "$work/file" ;;
  out_locked)
    # This shell holds the lock (as a running mpcb would) while mpcb tries to take it.
    mkdir -p "$work/busy"
    exec {lock}>"$work/busy/.lock"
    flock -n $lock || fail "cannot take the lock"
    expect_error "results directory $work/busy: in use by another mpcb run" "$mpcb" run --drives 1 --out "$work/busy" ;;
  out_holds_other_results)
    mkdir -p "$work/old" && echo '{}' >"$work/old/summary.json"
    expect_error "holds results but no run.json" "$mpcb" run --drives 1 --out "$work/old" ;;
  config_device) expect_error "configuration file '/dev/zero': is not a regular file" "$mpcb" run --config /dev/zero --out "$work/r" ;;
  config_directory) expect_error "configuration file '$work': is a directory" "$mpcb" run --config "$work" --out "$work/r" ;;
  scenario_directory) expect_error "$work: is a directory, not a file \(the scenario file\)" "$mpcb" run --scenario-file "$work" --out "$work/r" ;;
  scenario_name_escapes)
    printf 'scenario: SD\nname: ../../outside\n' >"$work/sc.yaml"
    expect_error "$work/sc.yaml:2:7: name: '../../outside' starts with '.'" "$mpcb" run --scenario-file "$work/sc.yaml" --out "$work/r" ;;
  scenario_names_twice)
    expect_error "two scenarios are named 'SD'" "$mpcb" run --scenario-file "$src/scenarios/SD.yaml" \
      --scenario-file "$src/scenarios/SD.yaml" --drives 1 --out "$work/r" ;;
  merge_overlap)
    shard a '.drives_per_scenario = 4 | .shards = ["0/2"]'
    shard b '.drives_per_scenario = 4 | .shards = ["1/4"]'
    expect_error "$work/b: shard 1/4 \(drives 1..1\) overlaps shard 0/2 \(drives 0..1\) of $work/a" \
      "$mpcb" merge "$work/m" "$work/a" "$work/b" ;;
  merge_missing)
    shard a '.drives_per_scenario = 4 | .shards = ["0/4"]'
    shard b '.drives_per_scenario = 4 | .shards = ["3/4"]'
    expect_error "drives 1..2 of 0..3 are in no shard given" "$mpcb" merge "$work/m" "$work/a" "$work/b"
    "$mpcb" merge --partial "$work/m" "$work/a" "$work/b" >/dev/null || fail "--partial refused"
    [[ $(jq -c .shards "$work/m/summary.json") == '["0/4","3/4"]' ]] || fail "--partial: $(cat "$work/m/summary.json")" ;;
  merge_other_seed)
    shard a '.drives_per_scenario = 4 | .shards = ["0/2"]'
    shard b '.drives_per_scenario = 4 | .shards = ["1/2"] | .base_seed = 1000'
    expect_error "$work/b: base seed 1000 differs from 0 of $work/a" "$mpcb" merge "$work/m" "$work/a" "$work/b" ;;
  merge_other_scenario)
    shard a '.drives_per_scenario = 4 | .shards = ["0/2"]'
    printf 'scenario: SD\nroad: {width: 7}\n' >"$work/wide.yaml"
    "$mpcb" run --scenario-file "$work/wide.yaml" --drives 0 --out "$work/b" >/dev/null 2>&1 || fail "run failed"
    jq '.drives_per_scenario = 4 | .shards = ["1/2"]' "$work/b/summary.json" >"$work/s" && mv "$work/s" "$work/b/summary.json"
    expect_error "$work/b: scenario SD has definition [0-9a-f]{16}, not [0-9a-f]{16} .*another scenario file" \
      "$mpcb" merge "$work/m" "$work/a" "$work/b" ;;
  merge_path_escapes)
    shard a '.scenarios.SD.saved_drives = ["drives/../../../etc/passwd"]'
    expect_error "$work/a/summary.json: scenarios.SD.saved_drives: 'drives/../../../etc/passwd' is not drives/SD_<seed>.json" \
      "$mpcb" merge "$work/m" "$work/a" ;;
  report_path_escapes)
    shard a '.scenarios.SD.saved_drives = ["drives/../../../etc/SD_0.json"]'
    expect_error "saved_drives: 'drives/../../../etc/SD_0.json' is not named drives/SD_<seed>.json" \
      "$mpcb" report "$work/a" --out "$work/r.html" ;;
  report_out_directory)
    shard a '.'
    mkdir -p "$work/html"
    expect_error "report: $work/html is a directory" "$mpcb" report "$work/a" --out "$work/html"
    [[ -z $(ls -A "$work/html") ]] || fail "left $(ls -A "$work/html")"
    ! ls "$work" | grep -q tmp || fail "left a temporary: $(ls "$work")" ;;
  *) fail "unknown case" ;;
esac
echo "$case: refused as expected"
