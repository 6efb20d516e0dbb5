#!/usr/bin/env bash
# End-to-end test of scripts/slurm/ on a one-node Slurm cluster started here, for CI:
#   1. a 4-task array of experiments/paper-mrd.toml plus its merge job (submit.sh), waited for;
#   2. the merged records (minus time fields) and tables (minus time columns) must equal those of a
#      single-process `urabench run`;
#   3. the whole again, with one task cancelled (scancel) while it runs and then resubmitted
#      (submit.sh ... INDEX): it resumes, and the merge must still be identical.
#
#   scripts/slurm/test-local-cluster.sh [URABENCH_BIN]     (default build/release/harness/urabench)
#
# Needs slurm-wlm and munge (URABENCH_WITH_SLURM=ON scripts/install-deps.sh), root (the daemons run
# as root with a generated slurm.conf and munge key in a temporary folder, on their own ports), and
# the MRD samples ($URABENCH_DATA, else ../shared/datasets beside the clone). The daemons are started
# by this script and stopped by their pids on exit. Exit status: 0 passed, 1 failed, 77 SKIPPED
# (printed with the reason; Slurm could not start here, or data or tools are missing).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
bin=$(realpath -m "${1:-$repo/build/release/harness/urabench}")
config="$repo/experiments/paper-mrd.toml"
tasks=4
wait_limit=${URABENCH_SLURM_WAIT:-600}   # seconds, for each wait below

skip() { echo "slurm test: SKIPPED: $*"; exit 77; }
fail() { echo "slurm test: FAILED: $*"; exit 1; }

