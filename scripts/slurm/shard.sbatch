#!/usr/bin/env bash
# One shard of a urabench experiment per Slurm array task. Submitted by submit.sh, which sets:
#   URABENCH_BIN     the urabench executable (absolute)
#   URABENCH_CONFIG  the experiment file (absolute)
#   URABENCH_OUT     the run's folder; this task writes only URABENCH_OUT/shards/<task id>/
#   URABENCH_SHARDS  the shard count N (a resubmitted single task has SLURM_ARRAY_TASK_COUNT=1,
#                    so N is passed explicitly; without it SLURM_ARRAY_TASK_COUNT is used)
# and optionally URABENCH_DATA (data root) and URABENCH_RUN_ARGS (more `urabench run` options).
#
# Task i runs `urabench run --shard i/N --resume`: a task that is requeued (node failure, preemption)
# or resubmitted keeps the cases its earlier attempt finished and runs only the rest. Each task has
# its own output folder and its own log, so no two tasks ever write the same file.
#SBATCH --job-name=urabench-shard
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --cpus-per-task=1
set -euo pipefail

: "${URABENCH_BIN:?set by submit.sh}" "${URABENCH_CONFIG:?set by submit.sh}" "${URABENCH_OUT:?set by submit.sh}"
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with scripts/slurm/submit.sh}"
task=$SLURM_ARRAY_TASK_ID
shards=${URABENCH_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
if [ "$task" -ge "$shards" ]; then
  echo "shard.sbatch: array task $task but only $shards shard(s); array indices must be 0..N-1" >&2
  exit 2
fi
threads=${SLURM_CPUS_PER_TASK:-1}
out="$URABENCH_OUT/shards/$task"
echo "shard.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$task (restart ${SLURM_RESTART_COUNT:-0}) on $(hostname): shard $task/$shards, $threads thread(s) -> $out"

args=(run --config "$URABENCH_CONFIG" --out "$out" --shard "$task/$shards" --threads "$threads" --resume --quiet)
[ -n "${URABENCH_DATA:-}" ] && args+=(--data "$URABENCH_DATA")
# shellcheck disable=SC2206  # word splitting of the extra options is intended
[ -n "${URABENCH_RUN_ARGS:-}" ] && args+=($URABENCH_RUN_ARGS)
# The tables a shard prints are of that shard alone; the merge job writes the run's.
exec "$URABENCH_BIN" "${args[@]}" > /dev/null
