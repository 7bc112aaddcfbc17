#!/usr/bin/env bash
# A real single-node Slurm (slurmctld + slurmd + munged, Debian 12's Slurm 22.05) in a temporary
# folder runs the job array of docs/batch.md (tools/sweep.sbatch, as the doc prints it) with
# `sbatch --wait`, and the result is checked against `mexi batch` of the same runs on one machine:
# - the shards together ran every run exactly once;
# - the merged rows (scenario, seed, result, expectations) equal the one-machine batch's;
# - every run's trace.csv is the same, byte for byte;
# - the failing run shows in the array's exit state (sbatch's exit code, the task's state).
# The daemons have their own key, socket, ports, state and logs: nothing of the machine's is used.
# They are stopped by their pids at the end, whatever happens.
#   slurm_array_test.sh MEXI_BINARY SOURCE_DIR        (exit 77: Slurm or munge not installed)
set -uo pipefail
mexi=$(realpath "$1")
src=$(realpath "$2")

# docs/batch.md prints tools/sweep.sbatch verbatim: the array tested here is the one users copy
/usr/bin/python3 - "$src" <<'PY' || { echo "FAIL: docs/batch.md does not print tools/sweep.sbatch as it is"; exit 1; }
import pathlib, sys
src = pathlib.Path(sys.argv[1])
doc = (src / "docs/batch.md").read_text()
block = doc.split("## On a cluster", 1)[1].split("```sh\n", 1)[1].split("```", 1)[0]
sys.exit(block != (src / "tools/sweep.sbatch").read_text())
PY

for tool in slurmctld slurmd sbatch scontrol sinfo munged; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || { echo "skip: $tool not installed (tools/setup.sh test)"; exit 77; }
done
PATH=$PATH:/usr/sbin

tmp=$(mktemp -d /tmp/mexi_slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  for pid_file in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
    [ -s "$pid_file" ] && kill "$(cat "$pid_file")" 2>/dev/null
  done
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  sleep 0.5
  for pid_file in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
    [ -s "$pid_file" ] && kill -9 "$(cat "$pid_file")" 2>/dev/null
  done
  [ -n "${MEXI_KEEP_SLURM_TMP:-}" ] || rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; for log in "$tmp"/log/*.log; do echo "--- $log"; tail -n 20 "$log"; done; exit 1; }

# munge: its own key (1024 random bytes, owned by munge, 0400) and socket, run as the munge user
mkdir -p "$tmp/munge" "$tmp/munge_run" "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/submit/build"
head -c 1024 /dev/urandom >"$tmp/munge/key"
chown -R munge:munge "$tmp/munge" "$tmp/munge_run"
chmod 700 "$tmp/munge"
chmod 755 "$tmp/munge_run"   # munged wants its socket's folder open to all (x)
chmod 400 "$tmp/munge/key"
socket="$tmp/munge_run/socket"
su -s /bin/sh munge -c "munged --key-file=$tmp/munge/key --socket=$socket --pid-file=$tmp/munge/munged.pid \
  --log-file=$tmp/munge/munged.log --seed-file=$tmp/munge/seed" || fail "munged did not start"

# one node with every core of this machine, free ports, everything under $tmp
host=$(hostname -s)
port=$(( 20000 + $$ % 20000 ))
memory_mb=$(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo)
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=mexitest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$(( port + 1 ))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/ctld.log
SlurmdLogFile=$tmp/log/d.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) RealMemory=$memory_mb State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 1 60); do
  sinfo -h -o '%T' 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o '%T' | grep -q idle || fail "the node did not come up: $(sinfo -h 2>&1)"

# the submit folder looks like a built repository (build/mexi, scenarios/), as docs/batch.md assumes
ln -s "$mexi" "$tmp/submit/build/mexi"
mkdir -p "$tmp/submit/scenarios" "$tmp/submit/logs"
cp "$src/scenarios/loud_noise.yaml" "$src/scenarios/servo_tour.yaml" "$src/tests/cluster/fails.yaml" \
   "$tmp/submit/scenarios/"
# three runs over two array tasks: task 0 runs loud_noise and fails (fails.yaml), task 1 servo_tour
scenarios="scenarios/loud_noise.yaml scenarios/servo_tour.yaml scenarios/fails.yaml"
cd "$tmp/submit"
job_output=$(MEXI_SWEEP_SCENARIOS="$scenarios" MEXI_SWEEP_SEEDS=1 MEXI_SWEEP_OUT=out/sweep \
  sbatch --parsable --wait --array=0-1 --cpus-per-task=1 --mem=1G "$src/tools/sweep.sbatch")
sbatch_rc=$?
job_id=${job_output%%;*}
echo "sbatch --wait: job $job_id, exit $sbatch_rc"
[ "$sbatch_rc" -eq 1 ] || fail "sbatch --wait exit $sbatch_rc, expected 1 (one array task has a failing run)"
for task in 0 1; do
  state=$(scontrol show job "${job_id}_$task" | grep -o 'JobState=[A-Z]*')
  exit_code=$(scontrol show job "${job_id}_$task" | grep -o ' ExitCode=[0-9:]*')
  echo "task $task: $state$exit_code"
  want=$([ "$task" = 0 ] && echo "JobState=FAILED ExitCode=1:0" || echo "JobState=COMPLETED ExitCode=0:0")
  [ "$state$exit_code" = "$want" ] || fail "task $task: $state$exit_code, expected $want"
done

# the same runs on one machine
"$mexi" batch $scenarios --seeds 1 --jobs 2 --out out/one >out/one.txt 2>&1
[ $? -eq 1 ] || fail "mexi batch on one machine: expected exit 1 (fails.yaml)"

/usr/bin/python3 - "$tmp/submit/out" <<'EOF' || fail "the array and the one-machine batch differ"
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
def rows(paths):
    keep = ("scenario", "seed", "result", "expectations_passed", "expectations_total", "simulated_s")
    return sorted(tuple(r.get(k) for k in keep) for p in paths for r in json.loads(p.read_text())["runs"])
shards = sorted((out / "sweep").glob("batch_shard*of2.json"))
assert len(shards) == 2, f"shard tables: {shards}"
array, one = rows(shards), rows([out / "one" / "batch.json"])
names = [(r[0], r[1]) for r in array]
assert len(names) == len(set(names)) == 3, f"every run exactly once: {names}"
assert array == one, f"array {array} != one machine {one}"
for scenario, seed, *_ in one:
    run = f"{scenario}_s{seed}"
    a, b = (out / "sweep" / run / "trace.csv").read_bytes(), (out / "one" / run / "trace.csv").read_bytes()
    assert a == b and len(a) > 0, f"{run}: traces differ ({len(a)} vs {len(b)} bytes)"
print(f"{len(one)} runs: the array's merged table and traces equal the one-machine batch")
EOF
