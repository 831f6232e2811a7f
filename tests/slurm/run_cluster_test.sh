#!/usr/bin/env bash
# A real single-node SLURM cluster for the sweep verbs (docs/sweep.md), started from
# Debian 12's slurm-wlm and munge (scripts/setup.sh installs them) and stopped again:
#   as root: a munge key, munged, a slurm.conf for this host with 2 CPUs (state and spool in a
#   temporary folder, SLURM_CONF pointing at it; /etc is not touched), slurmctld and slurmd,
#   then waits for the node to be idle. Every daemon is stopped by its pid at exit (trap).
# Checks
#   1. a 20-task static sweep (experiments/sweeps/fascia_area_grid.toml) submitted with
#      `footbench sweep slurm` gives a sweep.csv identical, byte for byte, to `footbench sweep run`;
#   2. the same study submitted held, one array task cancelled with scancel before it runs, the
#      rest released: `collect` exits 3 naming that task missing; `resume` submits an array of
#      just that index; then `collect` exits 0 and the table equals the local one;
#   3. a tiny gait study (tests/study/tiny_gait_study.toml) with `gait study --slurm`: the
#      condition's array waits for its base's task, starts warm from its solution, and the report
#      job after both reports them converged.
# Usage: tests/slurm/run_cluster_test.sh [build/footbench]      (called by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
FOOTBENCH=$(realpath "${1:-build/footbench}")
STUDY=$ROOT/experiments/sweeps/fascia_area_grid.toml

if [ "$(id -u)" -ne 0 ]; then
  exec sudo --preserve-env=PATH "$0" "$FOOTBENCH"
fi
for prog in munged mungekey slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
  command -v "$prog" > /dev/null || { echo "slurm test: $prog missing (scripts/setup.sh installs slurm-wlm and munge)"; exit 1; }
done

