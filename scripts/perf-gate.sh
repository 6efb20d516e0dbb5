#!/usr/bin/env bash
# CI performance regression gate: runs a short benchmark subset with --benchmark_format=json and
# `urabench compare`s it against the committed baseline results/baselines/perf-gate.json:
# deterministic counters must match exactly, times (as ratios to BM_Reference of the same run)
# may not grow by more than URABENCH_PERF_TOLERANCE (default 0.25). Exits non-zero on failure.
#   scripts/perf-gate.sh                      check (build dir: $URABENCH_BUILD, default build/ci)
#   scripts/perf-gate.sh --update "reason"    rewrite the baseline and log the reason in
#                                             results/baselines/CHANGES.md (commit both together)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${URABENCH_BUILD:-build/ci}
bench=$build/bench/urabench_bench
cli=$build/harness/urabench
baseline=results/baselines/perf-gate.json
# Planners on the synthetic problem set (no data needed), the A* core per queue, the reference.
filter='^BM_Reference$|^BM_AStarQueue<AStar(FourAry|RadixDefault)>$|^BM_StaticPlanner/(astar|dijkstra)$|^BM_ProblemSet/synthetic_(astar|astar30|dijkstra|urastar|rrtstar|dstarlite|rrastar)$'
for exe in "$bench" "$cli"; do
  [[ -x $exe ]] || { echo "perf-gate: $exe not built (set URABENCH_BUILD)" >&2; exit 2; }
done
out=$(mktemp --suffix=.json)
trap 'rm -f "$out"' EXIT
measure() {
  "$bench" --benchmark_filter="$filter" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_min_time=0.2 --benchmark_format=json >"$out"
}
measure
if [[ ${1:-} == --update ]]; then
  reason=${2:?usage: scripts/perf-gate.sh --update "why the counters or times changed"}
  cat "$out" >"$baseline"  # not cp: keep the committed file mode, not mktemp's 0600
  printf -- '- %s: %s\n' "$(date -u +%F)" "$reason" >>results/baselines/CHANGES.md
  echo "perf-gate: baseline updated; commit $baseline and results/baselines/CHANGES.md together"
  exit 0
fi
# A regression must show in URABENCH_PERF_ATTEMPTS (default 2) measurements in a row: a real
# slowdown repeats, a burst from another tenant of a shared machine does not (one CI run failed
# A* by +55 % that two reruns of the same build measured at +3 % and -3 %). Counters are
# deterministic, so a counter change fails every attempt.
attempts=${URABENCH_PERF_ATTEMPTS:-2}
for ((attempt = 1; ; ++attempt)); do
  status=0
  "$cli" compare "$baseline" "$out" --tolerance "${URABENCH_PERF_TOLERANCE:-0.25}" || status=$?
  if ((status != 1 || attempt >= attempts)); then exit "$status"; fi
  echo "perf-gate: attempt $attempt of $attempts failed; measuring again"
  measure
done
