#!/bin/bash
# The README's job-array recipe on a real single-node Slurm cluster that this test starts itself
# from Debian's slurm-wlm and munge: munged, slurmctld and slurmd from a config in a temporary
# directory, on ports of their own. `sbatch --array=1-4 --wait scripts/slurm-array.sbatch` sweeps
# a grid in 4 shards, merge joins them, and the merged results must equal a single run, timings
# aside. Every daemon it started is stopped by pid, whatever happens. Exit 77 (skipped) with one
# line where it cannot run; under CI=true a test may not skip, so the same line fails it (exit 1).
# A daemon that dies while the cluster comes up fails the test at once, with its last log lines.
# The host is given by address (127.0.0.1): a fresh Debian's /etc/hosts need not resolve its name.
#   tests/slurm/slurm_array.sh ARCVERIFY SOURCE_DIR
set -uo pipefail
exe=$1
src=$2

skip() {
  if [ "${CI:-}" = true ]; then
    echo "slurm_array: FAILED: cannot run under CI=true: $*"
    exit 1
  fi
  echo "slurm_array: skipped: $*"
  exit 77
}
[ "$(id -u)" = 0 ] || skip "needs root (munged, slurmd)"
for program in munged slurmctld slurmd sbatch sinfo; do
  command -v "$program" >/dev/null || skip "$program not found (scripts/setup-debian.sh installs slurm-wlm and munge)"
done

work=$(mktemp -d /tmp/arcverify-slurm-XXXXXX)
chmod 755 "$work"
pids=()
stop_daemons() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$work"
}
trap stop_daemons EXIT
fail() {
  echo "slurm_array: FAILED: $*"
  for log in "$work"/*.log; do echo "--- $log"; tail -n 20 "$log"; done
  exit 1
}

# munge: a key and a socket of its own.
mkdir -m 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/key" bs=1024 count=1 status=none
chmod 400 "$work/munge/key"
socket=$work/munge/socket
munged --foreground --force --socket="$socket" --key-file="$work/munge/key" \
  --pid-file="$work/munge/pid" --seed-file="$work/munge/seed" --log-file="$work/munged.log" \
  >>"$work/munged.log" 2>&1 &
pids+=($!)

# Slurm: one node (this host), one partition, ports from the pid so parallel runs do not meet.
host=$(hostname -s)
port=$((20000 + ($$ % 5000) * 2))
mkdir -p "$work/state" "$work/spool"
cat >"$work/slurm.conf" <<CONF
ClusterName=arcverify-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
# Fails at once, naming the daemon, when one of the started ones has exited.
daemons_alive() {
  local i
  for i in "${!pids[@]}"; do
    kill -0 "${pids[$i]}" 2>/dev/null || fail "${names[$i]} (pid ${pids[$i]}) exited while starting"
  done
}
names=(munged)
for _ in $(seq 50); do [ -S "$socket" ] && break; daemons_alive; sleep 0.1; done
[ -S "$socket" ] || fail "munged did not start"
slurmctld -D -i -f "$SLURM_CONF" >>"$work/slurmctld.log" 2>&1 &
pids+=($!)
names+=(slurmctld)
slurmd -D -f "$SLURM_CONF" -N "$host" >>"$work/slurmd.log" 2>&1 &
pids+=($!)
names+=(slurmd)
for _ in $(seq 300); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  daemons_alive
  sleep 0.1
done
sinfo -h -o %t 2>/dev/null | grep -q idle || fail "the node did not come up idle"
echo "slurm_array: cluster up ($(sinfo -h -o '%P %D %t'), slurm $(sinfo -V))"

# The grid: 3 n x 3 kappa x 2 tf = 18 cases, four methods.
cat >"$work/grid.toml" <<'GRID'
[grid]
n = [3, 4, 5]
kappa = [0.5, 30.0, 3000.0]
tf = [1.0, 2.0]
c = [1.0]
[run]
methods = ["closed_form", "certified", "ipopt", "nlopt_slsqp"]
GRID
mkdir -p "$work/runs"
(cd "$work" && sbatch --wait --array=1-4 --cpus-per-task=1 --output="$work/task-%a.log" \
  "$src/scripts/slurm-array.sbatch" "$work/grid.toml" "$work/runs" "$exe") ||
  fail "sbatch --array=1-4 --wait failed"
"$exe" merge "$work"/runs/shard* --out "$work/runs/all" || fail "merge failed"
"$exe" sweep -q --grid "$work/grid.toml" --out "$work/single" --jobs 2 || fail "single run failed"
python3 "$src/scripts/compare-results" "$work/single/results.jsonl" \
  "$work/runs/all/results.jsonl" || fail "merged shards differ from the single run"
echo "slurm_array: 4 array tasks merged equal the single run"
