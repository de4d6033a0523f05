#!/usr/bin/env bash
# A disk that fills up during a run is an error naming the file, never exit 0 with a summary.
# A file size limit (ulimit -f, with SIGXFSZ ignored) fails write() as a full disk does.
# Usage: run_write_error_test.sh MPCB WORKDIR
set -uo pipefail
mpcb=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
trap '' XFSZ
(ulimit -f 16 && exec "$mpcb" run --scenario SD --drives 1 --seed 0 --jobs 1 --out "$work/full") \
  >"$work/out" 2>"$work/err"
status=$?
if [[ $status == 0 ]]; then echo "FAIL: exit 0 on a full disk"; cat "$work/out"; exit 1; fi
if ! grep -Eq "^mpcb: cannot write $work/full/(drives|records)/SD_0.json: writing: File too large" "$work/err"; then
  echo "FAIL: the error does not name the file:"; cat "$work/err"; exit 1
fi
if [[ -e $work/full/summary.json ]]; then echo "FAIL: a summary was written"; exit 1; fi
# Temporaries are hidden files ".NAME.tmp.*" (sim/batch/atomic_file.cpp); match names, not paths
# (the work directory itself may lie under /tmp).
left=$(find "$work/full/drives" "$work/full/records" -name '*.tmp.*')
if [[ -n $left ]]; then echo "FAIL: temporaries left: $left"; exit 1; fi
echo "write error test passed (exit $status)"
