#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# A real single-node Slurm on localhost, configured here in a temporary folder (munged, slurmctld, slurmd; no
# cgroups: proctrack/linuxproc, task/none), runs a small sweep submitted through scripts/bench-sweep-slurm.sh
# (3 shards and the merge job), and the merged bench is compared with a local unsharded bench of the same
# matrix (scripts/compare-bench.py: the same runs and results, the same files apart from timings). Every daemon
# started here is stopped at the end, failure or not. Needs root and Debian's slurm-wlm and munge
# (scripts/install-deps.sh); skipped (exit 77) without them. Run from the source root with TWINMCS_CLI set.
set -euo pipefail
root="$(pwd)"
twinmcs="${TWINMCS_CLI:?the twinmcs executable}"
skip() { echo "test_slurm_sweep: skipped: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd runs jobs as their users)"
for tool in munged slurmctld slurmd sbatch sinfo squeue; do
  command -v "$tool" >/dev/null 2>&1 || PATH="$PATH:/usr/sbin" command -v "$tool" >/dev/null 2>&1 ||
    skip "$tool is not installed (scripts/install-deps.sh installs slurm-wlm and munge)"
done
export PATH="$PATH:/usr/sbin"

tmp="$(mktemp -d /tmp/twinmcs-slurm.XXXXXX)"
chmod 755 "$tmp"
pids=()
cleanup() {
  local status=$?
  for pid in "${pids[@]}"; do
    kill "$pid" 2>/dev/null || true
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ]; then
    echo "test_slurm_sweep: failed; the daemons' logs:"
    tail -n 20 "$tmp"/log/* "$tmp"/sweep/slurm/* 2>/dev/null || true
  fi
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Two free TCP ports for slurmctld and slurmd.
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
host="$(hostname -s)"
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
munged -F -f --socket="$tmp/munge/socket" --key-file="$tmp/munge/munge.key" --log-file="$tmp/log/munged.log" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/seed" > "$tmp/log/munged.out" 2>&1 &
pids+=($!)

cat > "$tmp/slurm.conf" <<CONF
ClusterName=twinmcs-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
DefMemPerCPU=500
MpiDefault=none
ReturnToService=2
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=2000 State=UNKNOWN
PartitionName=twinmcs Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
for _ in $(seq 1 50); do
  [ -S "$tmp/munge/socket" ] && break
  sleep 0.1
done
slurmctld -D -i -f "$SLURM_CONF" > "$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 100); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.2
done
sinfo -h -o %T | grep -q idle || { echo "test_slurm_sweep: the node never became idle"; sinfo; exit 1; }

# The sweep: 2 scenarios x 2 planners x 3 seeds, as 3 shards, through the shipped script; then the same matrix
# in one local bench. Plans do not depend on the clock here (they are found well within the limit).
bench=(--scenarios scenarios/open.yaml scenarios/paper-static-8.yaml --planners rrtconnect,twin-mcs --seeds 3
       --seed-offset 10 --time-limit 60)
bash "$root/scripts/bench-sweep-slurm.sh" --shards 3 --sweep "$tmp/sweep" --partition twinmcs --time 10:00 \
  --mem 500M --cpus 1 --twinmcs "$twinmcs" --wait -- "${bench[@]}"
for k in 1 2 3; do
  [ -f "$tmp/sweep/shard-$k/journal.csv" ] || { echo "test_slurm_sweep: shard $k wrote no journal"; exit 1; }
done
"$twinmcs" bench "${bench[@]}" --jobs 1 --out "$tmp/local" 2> "$tmp/local.txt"

# Each shard holds part of the matrix, the merged bench all 12 runs, seeds 11..13, and it matches the local one.
rows() { tail -n +2 "$1/runs.csv" | wc -l; }
total=0
for k in 1 2 3; do
  n="$(rows "$tmp/sweep/shard-$k")"
  [ "$n" -ge 1 ] && [ "$n" -lt 12 ] || { echo "test_slurm_sweep: shard $k has $n runs"; exit 1; }
  total=$((total + n))
done
[ "$total" -eq 12 ] || { echo "test_slurm_sweep: the shards have $total runs, not 12"; exit 1; }
[ "$(rows "$tmp/sweep/merged")" -eq 12 ] || { echo "test_slurm_sweep: the merged bench lacks runs"; exit 1; }
cut -d, -f6 "$tmp/sweep/merged/runs.csv" | tail -n +2 | sort -u | tr '\n' ' ' | grep -qx '11 12 13 ' ||
  { echo "test_slurm_sweep: the seeds are not 11..13"; exit 1; }
/usr/bin/python3 "$root/scripts/compare-bench.py" "$tmp/sweep/merged" "$tmp/local"
echo "test_slurm_sweep: the merged Slurm sweep matches the local bench"