T0=$(date +%s)
WORK=$(mktemp -d /tmp/footbench-slurm.XXXXXX)
chmod 711 "$WORK"  # munged wants its socket's folder searchable; nothing in it is readable by others
PIDS=()
cleanup() {
  local rc=$?
  for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do kill "${PIDS[i]}" 2> /dev/null || true; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2> /dev/null || true; done
  if [ "$rc" -ne 0 ]; then
    echo "slurm test FAILED (exit $rc); daemon logs:"
    tail -n 30 "$WORK"/*.log 2> /dev/null || true
  fi
  rm -rf "$WORK"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP  # stop the daemons on an interrupt too
fail() { echo "slurm test: FAIL: $*"; exit 1; }

# A free TCP port from $1 upward (nothing accepts a connection on it).
free_port() {
  local p=$1
  while (exec 3<> "/dev/tcp/127.0.0.1/$p") 2> /dev/null; do p=$((p + 1)); done
  echo "$p"
}

# --- munge ------------------------------------------------------------------------------------
mungekey --create --keyfile="$WORK/munge.key" --force > /dev/null
chmod 600 "$WORK/munge.key"
munged --foreground --force --key-file="$WORK/munge.key" --socket="$WORK/munge.socket" \
  --pid-file="$WORK/munged.pid" --log-file="$WORK/munged.log" --seed-file="$WORK/munged.seed" \
  2> "$WORK/munged.err.log" &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$WORK/munge.socket" ] && break; sleep 0.1; done
[ -S "$WORK/munge.socket" ] || fail "munged did not start"

# --- slurm.conf for this host ----------------------------------------------------------------
HOST=$(hostname -s)
CTLD_PORT=$(free_port 6817)
SLURMD_PORT=$(free_port $((CTLD_PORT + 1)))
mkdir -p "$WORK/state" "$WORK/spool"
cat > "$WORK/slurm.conf" << EOF
# footbench sweep test cluster: one node, this host, 2 CPUs (tests/slurm/run_cluster_test.sh)
ClusterName=footbench-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$WORK/munge.socket
CredType=cred/munge
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# Start the next array tasks as soon as a CPU is free (a test of seconds, not a production queue).
SchedulerParameters=batch_sched_delay=0,sched_interval=1
ReturnToService=2
SlurmdParameters=config_overrides
MinJobAge=600
KillWait=5
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$WORK/slurm.conf

slurmctld -D -i -f "$SLURM_CONF" > "$WORK/slurmctld.out.log" 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" > "$WORK/slurmd.out.log" 2>&1 &
PIDS+=($!)
state=""
for _ in $(seq 150); do
  state=$(sinfo -h -n "$HOST" -o %t 2> /dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.2
done
[ "$state" = "idle" ] || fail "node $HOST not idle after 30 s (state '$state')"
echo "slurm test: cluster up in $(($(date +%s) - T0)) s (node $HOST idle, ports $CTLD_PORT/$SLURMD_PORT)"

# Waits until job $1 has no task left in squeue (at most 180 s).
wait_job() {
  for _ in $(seq 900); do
    [ -z "$(squeue -h -j "$1" -o %i 2> /dev/null)" ] && return 0
    sleep 0.2
  done
  squeue -j "$1" || true
  fail "job $1 did not finish in 180 s"
}
job_of() { sed -n 's/^submitted job \([0-9]*\);.*/\1/p' "$1"; }

# --- 1: the same study locally and on the cluster ------------------------------------------
"$FOOTBENCH" sweep plan "$STUDY" --out "$WORK/local" > /dev/null
"$FOOTBENCH" sweep run "$WORK/local" --workers 2 > "$WORK/local-run.txt"
"$FOOTBENCH" sweep collect "$WORK/local" --no-figure > /dev/null || fail "local sweep not complete"

"$FOOTBENCH" sweep plan "$STUDY" --out "$WORK/cluster" > /dev/null
"$FOOTBENCH" sweep slurm "$WORK/cluster" --time 00:10:00 > "$WORK/submit.txt"
JOB=$(job_of "$WORK/submit.txt")
[ -n "$JOB" ] || fail "no job id in: $(cat "$WORK/submit.txt")"
grep -q -- '--array=0-19$' "$WORK/cluster/sweep.sbatch" || fail "sweep.sbatch is not an array 0-19"
wait_job "$JOB"
"$FOOTBENCH" sweep collect "$WORK/cluster" --no-figure > "$WORK/collect1.txt" || { cat "$WORK/collect1.txt"; fail "cluster sweep not complete"; }
cmp "$WORK/local/sweep.csv" "$WORK/cluster/sweep.csv" || fail "sweep.csv differs between sweep run and SLURM"
[ "$(ls "$WORK/cluster/slurm" | grep -c "^${JOB}_.*\.out$")" -eq 20 ] || fail "expected 20 array task logs"
echo "slurm test: 1 ok: 20 tasks through job $JOB, sweep.csv identical to sweep run ($(($(date +%s) - T0)) s)"

# --- 2: one array task cancelled, then resumed ----------------------------------------------
"$FOOTBENCH" sweep plan "$STUDY" --out "$WORK/cancel" > /dev/null
"$FOOTBENCH" sweep slurm "$WORK/cancel" --sbatch-arg=--hold > "$WORK/submit2.txt"
JOB2=$(job_of "$WORK/submit2.txt")
[ -n "$JOB2" ] || fail "no job id in: $(cat "$WORK/submit2.txt")"
scancel "${JOB2}_7"
scontrol release "$JOB2"
wait_job "$JOB2"
set +e
"$FOOTBENCH" sweep collect "$WORK/cancel" --no-figure > "$WORK/collect2.txt"
rc=$?
set -e
[ "$rc" -eq 3 ] || { cat "$WORK/collect2.txt"; fail "collect after the cancel exited $rc, not 3"; }
grep -q "^  - task 00007: missing" "$WORK/collect2.txt" || fail "collect does not name task 00007 missing: $(cat "$WORK/collect2.txt")"
[ "$(grep -c '^  - task ' "$WORK/collect2.txt")" -eq 1 ] || fail "collect lists more than the cancelled task: $(cat "$WORK/collect2.txt")"
"$FOOTBENCH" sweep resume "$WORK/cancel" > "$WORK/resume.txt"
grep -q "resuming 1 task: 7" "$WORK/resume.txt" || fail "resume: $(cat "$WORK/resume.txt")"
JOB3=$(job_of "$WORK/resume.txt")
grep -q -- '--array=7$' "$WORK/cancel/resume-1.sbatch" || fail "resume-1.sbatch is not an array of index 7"
wait_job "$JOB3"
[ "$(ls "$WORK/cancel/slurm" | grep -c "^${JOB3}_")" -eq 1 ] || fail "the resume job ran more than task 7"
[ -f "$WORK/cancel/slurm/${JOB3}_7.out" ] || fail "no log of task 7 in the resume job"
"$FOOTBENCH" sweep collect "$WORK/cancel" --no-figure > /dev/null || fail "collect after resume is not complete"
cmp "$WORK/local/sweep.csv" "$WORK/cancel/sweep.csv" || fail "sweep.csv after cancel + resume differs"
echo "slurm test: 2 ok: task 7 of job $JOB2 cancelled, collect named it missing, job $JOB3 reran only it"

# --- 3: a gait study as SLURM arrays: the condition's task waits for its base's ------------
# (docs/gait-study.md) The tiny study's base and one condition: the condition starts from the
# base's solution, so it must run after it; the report job after both.
GSTUDY=$ROOT/tests/study/tiny_gait_study.toml
"$FOOTBENCH" gait study "$GSTUDY" --cases nominal,stiff_achilles --mesh 10 --out "$WORK/gait" --slurm \
  --time 00:10:00 > "$WORK/gait-submit.txt" || fail "gait study --slurm: $(cat "$WORK/gait-submit.txt")"
GJSON=$WORK/gait/tiny/slurm.json
[ -f "$GJSON" ] || fail "no $GJSON"
job_field() { python3 -c "import json,sys; j=json.load(open('$GJSON'))['jobs']; print(next(x for x in j if x['what']==sys.argv[1])[sys.argv[2]])" "$1" "$2"; }
GBASES=$(job_field bases job)
GREPORT=$(job_field report job)
[ "$(job_field 'conditions of nominal' after)" = "${GBASES}_0" ] || fail "the condition array does not wait for task 0 of the bases: $(cat "$GJSON")"
grep -q -- '--array=0$' "$WORK/gait/tiny/bases.sbatch" || fail "bases.sbatch is not an array of index 0"
grep -q -- '--array=1$' "$WORK/gait/tiny/conditions-of-nominal.sbatch" || fail "conditions-of-nominal.sbatch is not an array of index 1"
wait_job "$GREPORT"
python3 - "$WORK/gait/tiny/report.json" << 'PY' || fail "gait study report after SLURM: $(cat "$WORK/gait/tiny/report.md" 2> /dev/null)"
import json, sys
r = json.load(open(sys.argv[1]))
rows = {c["case"]: c for c in r["cases"]}
assert rows["nominal"]["status"] == "converged", rows["nominal"]
assert rows["stiff_achilles"]["status"] == "converged", rows["stiff_achilles"]
assert rows["stiff_achilles"]["start"] == "warm from nominal", rows["stiff_achilles"]["start"]
PY
echo "slurm test: 3 ok: gait study: condition job after its base's task ${GBASES}_0, warm-started, report job $GREPORT"
echo "slurm test: passed in $(($(date +%s) - T0)) s"
