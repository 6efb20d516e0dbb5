#!/usr/bin/env bash
# Measures a sharded run on a one-node Slurm cluster started here (local-cluster.sh): the single
# process at all cores, then arrays of 1, 2 and 4 tasks (or the counts given) with their merge,
# wall time from submission to the end of the merge job. Numbers for docs/scaling.md.
#
#   scripts/slurm/measure-local.sh [URABENCH_BIN] [CONFIG] [TASKS...]
#
# A task gets max(1, cores / TASKS) CPUs. Prints one line per run: what, wall seconds, and the
# per-shard wall seconds from the shard manifests.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
bin=$(realpath -m "${1:-$repo/build/release/harness/urabench}")
config=$(realpath -m "${2:-$repo/experiments/paper-mrd.toml}")
shift $(($# < 2 ? $# : 2))
counts=("${@:-1 2 4}")
# shellcheck disable=SC2206
counts=(${counts[*]})
skip() { echo "measure: SKIPPED: $*"; exit 77; }
fail() { echo "measure: FAILED: $*"; exit 1; }
export URABENCH_DATA=${URABENCH_DATA:-$(realpath -m "$repo/../shared/datasets")}
# shellcheck source=scripts/slurm/local-cluster.sh
source "$here/local-cluster.sh"
job_gone() { [ -z "$(squeue -h -j "$1" -o %i 2> /dev/null)" ]; }
elapsed() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }
manifest_seconds() { grep -o '"seconds": [0-9.e+-]*' "$1" | tail -1 | grep -o '[0-9.e+-]*$'; }

start=$(date +%s.%N)
"$bin" run --quiet --config "$config" --out "$tmp/single" --threads "$cpus" > /dev/null
echo "single process, $cpus thread(s): $(elapsed "$start") s"
for n in "${counts[@]}"; do
  per=$((cpus / n)); [ "$per" -ge 1 ] || per=1
  start=$(date +%s.%N)
  read -r _ merge < <(URABENCH_BIN="$bin" URABENCH_CPUS="$per" "$here/submit.sh" "$config" "$tmp/a$n" "$n" 2> /dev/null)
  wait_for "merge $merge" job_gone "$merge" || fail "array of $n not done within $wait_limit s"
  wall=$(elapsed "$start")
  [ -f "$tmp/a$n/merged/records.jsonl" ] || fail "array of $n: no merged records (see $tmp/a$n/logs)"
  shards=""
  for ((i = 0; i < n; i++)); do shards+=" $(manifest_seconds "$tmp/a$n/shards/$i/manifest.json")"; done
  echo "array of $n task(s) x $per CPU(s) + merge: $wall s (each shard's own wall time:$shards s)"
done
