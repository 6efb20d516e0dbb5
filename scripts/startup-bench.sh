#!/usr/bin/env bash
# What a whole `urabench` process costs: the median over N runs (default 20) of its wall time, its
# CPU time (user + system, from the shell's child rusage) and its peak memory (max RSS, from
# /usr/bin/time), for `--version`, a one-problem `plan` on a 600x600 MRD map with astar (the
# authors' probability map and ground truth of 18028750_15, problem 0 of mrd-test-authors.csv), the
# same plan without --gt, and `segment --help` (the one that loads LibTorch). Prints a Markdown table.
#   scripts/startup-bench.sh                  build dir $URABENCH_BUILD (default build/release)
#   URABENCH_STARTUP_RUNS=50 scripts/startup-bench.sh
# Targets (docs/benchmarks.md): --version under 20 ms and 20 MB; the plan under 50 ms.
# Wall time on a shared machine includes waiting for a core; CPU time does not.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${URABENCH_BUILD:-build/release}
exe=${URABENCH_EXE:-$build/harness/urabench}
runs=${URABENCH_STARTUP_RUNS:-20}
pair=${URABENCH_SHARED:-../shared}/reference-runs/authors-code/18028750_15
[[ -x $exe ]] || { echo "startup-bench: $exe not built (set URABENCH_BUILD or URABENCH_EXE)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "startup-bench: /usr/bin/time missing (scripts/install-deps.sh installs package 'time')" >&2; exit 2; }
for f in probability.npy ground_truth.png; do
  [[ -f $pair/$f ]] || { echo "startup-bench: $pair/$f missing (set URABENCH_SHARED to the shared data folder)" >&2; exit 2; }
done

# The CPU time (ms) of all finished children, from a file written by bash's `times` (its second
# line: children's user and system time). `times` must run in this shell, not a subshell.
cpu_ms() {
  local line
  line=$(tail -n 1 "$1")
  [[ $line =~ ^([0-9]+)m([0-9.]+)s\ ([0-9]+)m([0-9.]+)s$ ]] || { echo "startup-bench: cannot read times: $line" >&2; exit 2; }
  awk -v um="${BASH_REMATCH[1]}" -v us="${BASH_REMATCH[2]}" -v sm="${BASH_REMATCH[3]}" -v ss="${BASH_REMATCH[4]}" \
    'BEGIN { printf "%.3f", (um * 60 + us + sm * 60 + ss) * 1000 }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { printf "%.1f", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# measure LABEL ARGS...: one table row. Wall and CPU from runs of the command alone, max RSS from as
# many runs under /usr/bin/time (whose own fork and exec would otherwise count in the wall time).
measure() {
  local label=$1 i t0 t1
  shift
  "$exe" "$@" >"$tmp/out" 2>&1 || { echo "startup-bench: '$label' failed:" >&2; cat "$tmp/out" >&2; exit 1; }
  : >"$tmp/wall"; : >"$tmp/cpu"; : >"$tmp/rss"
  for ((i = 0; i < runs; ++i)); do
    # Nothing but the command runs between the two snapshots.
    times >"$tmp/times0"
    t0=$EPOCHREALTIME
    "$exe" "$@" >/dev/null 2>&1
    t1=$EPOCHREALTIME
    times >"$tmp/times1"
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f\n", (b - a) * 1000 }' >>"$tmp/wall"
    awk -v a="$(cpu_ms "$tmp/times0")" -v b="$(cpu_ms "$tmp/times1")" 'BEGIN { printf "%.3f\n", b - a }' >>"$tmp/cpu"
    /usr/bin/time -f %M -o "$tmp/one" "$exe" "$@" >/dev/null 2>&1
    awk '{ printf "%.1f\n", $1 / 1024 }' "$tmp/one" >>"$tmp/rss"
  done
  local planner=""
  if grep -q '"seconds":' "$tmp/out"; then
    planner=$(sed -n 's/.*"seconds":\([0-9.e+-]*\).*/\1/p' "$tmp/out" | awk '{ printf "%.1f", $1 * 1000 }')
  fi
  printf '| %-28s | %9s | %8s | %11s | %10s |\n' "$label" "$(median <"$tmp/wall")" "$(median <"$tmp/cpu")" \
    "$(median <"$tmp/rss")" "${planner:--}"
}

plan=(plan --prob "$pair/probability.npy" --gt "$pair/ground_truth.png" --start 12,198 --goal 334,368 --planner astar)
echo "urabench startup: median of $runs runs, $(nproc) cores, $(date -u +%F), $exe"
echo
printf '| %-28s | %9s | %8s | %11s | %10s |\n' command "wall (ms)" "CPU (ms)" "max RSS (MB)" "planner (ms)"
printf '|%s|%s|%s|%s|%s|\n' "$(printf -- '-%.0s' {1..30})" ----------: ---------: ------------: -----------:
measure "--version" --version
measure "plan 600x600 astar" "${plan[@]}"
measure "plan 600x600 astar, no --gt" "${plan[@]:0:3}" "${plan[@]:5}"
if "$exe" segment --help >/dev/null 2>&1; then measure "segment --help (LibTorch)" segment --help; fi
