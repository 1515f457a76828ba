#!/bin/bash
# The job array of docs/sweeps.md ("Beyond one machine: shards"), run for real on a one-node
# Slurm started on localhost from Debian's packages (slurm-wlm, munge; setup.sh installs them):
# munged, slurmctld and slurmd with a generated configuration in a scratch directory, the
# documented sweep.sbatch submitted as a 2-task array, the documented merge job after it, the
# merged results compared with a local sweep of the same spec (host columns aside), then the
# daemons stopped. Exit 77 (CTest: skipped) with the reason when the packages are missing.
#   slurm_job_array.sh BUMPSIM SCRATCH_DIR
set -euo pipefail
bumpsim=$(realpath "$1")
scratch=$2

for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol; do
  if ! command -v "$tool" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$tool" ]; then
    echo "SKIPPED: $tool not found (install Debian's slurm-wlm and munge: ./setup.sh does)"
    exit 77
  fi
done
export PATH="$PATH:/usr/sbin"

rm -rf "$scratch"
mkdir -p "$scratch"/{munge,state,spool,log,work}
scratch=$(realpath "$scratch")
chmod 700 "$scratch/munge"
pids=()
cleanup() {
  # Only the daemons this script started, by their pid files.
  for f in "$scratch"/slurmd.pid "$scratch"/slurmctld.pid "$scratch"/munge/munged.pid; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 1
  for f in "$scratch"/slurmd.pid "$scratch"/slurmctld.pid "$scratch"/munge/munged.pid; do
    [ -f "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null || true
  done
}
trap cleanup EXIT
fail() {
  echo "FAILED: $*"
  for f in "$scratch"/log/*; do echo "--- $f"; tail -n 15 "$f"; done
  exit 1
}

# munge: its own key, socket and pid file in the scratch directory.
mungekey --create --keyfile="$scratch/munge/munge.key" >/dev/null
chmod 600 "$scratch/munge/munge.key"
munged --force --key-file="$scratch/munge/munge.key" --socket="$scratch/munge/munge.sock" \
  --pid-file="$scratch/munge/munged.pid" --log-file="$scratch/log/munged.log" \
  --seed-file="$scratch/munge/munged.seed" || fail "munged did not start"

# Ports unlikely to be taken; one node with the machine's CPUs.
port=$((20000 + ($$ % 20000)))
host=$(hostname -s)
cpus=$(nproc)
cat > "$scratch/slurm.conf" <<CONF
ClusterName=bumpsimtest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$scratch/munge/munge.sock
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdParameters=config_overrides
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$scratch/slurm.conf"
slurmctld -i -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"

# Bounded wait for the node.
for _ in $(seq 60); do
  state=$(sinfo -h -N -o '%t' 2>/dev/null | head -n 1 || true)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || fail "the node is not idle after 60 s (state: '${state:-none}')"

# A small spec: 6 points of 32 x 32, a reference.
cd "$scratch/work"
cat > spec.toml <<'SPEC'
scene = "plane"
[set]
"frame.width" = 32
"frame.height" = 32
[grid]
"vru.algorithm" = ["paper", "exact-angular", "cartesian"]
"numeric.index_bits" = [8, 10]
[reference]
set = { "vru.algorithm" = "reference", "iu.algorithm" = "reference" }
SPEC

# The documented sweep.sbatch (docs/sweeps.md), with a 2-task array of 1 CPU each and this
# build's bumpsim.
cat > sweep.sbatch <<SBATCH
#!/bin/bash
#SBATCH --job-name=bumpsim-sweep
#SBATCH --array=0-1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
set -euo pipefail
i=\$SLURM_ARRAY_TASK_ID
n=\$SLURM_ARRAY_TASK_COUNT
$bumpsim sweep spec.toml --out "sweep/shard-\$i" --shard "\$i/\$n" --jobs "\$SLURM_CPUS_PER_TASK"
SBATCH
job=$(sbatch --parsable sweep.sbatch) || fail "sbatch refused the array"
merge=$(sbatch --parsable --dependency=afterany:$job \
  --wrap "$bumpsim sweep-merge sweep/shard-* --out sweep/all") || fail "sbatch refused the merge"

for _ in $(seq 180); do
  [ -z "$(squeue -h -j "$job,$merge" 2>/dev/null)" ] && break
  sleep 1
done
[ -z "$(squeue -h -j "$job,$merge" 2>/dev/null)" ] || fail "jobs still queued or running after 180 s"
[ -f sweep/all/results.csv ] || fail "no merged results (slurm-*.out: $(cat slurm-*.out 2>/dev/null | tail -n 5))"

# The same spec locally, and the two results compared without the host column.
"$bumpsim" sweep spec.toml --out local --jobs 2 >/dev/null
strip() { sed 's/,[^,]*$//' "$1"; }
if ! diff <(strip local/results.csv) <(strip sweep/all/results.csv); then
  fail "the merged Slurm results differ from the local sweep"
fi
rows=$(($(wc -l < sweep/all/results.csv) - 1))
[ "$rows" -eq 6 ] || fail "expected 6 result rows, got $rows"
bad=$(awk -F, 'NR > 1 && $2 != "ok"' sweep/all/results.csv)
[ -z "$bad" ] || fail "error rows in the merged results: $bad"
echo "slurm: array job $job (2 shards) and merge job $merge done; $rows rows equal to the local sweep"
