# shellcheck shell=bash
# Sourced by test-local-cluster.sh and measure-local.sh: a one-node Slurm cluster on localhost,
# all of its state (munge key and socket, slurm.conf, spool, logs) in a fresh temporary folder $tmp,
# on random ports. The caller defines skip MESSAGE and fail MESSAGE and may set wait_limit (seconds).
# Afterwards SLURM_CONF points the clients (sbatch, squeue, scancel) at it; the daemons (munged,
# slurmctld, slurmd) run in the foreground of this shell's children and are stopped by their pids
# when the shell exits (trap), then $tmp is removed. Every wait is bounded (wait_for).
wait_limit=${wait_limit:-600}
for tool in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$tool" > /dev/null || skip "'$tool' not installed (URABENCH_WITH_SLURM=ON scripts/install-deps.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmd"

tmp=$(mktemp -d /tmp/urabench-slurm.XXXXXX)
chmod 0755 "$tmp"  # munge clients must reach the socket below it; the key has its own 0700 folder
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
    for log in "$tmp"/*.log "$tmp"/*/logs/*.log; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT

# wait_for WHAT COMMAND...: runs COMMAND until it succeeds, at most wait_limit seconds (then says WHAT).
wait_for() {
  local what=$1; shift
  local deadline=$((SECONDS + wait_limit))
  until "$@"; do
    if [ $SECONDS -ge $deadline ]; then
      echo "timed out after ${wait_limit} s waiting for: $what" >&2
      return 1
    fi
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
echo "local cluster up ($host, $cpus CPU(s), slurm $(sinfo -V | cut -d' ' -f2))"

