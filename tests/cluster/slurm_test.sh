#!/usr/bin/env bash
# proctex's jobs on a real Slurm (docs/cluster.md): starts Debian's munged, slurmctld and slurmd
# for one node on this machine (a generated slurm.conf with its CPUs and memory, no accounting,
# everything in a temporary folder), submits what `proctex jobs slurm` writes for a 4-task
# turntable and for a 4-tile bake with its merge, waits for them with a bound on time, checks
# the outputs against the same jobs run here in one process, and stops every daemon it started.
# Needs root (slurmd runs jobs as their users) and the packages scripts/setup installs.
set -u
proctex=$(realpath "$1")
examples=$(realpath "$2")
if [ "$(id -u)" -ne 0 ]; then echo "slurm_test: needs root (slurmd must run as root)" >&2; exit 1; fi
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v $tool >/dev/null || { echo "slurm_test: $tool is missing (scripts/setup installs Slurm and munge)" >&2; exit 1; }
done
tmp=$(mktemp -d /tmp/proctex_slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$tmp"
}
trap stop EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
show_logs() { for log in "$tmp"/*.log "$tmp"/jobs/*.log; do [ -f "$log" ] && { echo "== $log"; tail -n 20 "$log"; }; done; }

# munge, with a key and socket of its own.
mkdir -p "$tmp/munge"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/munged.log" &
pids+=($!)

# Two free ports for the daemons.
read -r ctl_port node_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
memory=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=proctex-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctl_port
SlurmdPort=$node_port
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
for _ in $(seq 50); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
slurmctld -D -i -f "$SLURM_CONF" >>"$tmp/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >>"$tmp/slurmd.log" 2>&1 &
pids+=($!)
ready=0
for _ in $(seq 60); do
  if sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then ready=1; break; fi
  sleep 0.5
done
if [ $ready -ne 1 ]; then fail "the one-node cluster did not come up in 30 s"; show_logs; exit 1; fi

# The jobs: a small turntable in 4 tasks, and a bake in 4 tiles with its merge.
jobs=$tmp/jobs
mkdir -p "$jobs"
chmod 777 "$jobs"
cp "$examples/textures/marble.ptl" "$jobs/"
cat >"$jobs/turntable.toml" <<JOB
command = "render"
input = "marble.ptl"
output = "frames/spin.png"
args = ["--size", "48x40", "--spp", "2"]
frames = "0:8"
tasks = 4
max_running = 2
[resources]
cpus = 1
memory = "256M"
time = "00:05:00"
JOB
cat >"$jobs/bake.toml" <<JOB
command = "bake"
input = "marble.ptl"
output = "big/marble.png"
args = ["--size", "160x150", "--spp", "2"]
tiles = 4
[resources]
cpus = 1
memory = "256M"
time = "00:05:00"
JOB
"$proctex" jobs slurm "$jobs/turntable.toml" -o "$jobs/turntable.sbatch" 2>/dev/null || fail "jobs slurm turntable.toml"
"$proctex" jobs slurm "$jobs/bake.toml" -o "$jobs/bake.sbatch" 2>/dev/null || fail "jobs slurm bake.toml"
grep -q '^#SBATCH --array=0-3%2$' "$jobs/turntable.sbatch" || fail "the turntable's array: $(grep array "$jobs/turntable.sbatch")"
sbatch --parsable "$jobs/turntable.sbatch" >"$tmp/turntable.id" 2>"$tmp/sbatch.log" || { fail "sbatch turntable: $(cat "$tmp/sbatch.log")"; }
sbatch --parsable "$jobs/bake.sbatch" >"$tmp/bake.id" 2>>"$tmp/sbatch.log" || { fail "sbatch bake: $(cat "$tmp/sbatch.log")"; }

# Wait, at most 150 s, until the queue is empty and the merged image is there.
done_in=""
for i in $(seq 300); do
  if [ -z "$(squeue -h 2>/dev/null)" ] && [ -f "$jobs/big/marble.png" ]; then done_in=$((i / 2)); break; fi
  sleep 0.5
done
if [ -z "$done_in" ]; then fail "the jobs did not finish in 150 s: $(squeue 2>&1)"; show_logs; fi

# The same jobs here, in one process each.
mkdir -p "$tmp/local"
"$proctex" render "$jobs/marble.ptl" --size 48x40 --spp 2 --frames 0:8 -o "$tmp/local/spin.png" 2>/dev/null
"$proctex" bake "$jobs/marble.ptl" --size 160x150 --spp 2 -o "$tmp/local/marble.png" 2>/dev/null
for f in 0 1 2 3 4 5 6 7; do
  cmp -s "$tmp/local/spin_000$f.png" "$jobs/frames/spin_000$f.png" || fail "frame $f from the cluster differs from the local run"
done
cmp -s "$tmp/local/marble.png" "$jobs/big/marble.png" || fail "the merged bake differs from the local run"
[ "$(ls "$jobs"/turntable_*.log 2>/dev/null | wc -l)" -eq 4 ] || fail "expected 4 task logs: $(ls "$jobs")"
ls "$jobs"/bake-merge_*.log >/dev/null 2>&1 || fail "no merge job log: $(ls "$jobs")"
[ "$failures" -eq 0 ] || { show_logs; exit 1; }
echo "slurm_test: 4-task turntable and 4-tile bake with merge on a one-node Slurm, equal to the local runs (${done_in}s)"
