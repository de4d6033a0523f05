#!/usr/bin/env bash
# Regenerates the README's replay screenshots docs/img/<SC>.png from a results DIR.
#   scripts/report_screenshots.sh [RESULTS_DIR] [SC=t ...]
# Without RESULTS_DIR: fixture results (report/test/fixture.cpp), until real runs are committed to
# this. SC=t picks the moment (seconds) for a scenario; otherwise the script picks a busy one.
# Needs a build (build/bin/mpcb, build/bin/report_fixture) and scripts/setup.sh having run.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${BUILD:-$root/build}"
work="$build/report_screenshots"
mkdir -p "$work"
if [[ $# -gt 0 && "$1" != *=* ]]; then
  results="$1"
  shift
else
  results="$work/fixture_results"
  rm -rf "$results"
  "$build/bin/report_fixture" "$results"
  # The fixture's TI_0 waits for a crossing vehicle at 8.4 s (the paper's Fig. (a)), SD_0 stops at 25 s.
  set -- TI=8.4 SD=25 "$@"
fi
"$build/bin/mpcb" report "$results" --out "$work/report.html"
node "$root/report/test/screenshots.mjs" "$work/report.html" "$root/docs/img" "$@"
