#!/usr/bin/env bash
# Speed and peak memory of segmentation inference (issue 21, part 5), on this machine's cores:
# `urabench segment predict` on one 1500 px MRD test tile and on one 1024 px scene, per member
# and for the max ensemble, without and with test-time flips (--flips: four passes an image), REPS
# times each (medians); then the prediction cache (with flips, as the experiment predicts): the same images
# predicted cold and again from the cache, which is what a second run of
# experiments/paper-mrd-model.toml does (the model source uses the same cache keys).
#   scripts/inference-bench.sh [MODELS_DIR (default models/mrd)] [REPS (default 5)]
# MODELS_DIR holds unet/model.pt and deeplabv3plus/model.pt (scripts/train-models.sh). Prints
# Markdown. "network s" is the forward passes' time as predict reports it (tiling included, model
# loading and image decoding not); "process s" and "peak MB" are the whole command's (/usr/bin/time).
set -euo pipefail
cd "$(dirname "$0")/.."
models=${1:-models/mrd}
reps=${2:-5}
cli=${URABENCH_BUILD:-build/release}/harness/urabench
data=${URABENCH_DATA:-$(cd .. && pwd)/shared/datasets}
for f in "$cli" "$models/unet/model.pt" "$models/deeplabv3plus/model.pt"; do
  [[ -e $f ]] || { echo "inference-bench: $f missing" >&2; exit 2; }
done
[[ -x /usr/bin/time ]] || { echo "inference-bench: needs /usr/bin/time (Debian package time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mrd=$(find "$data/mrd/png/test" -maxdepth 1 -name '*.png' 2>/dev/null | sort | head -n 1)
[[ -n $mrd ]] || { echo "inference-bench: no MRD test image under $data" >&2; exit 2; }
"$cli" synth --out "$work/synth" --count 1 --size 1024 --seed 7 >/dev/null
scene=$(find "$work/synth/images" -name '*.png' | sort | head -n 1)

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# predict ARGS...: one run; prints "network_s process_s peak_kb"
predict() {
  local out
  out=$(/usr/bin/time -f "TIME %e %M" "$cli" segment predict --device cpu --out "$work/out" "$@" 2>&1)
  local net proc kb
  net=$(sed -n 's/.*  \([0-9.]*\) s\( .*\)\{0,1\}$/\1/p' <<<"$out" | head -n 1)
  read -r proc kb < <(sed -n 's/^TIME \([0-9.]*\) \([0-9]*\)$/\1 \2/p' <<<"$out")
  echo "${net:-0} $proc $kb"
}

echo "Inference on $(nproc) cores, $(date -u +%F), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown); medians of $reps runs"
echo
echo "| image | models | flips | network s | process s | peak MB |"
echo "|---|---|---|---:|---:|---:|"
for image in "$mrd" "$scene"; do
  label=$([[ $image == "$mrd" ]] && echo "MRD tile $(basename "$image")" || echo "1024 px synthetic scene")
  for set in unet deeplabv3plus ensemble; do
    case $set in
      ensemble) args=(--model "$models/unet/model.pt" --model "$models/deeplabv3plus/model.pt") ;;
      *) args=(--model "$models/$set/model.pt") ;;
    esac
    for flips in no yes; do
      extra=()
      [[ $flips == yes ]] && extra=(--flips)
      : >"$work/samples"
      for ((r = 0; r < reps; ++r)); do predict "${args[@]}" "${extra[@]}" --images "$image" --no-cache >>"$work/samples"; done
      printf "| %s | %s | %s | %.2f | %.2f | %.0f |\n" "$label" "$set" "$flips" \
        "$(cut -d' ' -f1 "$work/samples" | median)" "$(cut -d' ' -f2 "$work/samples" | median)" \
        "$(cut -d' ' -f3 "$work/samples" | median | awk '{ print $1 / 1024 }')"
    done
  done
done

# The cache: four MRD test tiles, both members, cold then warm.
mkdir -p "$work/four"
find "$data/mrd/png/test" -maxdepth 1 -name '*.png' | sort | head -n 4 | while read -r f; do ln -s "$f" "$work/four/"; done
ens=(--model "$models/unet/model.pt" --model "$models/deeplabv3plus/model.pt" --images "$work/four" --cache "$work/cache" --flips)
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N); awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'; }
cold=$(seconds "$cli" segment predict --device cpu --out "$work/cold" "${ens[@]}")
warm=$(seconds "$cli" segment predict --device cpu --out "$work/warm" "${ens[@]}")
echo
printf "Prediction cache, 4 MRD tiles, both members, flips: cold %.2f s, from the cache %.2f s (%.1f %% of cold, process start and model loading included)\n" \
  "$cold" "$warm" "$(awk -v w="$warm" -v c="$cold" 'BEGIN { print 100 * w / c }')"
