#!/usr/bin/env bash
# Side by side with Warthog (a well-known optimised C++ grid-search library, MIT; its source is in
# ../shared/peers/warthog-core): builds Warthog into build/peers/, runs its `astar` and urabench's
# `astar` on the same MovingAI scenarios, one thread each, and prints per map the problems, the
# expansions and total search time of each, their ratios, and the cost disagreements (must be 0).
#
# Usage: scripts/peer-bench.sh [LONGEST [MAPS_DIR]]
#   LONGEST   the longest scenarios taken per map (default 200; 0 = every scenario)
#   MAPS_DIR  a folder of X.map beside X.map.scen (default ../shared/datasets/movingai)
# Environment: URABENCH_BUILD (default build/release) names the urabench build to time;
#   PEER_BENCH_REPEATS (default 3) runs each side that many times and keeps each map's fastest total;
#   PEER_BENCH_ASTAR_PARAMS (default "immediate_expansion = false": f-ties depth-first through the
#   radix heap, which expands what Warthog's ties to larger g expand; docs/benchmarks.md) gives
#   urabench's astar parameters as a TOML inline table's body; set it empty for astar's defaults.
# Both sides time the search alone, with the map loaded and the search memory warm: Warthog's
# per-search nanoseconds, urabench's per-case planner seconds from `urabench run --threads 1`.
# Exits non-zero when a cost disagrees or a side fails.
set -euo pipefail
cd "$(dirname "$0")/.."

longest=${1:-200}
maps_dir=${2:-../shared/datasets/movingai}
build=${URABENCH_BUILD:-build/release}
repeats=${PEER_BENCH_REPEATS:-3}
: "${PEER_BENCH_ASTAR_PARAMS=immediate_expansion = false}"
peers=build/peers
warthog_src=../shared/peers/warthog-core
[ -d "$warthog_src" ] || { echo "peer-bench: Warthog's source not found at $warthog_src" >&2; exit 2; }
[ -d "$maps_dir" ] || { echo "peer-bench: no maps folder $maps_dir" >&2; exit 2; }
[ -x "$build/harness/urabench" ] || { echo "peer-bench: build urabench first ($build/harness/urabench)" >&2; exit 2; }

# Warthog: its own CMake project, Release, never linked into urabench.
cmake -S "$warthog_src" -B "$peers/warthog" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
cmake --build "$peers/warthog" --target warthog_app -j "$(nproc)" >/dev/null
warthog="$peers/warthog/warthog"
[ -x "$warthog" ] || warthog=$(find "$peers/warthog" -name warthog -type f -perm -u+x | head -1)

work="$peers/bench"
rm -rf "$work"
mkdir -p "$work/scen"
# The subset: the LONGEST scenarios of each map by optimal length (ties by file order), in file order.
for scen in "$maps_dir"/*.map.scen; do
  map="${scen%.scen}"
  [ -f "$map" ] || continue
  name=$(basename "$map")
  ln -sf "$(realpath "$map")" "$work/scen/$name"
  python3 - "$scen" "$work/scen/$name.scen" "$longest" <<'EOF'
import sys
src, dst, longest = sys.argv[1], sys.argv[2], int(sys.argv[3])
lines = open(src).read().splitlines()
rows = [(i, l) for i, l in enumerate(lines[1:]) if l.strip()]
if longest > 0:
    keep = sorted(rows, key=lambda r: (-float(r[1].split()[8]), r[0]))[:longest]
    rows = sorted(keep)
with open(dst, "w") as out:
    out.write(lines[0] + "\n")
    for _, l in rows:
        out.write(l + "\n")
EOF
done

# urabench: the same scenarios through the harness (astar with MovingAI's movement rule).
cat >"$work/peer.toml" <<EOF
name = "peer-bench"
description = "urabench astar on the scenarios Warthog runs (scripts/peer-bench.sh)"
[[datasets]]
type = "movingai"
name = "movingai"
path = "$(realpath "$work/scen")"
required = true
[[planners]]
name = "astar"
params = { ${PEER_BENCH_ASTAR_PARAMS} }
EOF

for r in $(seq 1 "$repeats"); do
  for scen in "$work"/scen/*.map.scen; do
    "$warthog" --alg astar --scen "$scen" --map "${scen%.scen}" >"$work/warthog-$(basename "$scen").$r.tsv" 2>/dev/null
  done
  "$build/harness/urabench" run --quiet --threads 1 --config "$work/peer.toml" --out "$work/urabench.$r" >/dev/null
done

python3 - "$work" "$repeats" <<'EOF'
import glob, json, os, sys
work, repeats = sys.argv[1], int(sys.argv[2])
maps = sorted(os.path.basename(p)[:-len(".map.scen")] for p in glob.glob(f"{work}/scen/*.map.scen"))
bad = 0
print(f"{'map':<20} {'N':>5} {'warthog exp':>12} {'urabench exp':>13} {'exp ratio':>9} "
      f"{'warthog ms':>11} {'urabench ms':>12} {'speed-up':>9} {'cost diff':>9}")
for m in maps:
    best_w, best_u, w_rows, u_rows = None, None, None, None
    for r in range(1, repeats + 1):
        rows = [l.split("\t") for l in open(f"{work}/warthog-{m}.map.scen.{r}.tsv").read().splitlines()[1:] if l]
        t = sum(int(x[7]) for x in rows) / 1e6
        if best_w is None or t < best_w:
            best_w, w_rows = t, rows
        recs = [json.loads(l) for l in open(f"{work}/urabench.{r}/records.jsonl") if l.strip()]
        recs = sorted((x for x in recs if x["image"] == m), key=lambda x: x["problem"])
        t = sum(x["seconds"] for x in recs) * 1e3
        if best_u is None or t < best_u:
            best_u, u_rows = t, recs
    if len(w_rows) != len(u_rows):
        print(f"{m}: warthog solved {len(w_rows)} scenarios, urabench {len(u_rows)}")
        bad += 1
        continue
    # Warthog prints costs with 6 significant digits: equal within 1e-5 relative. A real difference
    # is at least sqrt(2) - 1 = 0.41, i.e. 4e-4 relative on the longest published paths.
    diff = sum(1 for w, u in zip(w_rows, u_rows)
               if u["cost"] is None or abs(float(w[9]) - u["cost"]) > 1e-5 * max(1.0, u["cost"]))
    bad += diff
    we = sum(int(x[2]) for x in w_rows)
    ue = sum(x["expanded"] for x in u_rows)
    print(f"{m:<20} {len(w_rows):>5} {we:>12} {ue:>13} {ue / max(we, 1):>9.2f} "
          f"{best_w:>11.2f} {best_u:>12.2f} {best_w / max(best_u, 1e-9):>8.2f}x {diff:>9}")
print(f"(fastest of {repeats} runs per side; speed-up = Warthog's search time / urabench's; "
      f"cost diff = scenarios whose costs differ)")
sys.exit(1 if bad else 0)
EOF
