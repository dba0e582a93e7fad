#!/usr/bin/env bash
# Batch script of one array task (submitted by scripts/slurm/submit.sh, not by hand): runs shard
# $SLURM_ARRAY_TASK_ID of N and records its exit code in WORK/status/shard<I>.rc as
# "<exit code> <array job id>", which scripts/slurm/status.sh reads.
# Usage: shard.sh TIPLAB EXPERIMENT WORK N
set -euo pipefail
tiplab="$1"
experiment="$2"
work="$3"
n="$4"
i="${SLURM_ARRAY_TASK_ID:?shard.sh runs as a task of a Slurm job array (see scripts/slurm/submit.sh)}"
job="${SLURM_ARRAY_JOB_ID:-?}"
# Unset unless the job asked for --cpus-per-task (submit.sh always does): one thread then.
threads="${SLURM_CPUS_PER_TASK:-1}"
echo "tiplab shard $i/$n of $experiment on $(hostname) with $threads threads (array job $job)"
rc=0
"$tiplab" run "$experiment" --out "$work/shard$i" --shard "$i/$n" --threads "$threads" \
  --quiet --no-plots || rc=$?
echo "$rc $job" > "$work/status/shard$i.rc.tmp"
mv "$work/status/shard$i.rc.tmp" "$work/status/shard$i.rc"
echo "tiplab shard $i/$n: exit $rc"
exit "$rc"
