#!/usr/bin/env bash
# The main job: installs dependencies, builds the release preset, and runs the paper's experiments
# (experiments/paper.toml: Table II and Table III) on the synthetic scenes and, when ../shared/datasets
# (or $URABENCH_DATA) exists, on MRD, DeepGlobe and the off-road set. Prints the tables.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
exec build/release/harness/urabench run --config "${1:-experiments/paper.toml}" --out "${2:-runs/paper}" --overwrite
