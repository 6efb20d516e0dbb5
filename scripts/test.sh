#!/usr/bin/env bash
# Installs dependencies, builds the `ci` preset (Release, -Werror) and runs the whole test suite.
# With URABENCH_ASAN=1 (the default under CI) it also runs the suite under the `asan` preset.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
cmake --preset ci
cmake --build --preset ci -j "$jobs"
ctest --preset ci -j "$jobs"
if [ "${URABENCH_ASAN:-${CI:-0}}" != "0" ] && [ "${URABENCH_ASAN:-1}" != "0" ]; then
  cmake --preset asan
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -j "$jobs"
fi
