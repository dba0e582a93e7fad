#!/usr/bin/env bash
# Batch script of the merge job (submitted by scripts/slurm/submit.sh with afterok on the array):
# merges WORK/shard0..shard<N-1> into OUT and records its exit code in WORK/status/merge.rc.
# Usage: merge.sh TIPLAB WORK N OUT [--no-plots]
set -euo pipefail
tiplab="$1"
work="$2"
n="$3"
out="$4"
shift 4
shards=()
for ((i = 0; i < n; i++)); do shards+=("$work/shard$i"); done
echo "tiplab merge of $n shards into $out on $(hostname) (job ${SLURM_JOB_ID:-?})"
rc=0
"$tiplab" merge "${shards[@]}" --out "$out" "$@" || rc=$?
echo "$rc ${SLURM_JOB_ID:-?}" > "$work/status/merge.rc.tmp"
mv "$work/status/merge.rc.tmp" "$work/status/merge.rc"
echo "tiplab merge: exit $rc"
exit "$rc"
