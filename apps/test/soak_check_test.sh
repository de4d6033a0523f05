#!/usr/bin/env bash
# scripts/soak_check.py passes a clean run and fails one with a missing record, a non-finite
# value, or resident memory that grows across the drives.
set -euo pipefail
mpcb=$1 check=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"
"$mpcb" run --scenario SD --drives 10 --seed 2000 --jobs 2 --out "$work/run" 2>"$work/run.err"
python3 "$check" "$work/run" >"$work/ok.json" 2>"$work/ok.err" || fail "a clean run failed: $(cat "$work/ok.err")"
jq -e '.drives == 10 and (.rss_mib.max > 0)' "$work/ok.json" >/dev/null || fail "wrong figures: $(cat "$work/ok.json")"

broken() {  # a copy of the run, changed by $1 (a command run in the copy), must fail with $2 in the message
  rm -rf "$work/bad" && cp -r "$work/run" "$work/bad"
  (cd "$work/bad" && eval "$1")
  if python3 "$check" "$work/bad" >/dev/null 2>"$work/bad.err"; then fail "passed with: $1"; fi
  grep -q "$2" "$work/bad.err" || fail "'$1': expected '$2' in: $(cat "$work/bad.err")"
}
broken 'rm records/SD_2004.json' 'SD_2004.json: missing'
broken "sed -i 's/\"rss_mib\":[0-9.e+]*/\"rss_mib\":NaN/' records/SD_2001.json" 'rss_mib is not a finite number'
replay=$(jq -r '.replay' "$work"/run/records/*.json | grep -m1 drives/)
broken "sed -i '0,/\"build_ms\":[0-9.e+-]*/s//\"build_ms\":null/' $replay" 'is not a finite number'
# The drives that ended last use 100 MiB more.
broken 'for f in $(ls -tr records/*.json | tail -4); do jq -c ".memory.rss_mib += 100" $f >$f.t && mv $f.t $f; done' \
  'resident memory grew'
echo "soak check: passed the clean run and failed each broken copy"
