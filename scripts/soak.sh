#!/usr/bin/env bash
# A soak: many drives of all four scenarios on seeds never tuned on, then the checks of
# scripts/soak_check.py (every drive recorded, nothing non-finite, memory flat).
#
#   scripts/soak.sh OUT [mpcb run options…]
#   default options: --scenario all --drives 250 --seed 2000 --jobs 2 (1000 drives)
#
# Interrupted, the same command continues where it stopped (docs/batch.md).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
mpcb="${MPCB:-$here/build/bin/mpcb}"
(($# >= 1)) || { echo "usage: $0 OUT [mpcb run options…]" >&2; exit 2; }
out=$1
shift
(($# > 0)) || set -- --scenario all --drives 250 --seed 2000 --jobs 2
start=$(date +%s)
"$mpcb" run "$@" --out "$out"
echo "soak: the run took $(($(date +%s) - start)) s" >&2
python3 "$here/scripts/soak_check.py" "$out" | tee "$out/soak.json"
