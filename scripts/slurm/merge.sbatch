#!/usr/bin/env bash
# The merge of a sharded run, submitted by submit.sh with --dependency=afterok on the array job, so it
# starts only when every shard succeeded. Reads URABENCH_BIN, URABENCH_OUT, URABENCH_SHARDS (and
# URABENCH_DATA) like shard.sbatch; writes URABENCH_OUT/merged/ (records, manifest, tables).
# The shard folders that exist are passed; `urabench merge` refuses when cases are missing and
# names the shard that owns each.
#SBATCH --job-name=urabench-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

: "${URABENCH_BIN:?set by submit.sh}" "${URABENCH_OUT:?set by submit.sh}" "${URABENCH_SHARDS:?set by submit.sh}"
parts=()
for ((i = 0; i < URABENCH_SHARDS; i++)); do
  [ -d "$URABENCH_OUT/shards/$i" ] && parts+=("$URABENCH_OUT/shards/$i")
done
if [ ${#parts[@]} -eq 0 ]; then
  echo "merge.sbatch: no shard folder under $URABENCH_OUT/shards" >&2
  exit 2
fi
args=(merge "${parts[@]}" --out "$URABENCH_OUT/merged")
[ -n "${URABENCH_DATA:-}" ] && args+=(--data "$URABENCH_DATA")
exec "$URABENCH_BIN" "${args[@]}"
