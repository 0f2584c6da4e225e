#!/usr/bin/env bash
# A real one-node Slurm cluster on localhost: munged, slurmctld and slurmd
# started here with every file under this test's folder, a tiny tiled job
# submitted with scripts/curvefold-slurm (fold, frame tiles as an afterok
# array, then assembly and the sheet), waited for with a time limit, and every
# frame and the sheet checked. The daemons are stopped by their PIDs. When the
# cluster cannot start, the test fails with the daemons' log lines.
source "$(dirname "$0")/test_lib.sh"
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v $tool >/dev/null || fail "$tool is not installed (scripts/test installs slurm-wlm and munge)"
done
c=$work/cluster
mkdir -p "$c"/{munge-socket,munge-key,state,spool,log,run}
chmod 0755 "$c/munge-socket"
chmod 0700 "$c/munge-key"
dd if=/dev/urandom of="$c/munge-key/munge.key" bs=1024 count=1 status=none
chmod 0400 "$c/munge-key/munge.key"
socket=$c/munge-socket/munge.socket
# Two free TCP ports (other clusters may run on this machine at the same time).
read -r port_ctld port_d < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
export SLURM_CONF=$c/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=curvefoldtest
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmctldPort=$port_ctld
SlurmdPort=$port_d
StateSaveLocation=$c/state
SlurmdSpoolDir=$c/spool
SlurmctldPidFile=$c/run/slurmctld.pid
SlurmdPidFile=$c/run/slurmd.pid
SlurmctldLogFile=$c/log/slurmctld.log
SlurmdLogFile=$c/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF

pids=()
stop_daemons() {
  local p
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$p" 2>/dev/null || true
  done
}
show_logs() {
  local f
  for f in "$c"/log/*.log "$work"/out*/slurm/*.log; do
    [ -f "$f" ] || continue
    echo "---- $f" >&2
    tail -n 40 "$f" >&2
  done
}
trap 'rc=$?; stop_daemons; [ $rc -eq 0 ] || show_logs; finish' EXIT
trap 'exit 143' TERM INT  # ctest's timeout: still stop the daemons

munged -F --force --socket="$socket" --key-file="$c/munge-key/munge.key" --pid-file="$c/run/munged.pid" \
  --log-file="$c/log/munged.log" --seed-file="$c/run/munged.seed" &
pids+=($!)
for _ in $(seq 1 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || fail "munged did not start"
slurmctld -D -f "$SLURM_CONF" >"$c/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N localhost >"$c/log/slurmd.out" 2>&1 &
pids+=($!)
names=(munged slurmctld slurmd)
up=""
for _ in $(seq 1 60); do
  for i in 0 1 2; do kill -0 "${pids[$i]}" 2>/dev/null || fail "${names[$i]} exited while the cluster started"; done
  state=$(timeout 5 sinfo -h -N -n localhost -o '%t' 2>/dev/null || true)
  case "$state" in idle*|mix*|alloc*) up=1; break ;; esac
  sleep 0.5
done
[ -n "$up" ] || fail "the one-node cluster did not come up within 30 s (sinfo: ${state:-no answer})"

tiny_job "$work/job" 2
# The output folder has a blank: every task quotes it for the shell of --wrap.
out="$work/out dir"
started=$(date +%s)
ids=$("$CF_SOURCE_DIR/scripts/curvefold-slurm" "$work/job/job.json" -o "$out" -- --time=5 2>&1) ||
  fail "submission failed: $ids"
echo "submitted: $ids"
read -r _ fold _ frames _ sheet <<<"$ids"
deadline=$((started + 240))
while timeout 10 squeue -h -j "$fold,$frames,$sheet" 2>/dev/null | grep -q .; do
  [ "$(date +%s)" -lt $deadline ] || { squeue >&2; fail "the jobs did not finish within 240 s"; }
  sleep 1
done
for s in 000 001 002; do
  [ -s "$out/frames/frame_$s.exr" ] && [ -s "$out/frames/frame_$s.png" ] || fail "frame $s is missing"
  for t in 0 1; do [ -s "$out/tiles/frame_$s-t$t.exr" ] || fail "tile $t of frame $s is missing"; done
done
[ -s "$out/sheet.png" ] || fail "the contact sheet is missing"
[ "$(ls "$out"/slurm/frame-*.log | wc -l)" -eq 6 ] || fail "expected 6 array tasks' logs: $(ls "$out/slurm")"

# Resubmitting a finished job does no work: every task finds its outputs complete.
before=$(stat -c %.9Y "$out/frames/frame_001.exr")
ids=$("$CF_SOURCE_DIR/scripts/curvefold-slurm" "$work/job/job.json" -o "$out" -- --time=5)
read -r _ fold _ frames _ sheet <<<"$ids"
while timeout 10 squeue -h -j "$fold,$frames,$sheet" 2>/dev/null | grep -q .; do
  [ "$(date +%s)" -lt $((deadline + 120)) ] || fail "the resubmitted jobs did not finish"
  sleep 1
done
[ "$(stat -c %.9Y "$out/frames/frame_001.exr")" = "$before" ] || fail "a resubmitted task rendered again"
echo "slurm test passed in $(($(date +%s) - started)) s"
