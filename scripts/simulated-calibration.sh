#!/usr/bin/env bash
# The simulated source against the maps of a network (issue 21, part 3): scores, connectivity, gaps
# and false-positive blobs of the ensemble's MRD maps (a finished model-map run, default
# results/mrd-model), of the simulated source with the paper's targets (preset "paper") and with the
# presets calibrated to a network's maps ("cpu-ensemble": the first CPU recipe's ensemble,
# "cpu-ensemble-3": the third's), on the same images, problems and seeds; prints the Markdown table
# of results/simulated-calibration.md.
#   scripts/simulated-calibration.sh [RUN_DIR] > table.md
# The ensemble's column comes from RUN_DIR/map_structure.json where the run has one (`urabench maps
# RUN_DIR` writes it); otherwise its maps are scored anew, which needs the run's model files and
# prediction cache.
set -euo pipefail
cd "$(dirname "$0")/.."
run=${1:-results/mrd-model}
cli=${URABENCH_BUILD:-build/release}/harness/urabench
[[ -x $cli ]] || { echo "simulated-calibration: $cli not built" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [[ -f $run/map_structure.json ]]; then
  mkdir -p "$work/model" && cp "$run/map_structure.json" "$work/model/"
else
  "$cli" maps "$run" --out "$work/model" --source "$(jq -c '.experiment.source' "$run/manifest.json")" >/dev/null
fi
"$cli" maps "$run" --out "$work/paper" --source '{"type": "simulated", "preset": "paper"}' >/dev/null
"$cli" maps "$run" --out "$work/calibrated" --source '{"type": "simulated", "preset": "cpu-ensemble"}' >/dev/null
"$cli" maps "$run" --out "$work/third" --source '{"type": "simulated", "preset": "cpu-ensemble-3"}' >/dev/null
key='"mrd/test"'
stats=(recall iou_traversable mean_iou connected_at_05 connected_at_03 solvable_at_05 solvable_at_03 route_miss_rate road_miss_rate gaps_per_1000_cells gap_median gap_mean gap_p90
       false_positives_per_100k false_positive_median false_positive_mean false_positive_p90
       mean_probability_traversable mean_probability_blocked)
echo "| statistic (MRD test, $(jq -r ".$key.images" "$work/model/map_structure.json") images, $(jq -r ".$key.problems" "$work/model/map_structure.json") problems) | ensemble maps | simulated, preset paper | off by | simulated, preset cpu-ensemble | off by | simulated, preset cpu-ensemble-3 | off by |"
echo "|---|---|---|---|---|---|---|---|"
for s in "${stats[@]}"; do
  m=$(jq ".$key.$s" "$work/model/map_structure.json")
  p=$(jq ".$key.$s" "$work/paper/map_structure.json")
  c=$(jq ".$key.$s" "$work/calibrated/map_structure.json")
  t=$(jq ".$key.$s" "$work/third/map_structure.json")
  awk -v s="$s" -v m="$m" -v p="$p" -v c="$c" -v t="$t" 'function off(x) { return m == 0 ? "-" : sprintf("%+.0f %%", 100 * (x - m) / m) }
    BEGIN { printf "| %s | %.3f | %.3f | %s | %.3f | %s | %.3f | %s |\n", s, m, p, off(p), c, off(c), t, off(t) }'
done
