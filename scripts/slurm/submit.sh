#!/usr/bin/env bash
# Submits a urabench experiment as a Slurm job array, one shard per task, and a merge job that runs
# once every task has succeeded (--dependency=afterok).
#
#   scripts/slurm/submit.sh CONFIG OUT TASKS [INDICES]
#
# CONFIG   experiment file (experiments/*.toml)
# OUT      run folder: OUT/shards/<i>/ per task, OUT/logs/ (one log per task attempt), OUT/merged/
# TASKS    shard count N; the array is 0..N-1 and task i runs shard i/N
# INDICES  optional Slurm array indices to (re)submit, e.g. "2" or "1,3": a task that was cancelled
#          or failed resumes where it stopped; a new merge job waits for them. N stays TASKS.
#
# Environment: URABENCH_BIN (default build/release/harness/urabench), URABENCH_DATA (data root),
# URABENCH_CPUS (cpus per task, default 1; the shard's --threads), URABENCH_RUN_ARGS (more `run`
# options) and URABENCH_SBATCH_ARGS (more sbatch options for both jobs, e.g. "--partition=long
# --time=02:00:00"). Prints "ARRAY_JOB_ID MERGE_JOB_ID" on stdout.
set -euo pipefail
if [ $# -lt 3 ] || [ $# -gt 4 ]; then
  sed -n '5,11p' "$0" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
config=$(realpath -e "$1")
out=$(realpath -m "$2")
tasks=$3
indices=${4:-0-$((tasks - 1))}
if ! [[ "$tasks" =~ ^[1-9][0-9]*$ ]]; then
  echo "submit.sh: TASKS '$tasks' must be a positive integer" >&2
  exit 2
fi
bin=$(realpath -e "${URABENCH_BIN:-$repo/build/release/harness/urabench}")
cpus=${URABENCH_CPUS:-1}
mkdir -p "$out/logs" "$out/shards"

export URABENCH_BIN="$bin" URABENCH_CONFIG="$config" URABENCH_OUT="$out" URABENCH_SHARDS="$tasks"
export URABENCH_DATA="${URABENCH_DATA:-}" URABENCH_RUN_ARGS="${URABENCH_RUN_ARGS:-}"
# shellcheck disable=SC2206
extra=(${URABENCH_SBATCH_ARGS:-})
array=$(sbatch --parsable --array="$indices" --cpus-per-task="$cpus" --export=ALL \
  --output="$out/logs/shard-%a.job-%A.log" "${extra[@]}" "$here/shard.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --kill-on-invalid-dep=yes --export=ALL \
  --output="$out/logs/merge.job-%j.log" "${extra[@]}" "$here/merge.sbatch")
merge=${merge%%;*}
echo "submit.sh: array job $array (tasks $indices of $tasks), merge job $merge after it; logs in $out/logs" >&2
echo "$array $merge"
