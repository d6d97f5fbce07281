#!/usr/bin/env bash
# The README's Slurm job array, on a real single-node Slurm (Debian's slurm-wlm and munge):
# starts munged, slurmctld and slurmd for this machine, submits the README's script as a job
# array of 4 shards (fewer traces than the README's, one CPU each), merges the shards with a job
# that depends on the array, as the README says, and checks that the merged results.json has
# the numbers of one unsharded run (timings aside). Run as root; stops the daemons it started.
#
#   bash tests/slurm/check.sh path/to/shared-control
set -euo pipefail
binary="$(realpath "$1")"
work="$(mktemp -d)"
state="$work/slurm"
mkdir -p "$state/spool" "$state/state"
cleanup() {
  for pid in "$state"/slurmd.pid "$state"/slurmctld.pid; do
    [ -f "$pid" ] && kill "$(cat "$pid")" 2>/dev/null || true
  done
  [ -f "$state/munged.pid" ] && kill "$(cat "$state/munged.pid")" 2>/dev/null || true
}
trap cleanup EXIT

started=$(date +%s)
# munge: a key of its own, a socket of its own.
dd if=/dev/urandom bs=1 count=1024 of="$state/munge.key" 2>/dev/null
chmod 400 "$state/munge.key"
munged --force --key-file="$state/munge.key" --socket="$state/munge.socket" \
  --pid-file="$state/munged.pid" --log-file="$state/munged.log" --seed-file="$state/munge.seed"

cpus=$(nproc)
cat > "$state/slurm.conf" <<CONF
ClusterName=ci
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$state/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
StateSaveLocation=$state/state
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
NodeName=localhost CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$state/slurm.conf"
slurmctld -c
slurmd -N localhost
for _ in $(seq 100); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.2
done
sinfo -h -o %T | grep -q idle || { cat "$state"/slurmctld.log "$state"/slurmd.log >&2; echo "slurm did not come up" >&2; exit 1; }
up=$(($(date +%s) - started))

# The README's script, with CI's sizes: 4 shards of 8 traces on one CPU each.
cd "$work"
eval_options="--controllers drl,mpc --sets set1 --trajectories 8 --duration 10 --seed 2026"
cat > eval.sh <<SCRIPT
#!/bin/sh
#SBATCH --array=0-3
#SBATCH --cpus-per-task=1
RAYON_NUM_THREADS=1 "$binary" eval $eval_options \\
  --shard "\$SLURM_ARRAY_TASK_ID/4" --out "results/shard-\$SLURM_ARRAY_TASK_ID"
SCRIPT
job=$(sbatch --parsable eval.sh)
sbatch --wait --dependency="afterok:$job" --output=merge.log \
  --wrap "\"$binary\" eval merge results/shard-* --out results/report" > /dev/null
# One unsharded run of the same command.
# shellcheck disable=SC2086
"$binary" eval $eval_options --out results/whole > /dev/null 2>&1
python3 - results/report/results.json results/whole/results.json <<'PY'
import json, sys

def numbers(path):
    r = json.load(open(path))
    for key in ("threads", "wall_s", "latency", "compute_by_controller", "shard"):
        r.pop(key, None)
    for g in r["groups"]:
        g.pop("compute", None)
    for e in r["episodes"]:
        (e.get("summary") or {}).pop("compute_us", None)
    r["findings"] = [f for f in r["findings"] if "comput" not in f["claim"]]
    return r

merged, whole = numbers(sys.argv[1]), numbers(sys.argv[2])
assert len(merged["episodes"]) == 16, len(merged["episodes"])
assert merged == whole, "the merged report differs from one run"
PY
echo "slurm: 4-task array merged equals one run ($(($(date +%s) - started)) s in all, slurm up in ${up} s)"
