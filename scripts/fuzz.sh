#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, address + undefined sanitizers) and runs
# each for ${URABENCH_FUZZ_SECONDS:-60} s from its seed corpus in fuzz/corpus/<target>/. Fails on
# the first crash, leak, timeout or out-of-memory (the input is kept under build/fuzz/artifacts/)
# and prints the executions of each target and in total. Optional arguments: target names.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${URABENCH_FUZZ_SECONDS:-60}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(npy problems_csv config map_loader movingai_map movingai_scen png)

if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz: installing clang and libFuzzer" >&2
  apt-get install -y clang libclang-rt-14-dev >/dev/null
fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)" --target "${targets[@]/%/_fuzzer}"

build=build/fuzz
mkdir -p "$build/artifacts"
# Scratch folder for the inputs the targets write to files (tmpfs when there is one).
URABENCH_FUZZ_TMP=$(mktemp -d /dev/shm/urabench-fuzz.XXXXXX 2>/dev/null || mktemp -d)
export URABENCH_FUZZ_TMP
trap 'rm -rf "$URABENCH_FUZZ_TMP"' EXIT
total=0
for t in "${targets[@]}"; do
  # New inputs go to a scratch corpus; the committed seeds stay as they are.
  work="$build/corpus/$t"
  mkdir -p "$work"
  log="$build/$t.log"
  status=0
  "$build/fuzz/${t}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" "$work" "fuzz/corpus/$t" >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  runs=${runs:-0}
  total=$((total + runs))
  if [ "$status" -ne 0 ]; then
    tail -40 "$log" >&2
    echo "fuzz: $t FAILED (exit $status) after $runs executions; log $log, input under $build/artifacts/" >&2
    exit 1
  fi
  echo "fuzz: $t ok, $runs executions in ${seconds} s"
done
echo "fuzz: all ${#targets[@]} target(s) ok, $total executions in total"