[ -x "$bin" ] || skip "no urabench executable at $bin (build first)"
for tool in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$tool" > /dev/null || skip "'$tool' not installed (URABENCH_WITH_SLURM=ON scripts/install-deps.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmd"
export URABENCH_DATA=${URABENCH_DATA:-$(realpath -m "$repo/../shared/datasets")}
[ -d "$URABENCH_DATA/mrd" ] || skip "no MRD data under $URABENCH_DATA"

tmp=$(mktemp -d /tmp/urabench-slurm.XXXXXX)
pids=()
cleanup() {
  local status=$?
  # Stop what this script started, by pid, newest first; then wait for them.
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
    for log in "$tmp"/*.log "$tmp"/run/logs/*.log "$tmp"/cancel/logs/*.log; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT

# Bounded wait: until CONDITION (a command) succeeds, at most wait_limit seconds.
wait_for() {
  local what=$1; shift
  local deadline=$((SECONDS + wait_limit))
  until "$@"; do
    [ $SECONDS -lt $deadline ] || return 1
    sleep 0.2
  done
}

# --- munge and a one-node cluster on localhost, all state under $tmp ---
host=$(hostname -s)
ports=$((20000 + RANDOM % 20000))
mkdir -p "$tmp/munge" "$tmp/key" "$tmp/state" "$tmp/spool"
chmod 0755 "$tmp/munge"  # the socket's folder: clients need to reach it
chmod 0700 "$tmp/key"
dd if=/dev/urandom of="$tmp/key/munge.key" bs=1024 count=1 status=none
chmod 0400 "$tmp/key/munge.key"
munged --foreground --force --key-file="$tmp/key/munge.key" --socket="$tmp/munge/munge.sock" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/key/seed" \
  > "$tmp/munged.out.log" 2>&1 &
pids+=($!)
wait_for munge test -S "$tmp/munge/munge.sock" || skip "munged did not start: $(tail -n 3 "$tmp/munged.log" "$tmp/munged.out.log" 2>/dev/null)"

cpus=$(nproc)
cat > "$tmp/slurm.conf" <<CONF
ClusterName=urabench-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ports
SlurmdPort=$((ports + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
SlurmctldTimeout=30
SlurmdTimeout=30
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" > "$tmp/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -N "$host" -f "$SLURM_CONF" > "$tmp/slurmd.out.log" 2>&1 &
pids+=($!)
node_idle() { sinfo -h -N -o '%t' 2> /dev/null | grep -qx idle; }
wait_limit=60 wait_for node node_idle ||
  skip "Slurm did not start here (node not idle within 60 s): $(tail -n 2 "$tmp/slurmctld.log" "$tmp/slurmd.log" "$tmp/slurmctld.out.log" "$tmp/slurmd.out.log" 2>/dev/null | tr '\n' ' ')"
echo "slurm test: cluster up ($host, $cpus CPU(s), slurm $(sinfo -V | cut -d' ' -f2))"

# --- the reference: one process ---
"$bin" run --quiet --config "$config" --out "$tmp/single" > /dev/null

untimed_records() {  # records.jsonl without the time fields
  sed -E 's/"(seconds|initial_seconds|replan_seconds|worst_replan_seconds)":[-0-9.eE+]+/"\1":0/g' "$1/records.jsonl"
}
untimed_table() {  # a table file without its time column
  case "$1" in
    *.md) awk -F'|' -v OFS='|' '/^\|/ { if (!col) for (i = 1; i <= NF; i++) if ($i ~ /^ time (ms|s) $/) col = i;
                                        if (col) { $col = ""; } } { print }' "$1" ;;
    *.csv) awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "seconds") col = i } { if (col) $col = ""; print }' "$1" ;;
    *table_static.tex) awk -F'&' -v OFS='&' 'NF == 7 { $7 = "" } { print }' "$1" ;;
    *) cat "$1" ;;
  esac
}
same_as_single() {  # merged folder $1 equals the single-process run
  local merged=$1 t
  [ -f "$merged/records.jsonl" ] || fail "$merged has no records.jsonl"
  diff <(untimed_records "$tmp/single") <(untimed_records "$merged") > /dev/null ||
    fail "$merged/records.jsonl differs from a single-process run (times aside)"
  for t in table_static.md table_static.csv table_static.tex table_dynamic.md table_dynamic.csv table_dynamic.tex; do
    diff <(untimed_table "$tmp/single/$t") <(untimed_table "$merged/$t") ||
      fail "$merged/$t differs from a single-process run (time column aside)"
  done
  grep -q '"status": "complete"' "$merged/manifest.json" || fail "$merged/manifest.json is not complete"
}
job_gone() { [ -z "$(squeue -h -j "$1" -o %i 2> /dev/null)" ]; }
job_running() { squeue -h -j "$1" -t RUNNING -o %i 2> /dev/null | grep -q .; }
lines() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }

# --- 1. a 4-task array and its merge ---
read -r array merge < <(URABENCH_BIN="$bin" "$here/submit.sh" "$config" "$tmp/run" "$tasks")
wait_for "merge job $merge" job_gone "$merge" || fail "array $array / merge $merge not done within ${wait_limit} s"
same_as_single "$tmp/run/merged"
[ "$(ls "$tmp/run/logs"/shard-*.log | wc -l)" -eq "$tasks" ] || fail "expected one log per task in $tmp/run/logs"
echo "slurm test: 4-task array + merge equal a single-process run"

# --- 2. one task cancelled mid-run, then resubmitted ---
victim=2
records="$tmp/cancel/shards/$victim/records.jsonl"
read -r array merge < <(URABENCH_BIN="$bin" "$here/submit.sh" "$config" "$tmp/cancel" "$tasks")
started() { job_running "${array}_$victim" && [ "$(lines "$records")" -ge 1 ]; }
wait_for "task $victim running" started || fail "task ${array}_$victim did not start within ${wait_limit} s"
scancel "${array}_$victim"
wait_for "task $victim gone" job_gone "${array}_$victim" || fail "task ${array}_$victim did not stop"
done_before=$(lines "$records")
wait_for "the other tasks" job_gone "$array" || fail "array $array not done within ${wait_limit} s"
wait_for "merge job $merge cancelled" job_gone "$merge" || fail "merge job $merge still queued after its dependency failed"
[ ! -f "$tmp/cancel/merged/records.jsonl" ] || fail "the merge ran although task $victim was cancelled"
expected=$(grep -o '"in_shard": [0-9]*' "$tmp/run/shards/$victim/manifest.json" | grep -o '[0-9]*$')
if [ "$done_before" -ge "$expected" ]; then
  fail "task $victim finished all $expected cases before scancel reached it; nothing was cut short"
fi
echo "slurm test: task $victim cancelled after $done_before of $expected cases"
read -r array merge < <(URABENCH_BIN="$bin" "$here/submit.sh" "$config" "$tmp/cancel" "$tasks" "$victim")
wait_for "merge job $merge" job_gone "$merge" || fail "resubmitted task / merge $merge not done within ${wait_limit} s"
grep -q "\"resumed\": $done_before," "$tmp/cancel/shards/$victim/manifest.json" ||
  fail "the resubmitted task $victim did not resume its $done_before finished case(s) (see its manifest.json)"
same_as_single "$tmp/cancel/merged"
echo "slurm test: cancelled and resubmitted task resumed; merge equals a single-process run"
echo "slurm test: PASSED"
