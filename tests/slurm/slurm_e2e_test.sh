#!/usr/bin/env bash
# End to end on a real Slurm: a private single-node cluster (munged, slurmctld and slurmd on
# loopback, its own ports, key and state in a scratch folder, started as children of this script
# and stopped by PID on every exit path) runs scripts/slurm/submit.sh on the tiny experiment:
#   1. 3 shards + the dependent merge give the bytes of a one-process run (provenance excepted);
#      the sweep is submitted with a relative path and the one-process run with an absolute one.
#   2. with shard 1 made to fail, the merge never runs, Slurm cancels it (no cluster-wide
#      kill_invalid_depend here: submit.sh's --kill-on-invalid-dep does it) and the status names
#      shard 1;
#   3. submitted again with the fault fixed, it resumes the finished shards and merges to the same
#      bytes; a second submission into the same folder is refused while the first is queued.
# Installs Debian's slurm-wlm and munge when missing. Needs root; exits 77 (CTest: skipped)
# without. Usage: slurm_e2e_test.sh TIPLAB SOURCE_DIR        (about a minute)
set -euo pipefail
tiplab="$(realpath -e "$1")"
src="$(realpath -e "$2")"
experiment_rel="tests/experiments/data/tiny_experiment.yaml"  # 12 cases, 2 ground truths
shards=3
wait_s=120  # per sweep; the tiny one takes about 8 s on 2 cores

say() { echo "slurm_e2e: [$SECONDS s] $*"; }
fail() {
  echo "slurm_e2e: FAILED: $*" >&2
  exit 1
}

if [ "$(id -u)" -ne 0 ]; then
  say "SKIPPED: needs root (it installs slurm-wlm and munge when missing and runs munged,"
  say "slurmctld and slurmd as root); run the suite as root, as CI does, to include it"
  exit 77
fi

# --- Install Debian's Slurm and MUNGE when missing (apt starts no daemons we rely on).
binaries=(/usr/sbin/munged /usr/bin/munge /usr/sbin/slurmctld /usr/sbin/slurmd /usr/bin/sbatch
  /usr/bin/squeue /usr/bin/sinfo /usr/bin/scancel /usr/bin/scontrol)
missing=0
for b in "${binaries[@]}"; do [ -x "$b" ] || missing=1; done
if [ "$missing" = 1 ]; then
  say "installing slurm-wlm and munge (Debian packages)"
  export DEBIAN_FRONTEND=noninteractive
  apt_install() {
    apt-get install -y -qq --no-install-recommends -o DPkg::Lock::Timeout=300 slurm-wlm munge
  }
  apt_install > /dev/null || { apt-get update -qq && apt_install > /dev/null; } ||
    fail "could not install slurm-wlm and munge"
  for b in "${binaries[@]}"; do [ -x "$b" ] || fail "$b missing after installing slurm-wlm and munge"; done
fi

# --- Scratch folder and the daemons' PIDs; cleanup runs on every exit path.
scratch="$(mktemp -d /tmp/tiplab_slurm_e2e.XXXXXX)"
chmod 0755 "$scratch"  # munged refuses a socket folder that is not world-executable
conf="$scratch/slurm.conf"
pids=()  # started daemons, in start order
child=""  # the long step now running (see run_child)

# Runs a long step (output to the file $1) as a background child and waits for it, so that
# INT/TERM reach the traps at once (bash defers them during a foreground command) and cleanup can
# stop the step. (Not `run_child ... > file`: the traps would then write into that file.)
run_child() {
  local rc=0 log="$1"
  shift
  "$@" > "$log" 2>&1 &
  child=$!
  wait "$child" || rc=$?
  child=""
  return "$rc"
}

# PIDs of processes (other than this shell) whose environment names our slurm.conf: the
# slurmstepd and job processes that slurmd started for this cluster, should any outlive it.
# (In a subshell without SLURM_CONF, so that grep and sed do not find themselves.)
our_processes() {
  (
    unset SLURM_CONF
    grep -lzxF "SLURM_CONF=$conf" /proc/[0-9]*/environ 2> /dev/null |
      sed 's|^/proc/\([0-9]*\)/environ$|\1|' | grep -vx "$$"
  )
  return 0
}

# Of those, the job processes: not a daemon nor a daemon's helper (slurmctld's slurmscriptd).
job_processes() {
  local p stat pp
  for p in $(our_processes); do
    stat="$(cat "/proc/$p/stat" 2> /dev/null)" || continue  # "pid (comm) state ppid ..."
    read -r _ pp _ <<< "${stat##*) }"
    printf '%s\n' "${pids[@]}" | grep -qxF -e "$p" -e "${pp:-none}" || echo "$p"
  done
  return 0
}

stop_pid() {  # TERM, up to 15 s, then KILL; reaps the child
  local pid="$1" k
  kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null; return 0; }
  kill -TERM "$pid" 2>/dev/null
  for ((k = 0; k < 150; k++)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  return 0
}

