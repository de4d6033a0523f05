#!/usr/bin/env bash
# Runs the N shards of one `mpcb run` with GNU parallel (on this machine, or on others with
# --sshlogin) and merges them: OUT/shard-<i>/ per shard, OUT/summary.json of the whole run.
#
#   scripts/parallel_shards.sh [-j JOBS] [-S SSHLOGINS] N OUT [mpcb run options…]
#   scripts/parallel_shards.sh -j 2 4 results/sharded --drives 100 --seed 1000 --jobs 1
#   scripts/parallel_shards.sh -S 8/host1,8/host2 40 /shared/results --drives 10000 --jobs 1
#
# -j: shards run at once per machine (default: one per core); -S: GNU parallel's --sshlogin
# (e.g. "8/host1,8/host2"; ":" is this machine). Hosts run $MPCB (default: build/bin/mpcb of this
# checkout, the same path on every host) and must see OUT at the same path (a shared file
# system). Running the same command again continues every shard where it stopped
# (docs/batch.md) and merges again; a failed shard fails the whole command after the others end.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
mpcb="${MPCB:-$here/build/bin/mpcb}"
jobs="100%"
sshlogin=()
while getopts "j:S:" opt; do
  case $opt in
    j) jobs=$OPTARG ;;
    S) sshlogin=(--sshlogin "$OPTARG") ;;
    *) echo "usage: $0 [-j JOBS] [-S SSHLOGINS] N OUT [mpcb run options…]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if (($# < 2)) || ! [[ $1 =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 [-j JOBS] [-S SSHLOGINS] N OUT [mpcb run options…] (N: number of shards ≥ 1)" >&2
  exit 2
fi
n=$1 out=$2
shift 2
command -v parallel >/dev/null || { echo "$0: GNU parallel is missing (scripts/setup.sh installs it)" >&2; exit 1; }
mkdir -p "$out"
# One job per shard; each writes its own directory, so shards never share a file. --halt: stop
# starting shards once one failed (those running end; a rerun continues them).
parallel --jobs "$jobs" "${sshlogin[@]}" --halt soon,fail=1 --line-buffer --tagstring "shard {}/$n" \
  "$mpcb" run "$@" --shard "{}/$n" --out "$out/shard-{}" ::: $(seq 0 $((n - 1)))
shards=()
for ((i = 0; i < n; i++)); do shards+=("$out/shard-$i"); done
"$mpcb" merge "$out" "${shards[@]}"
