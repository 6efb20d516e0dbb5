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
export URABENCH_DATA=${URABENCH_DATA:-$(realpath -m "$repo/../shared/datasets")}
[ -d "$URABENCH_DATA/mrd" ] || skip "no MRD data under $URABENCH_DATA"

# shellcheck source=scripts/slurm/local-cluster.sh
source "$here/local-cluster.sh"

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
logs=("$tmp/run/logs"/shard-*.log)
[ "${#logs[@]}" -eq "$tasks" ] || fail "expected one log per task in $tmp/run/logs, found ${#logs[@]}"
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
grep -Eq "\"resumed\": $done_before([^0-9]|\$)" "$tmp/cancel/shards/$victim/manifest.json" ||
  fail "the resubmitted task $victim did not resume its $done_before finished case(s) (see its manifest.json)"
same_as_single "$tmp/cancel/merged"
echo "slurm test: cancelled and resubmitted task resumed; merge equals a single-process run"
echo "slurm test: PASSED"
