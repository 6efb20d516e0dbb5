#!/usr/bin/env bash
# Trains the segmentation ensemble of the URA* paper on a CPU (docs/segmentation.md, "A CPU recipe")
# and scores it on the MRD test split:
#   scripts/train-models.sh OUT [--threads N] [--epochs N]
# OUT/unet and OUT/deeplabv3plus: model.pt, checkpoint.pt, config.json, metrics.csv (per epoch);
# OUT/pred: the members' and the ensemble's probability maps of the 48 test images;
# OUT/eval: table_segmentation.{md,tex,csv} and per-image scores; OUT/learning_curve.csv: both
# members' loss and validation IoU per epoch; OUT/command.txt: what ran, on which commit.
# Interrupted, it resumes where it stopped when run again with the same OUT (each member from its
# last checkpoint). The build is $URABENCH_BUILD (default build/release); the data root is
# $URABENCH_DATA (default ../shared/datasets beside the checkout).
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { echo "usage: scripts/train-models.sh OUT [--threads N] [--epochs N]" >&2; exit 2; }
[[ $# -ge 1 ]] || usage
out=$1
shift
threads=$(nproc)
epochs=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --threads) threads=${2:?}; shift 2 ;;
    --epochs) epochs=(--epochs "${2:?}"); shift 2 ;;
    *) usage ;;
  esac
done
cli=${URABENCH_BUILD:-build/release}/harness/urabench
[[ -x $cli ]] || { echo "train-models: $cli not built (cmake --preset release && cmake --build --preset release)" >&2; exit 2; }
data=${URABENCH_DATA:-$(cd .. && pwd)/shared/datasets}
[[ -d $data/mrd/png/train ]] || { echo "train-models: no MRD training data under $data" >&2; exit 2; }
mkdir -p "$out"
{
  echo "# $(date -u +%FT%TZ) on $(hostname), $(nproc) cores, commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "scripts/train-models.sh $out --threads $threads ${epochs[*]}"
} >>"$out/command.txt"

start=$(date +%s)
stage() { echo "== [$(( ($(date +%s) - start) / 60 )) min] $*"; }
# The members: a plain U-Net and DeepLabV3+ on the plain encoder (no ResNet: from random weights on a
# CPU, a ResNet-18 DeepLabV3+ stalls near 34 % test IoU where the plain one reaches 45 %;
# docs/segmentation.md, "DeepLabV3+ on a plain encoder").
members=("unet plain" "deeplabv3plus plain")
for i in "${!members[@]}"; do
  read -r arch encoder <<<"${members[$i]}"
  resume=()
  [[ -f $out/$arch/checkpoint.pt ]] && resume=(--resume)
  stage "member $((i + 1))/${#members[@]}: $arch ($encoder)${resume:+, resuming}"
  "$cli" segment train --dataset mrd --split train --data "$data" --arch "$arch" --encoder "$encoder" \
    --profile cpu --out "$out/$arch" --threads "$threads" --device cpu "${epochs[@]}" "${resume[@]}"
done

stage "predicting the MRD test split with both members and their max ensemble (test-time flips and transposes)"
"$cli" segment predict --model "$out/unet/model.pt" --model "$out/deeplabv3plus/model.pt" \
  --images "$data/mrd/png/test" --out "$out/pred" --device cpu --flips --transposes
stage "scoring (Table I)"
"$cli" segment eval --pred "$out/pred" --dataset mrd --split test --data "$data" --out "$out/eval"

{
  echo "member,epoch,loss,val_dice_loss,val_iou,seconds,learning_rate"
  for arch in unet deeplabv3plus; do tail -n +2 "$out/$arch/metrics.csv" | sed "s/^/$arch,/"; done
} >"$out/learning_curve.csv"
stage "done: $out/eval/table_segmentation.md, $out/learning_curve.csv"