cleanup() {
  local rc=$? k i p
  set +e
  trap - EXIT INT TERM
  [ -n "$child" ] && stop_pid "$child"
  if [ ${#pids[@]} -ge 2 ]; then
    # Cancel whatever is left of our jobs (on this private cluster only) and let them drain:
    # the queue empty and no job process (slurmstepd, batch script) left but the daemons.
    scancel --full -u root 2> /dev/null
    for ((k = 0; k < 100; k++)); do
      [ -z "$(squeue -h -o %i 2> /dev/null)" ] && [ -z "$(job_processes)" ] && break
      sleep 0.2
    done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do stop_pid "${pids[$i]}"; done  # slurmd first
  for p in ${pids[@]+"${pids[@]}"}; do
    if kill -0 "$p" 2>/dev/null; then
      echo "slurm_e2e: FAILED: daemon $p still running after stop" >&2
      [ "$rc" -ne 0 ] || rc=1
    fi
  done
  left="$(our_processes)"
  if [ -n "$left" ]; then
    echo "slurm_e2e: processes of the test cluster outlived it (killed now): $left" >&2
    for p in $left; do kill -KILL "$p" 2>/dev/null; done
    [ "$rc" -ne 0 ] || { echo "slurm_e2e: FAILED: see above" >&2; rc=1; }
  fi
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    for f in "$scratch"/log/*.log "$scratch"/*.slurm/logs/*.out; do
      [ -f "$f" ] || continue
      echo "---- ${f#"$scratch"/} (last 15 lines)" >&2
      tail -n 15 "$f" >&2
    done
  fi
  [ ${#pids[@]} -gt 0 ] && say "daemons stopped (PIDs ${pids[*]})"
  if [ "${TIPLAB_KEEP_SCRATCH:-0}" = 1 ]; then say "scratch kept: $scratch"; else rm -rf "$scratch"; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# Two free loopback ports from a random base, so that another cluster (or a second run of this
# test) on the machine is left alone.
port_busy() { (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
ctl_port=""
for ((k = 0; k < 50; k++)); do
  p=$((20000 + RANDOM % 20000))
  if ! port_busy "$p" && ! port_busy $((p + 1)); then ctl_port=$p; break; fi
done
[ -n "$ctl_port" ] || fail "no two free ports found on 127.0.0.1"
node_port=$((ctl_port + 1))

# --- MUNGE with a private key and socket.
mkdir -p "$scratch/munge" "$scratch/log" "$scratch/run" "$scratch/state" "$scratch/spool"
chmod 0700 "$scratch/state" "$scratch/spool"
chmod 0755 "$scratch/munge"
head -c 1024 /dev/urandom > "$scratch/munge/munge.key"
chmod 0400 "$scratch/munge/munge.key"
socket="$scratch/munge/munge.socket"
/usr/sbin/munged -F --key-file="$scratch/munge/munge.key" --socket="$socket" \
  --pid-file="$scratch/run/munged.pid" --log-file="$scratch/log/munged.log" \
  --seed-file="$scratch/munge/munged.seed" > "$scratch/log/munged.out" 2>&1 &
pids+=($!)
for ((k = 0; ; k++)); do
  munge -n -S "$socket" 2> /dev/null | unmunge -S "$socket" > /dev/null 2>&1 && break
  [ "$k" -lt 100 ] || fail "munged did not answer within 10 s"
  kill -0 "${pids[0]}" 2> /dev/null || fail "munged exited at start"
  sleep 0.1
done

# --- A single-node cluster on localhost; the clients find it through SLURM_CONF.
cpus="$(nproc)"
mem_mb=$(($(awk '/^MemTotal:/ { print $2 }' /proc/meminfo) / 1024 / 2))
cat > "$conf" << EOF
# tiplab end-to-end test cluster (written by tests/slurm/slurm_e2e_test.sh)
ClusterName=tiplabe2e
SlurmctldHost=localhost
SlurmctldPort=$ctl_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/run/slurmctld.pid
SlurmdPidFile=$scratch/run/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
NodeName=localhost CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=e2e Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$conf"
/usr/sbin/slurmctld -D -f "$conf" > "$scratch/log/slurmctld.out" 2>&1 &
pids+=($!)
/usr/sbin/slurmd -D -N localhost -f "$conf" > "$scratch/log/slurmd.out" 2>&1 &
pids+=($!)
for ((k = 0; ; k++)); do
  state="$(sinfo -h -n localhost -o %T 2> /dev/null || true)"
  [ "$state" = idle ] && break
  [ "$k" -lt 300 ] || fail "node not idle within 60 s (state '$state')"
  for p in "${pids[@]}"; do kill -0 "$p" 2> /dev/null || fail "a daemon exited at start (PID $p)"; done
  sleep 0.2
done
say "cluster up: ports $ctl_port/$node_port, $cpus CPUs, daemons ${pids[*]}, scratch $scratch"

# --- The reference: one process, absolute experiment path.
run_child "$scratch/single.txt" "$tiplab" run "$src/$experiment_rel" --out "$scratch/single" \
  --threads 1 --quiet --no-plots || { cat "$scratch/single.txt"; fail "the one-process run failed"; }
cd "$src"  # submit as a user would, from the repo root

# --- 1. The sweep through submit.sh, typed from the repo root with a relative path.
rc=0
run_child "$scratch/ok.txt" scripts/slurm/submit.sh "$experiment_rel" "$shards" --out "$scratch/ok" \
  --tiplab "$tiplab" --no-plots --wait --timeout "$wait_s" || rc=$?
cat "$scratch/ok.txt"
[ "$rc" = 0 ] || fail "submit.sh --wait exited $rc on the good sweep"
grep -q "^result: merged into $scratch/ok\$" "$scratch/ok.txt" || fail "no 'result: merged' line"
logs=("$scratch"/ok.slurm/logs/shard_*.out)
[ ${#logs[@]} = "$shards" ] || fail "expected $shards shard logs in $scratch/ok.slurm/logs"
diff -r -x provenance.json "$scratch/single" "$scratch/ok" ||
  fail "the merged Slurm sweep differs from the one-process run"
say "1/3: $shards Slurm shards and the dependent merge gave the one-process run's bytes"

# --- 2. Shard 1 fails (a tiplab that exits 1 for it and runs the real one otherwise).
cat > "$scratch/failing_tiplab" << EOF
#!/bin/sh
case " \$* " in *" --shard 1/$shards "*) echo "injected failure of shard 1" >&2; exit 1 ;; esac
exec "$tiplab" "\$@"
EOF
chmod +x "$scratch/failing_tiplab"
rc=0
run_child "$scratch/bad.txt" scripts/slurm/submit.sh "$experiment_rel" "$shards" --out "$scratch/bad" \
  --tiplab "$scratch/failing_tiplab" --no-plots --wait --timeout "$wait_s" || rc=$?
cat "$scratch/bad.txt"
[ "$rc" = 1 ] || fail "submit.sh --wait exited $rc with a failing shard (expected 1)"
grep -q "^shard 1: FAILED with exit 1" "$scratch/bad.txt" || fail "the status does not name shard 1"
grep -q "injected failure of shard 1" "$scratch/bad.txt" || fail "the status does not show the shard's log"
grep -q "^result: FAILED: shard 1[;( ]" "$scratch/bad.txt" || fail "the result line does not name shard 1"
# The merge must be cancelled by Slurm, not left pending: the queue drains.
for ((k = 0; ; k++)); do
  [ -z "$(squeue -h -o %i)" ] && break
  [ "$k" -lt 300 ] || { squeue >&2; fail "jobs still queued 60 s after the failure (merge left pending?)"; }
  sleep 0.2
done
rc=0
scripts/slurm/status.sh "$scratch/bad" > "$scratch/bad_final.txt" || rc=$?
cat "$scratch/bad_final.txt"
[ "$rc" = 1 ] || fail "status.sh exited $rc after the failure (expected 1)"
grep -q "^merge: not run" "$scratch/bad_final.txt" || fail "the status does not say the merge was not run"
if [ -e "$scratch/bad/experiment.json" ] || [ -e "$scratch/bad.slurm/status/merge.rc" ]; then
  fail "the merge ran although shard 1 failed"
fi
say "2/3: shard 1 failed, the merge was cancelled without running, the status names shard 1"

# --- 3. Fixed and submitted again (held, so that a second submission meets it in the queue):
# refused while queued; once released it resumes the finished shards and merges.
run_child "$scratch/again.txt" scripts/slurm/submit.sh "$experiment_rel" "$shards" \
  --out "$scratch/bad" --tiplab "$tiplab" --no-plots -- --hold ||
  { cat "$scratch/again.txt"; fail "the resubmission was refused"; }
rc=0
run_child "$scratch/twice.txt" scripts/slurm/submit.sh "$experiment_rel" "$shards" \
  --out "$scratch/bad" --tiplab "$tiplab" --no-plots || rc=$?
cat "$scratch/twice.txt"
if [ "$rc" != 2 ] || ! grep -q "of an earlier submission into $scratch/bad is still queued" "$scratch/twice.txt"; then
  fail "a second submission into a folder whose jobs are queued was not refused (exit $rc)"
fi
array_job="" merge_job=""
# shellcheck source=/dev/null
source "$scratch/bad.slurm/jobs"  # array_job, merge_job of the held submission
scontrol release "$array_job" "$merge_job"
for ((k = 0; ; k++)); do
  rc=0
  scripts/slurm/status.sh "$scratch/bad" > "$scratch/again_status.txt" || rc=$?
  [ "$rc" != 3 ] && break
  [ "$k" -lt $((wait_s * 2)) ] || fail "the resubmission did not finish within $wait_s s"
  sleep 0.5
done
cat "$scratch/again_status.txt"
[ "$rc" = 0 ] || fail "status.sh exited $rc after the resubmission (expected 0)"
grep -q "4 resumed from disk, 0 run" "$scratch/bad.slurm/logs/shard_${array_job}_0.out" ||
  fail "shard 0 did not resume from its finished cases"
diff -r -x provenance.json "$scratch/single" "$scratch/bad" ||
  fail "the resumed Slurm sweep differs from the one-process run"
say "3/3: a second submission was refused while the first was queued; the fixed resubmission resumed and merged to the same bytes"
