#!/usr/bin/env bash
# Where a sweep submitted by scripts/slurm/submit.sh stands: each shard and the merge, and which
# failed (with the end of its log).
# Usage: scripts/slurm/status.sh OUT      (OUT as given to submit.sh; its jobs live in OUT.slurm/)
# Exit: 0 merged, 1 a shard or the merge failed (or ended without recording an exit), 3 still
# pending or running, 2 usage error.
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: $0 OUT" >&2
  exit 2
fi
work="${1%/}.slurm"
if [ ! -f "$work/jobs" ]; then
  echo "status: no $work/jobs: nothing was submitted for ${1%/} by scripts/slurm/submit.sh" >&2
  exit 2
fi
experiment="" out="" shards="" array_job="" merge_job=""
# shellcheck source=/dev/null
source "$work/jobs"  # experiment, out, shards, array_job, merge_job (written by submit.sh)
if [ -z "$shards" ] || [ -z "$array_job" ] || [ -z "$merge_job" ]; then
  echo "status: $work/jobs is incomplete" >&2
  exit 2
fi

# Our jobs still known to Slurm, one line per array task: "<id> <STATE>".
queue=""
have_queue=0
if queue="$(squeue -h -r -u "$(id -un)" -o "%i %T" 2>/dev/null)"; then have_queue=1; fi
queued_state() { awk -v id="$1" '$1 == id { print tolower($2) }' <<< "$queue"; }

# "<exit code>" of a finished job step recorded by shard.sh / merge.sh for job $2, else "".
recorded_rc() {
  local rc job
  [ -f "$1" ] || return 0
  read -r rc job < "$1" || true
  [ "$job" = "$2" ] && echo "$rc"
  return 0
}

show_log_tail() {
  [ -f "$1" ] && tail -n 5 "$1" | sed 's/^/    | /'
  return 0
}

echo "experiment: $experiment -> $out ($shards shards; array job $array_job, merge job $merge_job)"
failed=()
active=0
for ((i = 0; i < shards; i++)); do
  log="$work/logs/shard_${array_job}_$i.out"
  rc="$(recorded_rc "$work/status/shard$i.rc" "$array_job")"
  q="$(queued_state "${array_job}_$i")"
  if [ "$rc" = 0 ]; then
    echo "shard $i: done"
  elif [ -n "$rc" ]; then
    echo "shard $i: FAILED with exit $rc (log: $log)"
    show_log_tail "$log"
    failed+=("shard $i")
  elif [ -n "$q" ]; then
    echo "shard $i: $q"
    active=1
  elif [ "$have_queue" = 1 ]; then
    echo "shard $i: FAILED: ended without recording an exit (time limit, node failure, or could not start; log: $log)"
    show_log_tail "$log"
    failed+=("shard $i")
  else
    echo "shard $i: unknown (squeue failed and no exit recorded)"
    active=1
  fi
done

log="$work/logs/merge_${merge_job}.out"
rc="$(recorded_rc "$work/status/merge.rc" "$merge_job")"
q="$(queued_state "$merge_job")"
if [ "$rc" = 0 ]; then
  echo "merge: done -> $out"
elif [ -n "$rc" ]; then
  echo "merge: FAILED with exit $rc (log: $log)"
  show_log_tail "$log"
  failed+=("the merge")
elif [ -n "$q" ]; then
  if [ ${#failed[@]} -gt 0 ] && [ "$active" = 0 ]; then
    # submit.sh asked Slurm to cancel it (--kill-on-invalid-dep=yes), which it does within a
    # scheduling pass; a cluster that ignores the request keeps it pending for ever.
    echo "merge: $q, can never start (a shard failed); Slurm cancels it shortly, else: scancel $merge_job"
  else
    echo "merge: $q (after all shards succeed)"
    active=1
  fi
elif [ ${#failed[@]} -gt 0 ]; then
  echo "merge: not run (a shard failed, so Slurm cancelled it)"
elif [ "$have_queue" = 1 ]; then
  echo "merge: FAILED: ended without recording an exit (log: $log)"
  show_log_tail "$log"
  failed+=("the merge")
else
  echo "merge: unknown (squeue failed and no exit recorded)"
  active=1
fi

if [ ${#failed[@]} -gt 0 ]; then
  list="$(printf '%s, ' "${failed[@]}")"
  list="${list%, }"
  if [ "$active" = 1 ]; then
    echo "result: FAILED: $list (others still running); the merge will not run"
  elif [ "${failed[*]}" = "the merge" ]; then
    echo "result: FAILED: the merge (see its log); the shards are done: submit again to merge them"
  else
    echo "result: FAILED: $list; the merge was not run. Fix the cause and submit again: finished cases are kept"
  fi
  exit 1
fi
if [ "$active" = 1 ]; then
  echo "result: in progress"
  exit 3
fi
echo "result: merged into $out"
exit 0
