#!/usr/bin/env bash
# Installs urabench's build and test dependencies from Debian 12 packages.
# Idempotent: packages already present are not touched and no network is used then.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libopencv-dev libeigen3-dev libtbb-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libjpeg-dev libpng-dev libtomlplusplus-dev libgtest-dev libgmock-dev libbenchmark-dev libbenchmark-tools
  time  # /usr/bin/time: max RSS in scripts/startup-bench.sh
)
# Optional extras, on by default: LibTorch for segmentation, OMPL for the RRT* baseline.
if [ "${URABENCH_WITH_TORCH:-ON}" != "OFF" ]; then packages+=(libtorch-dev); fi
if [ "${URABENCH_WITH_OMPL:-ON}" != "OFF" ]; then packages+=(libompl-dev libboost-serialization-dev); fi
# Off by default: a one-node Slurm cluster for scripts/slurm/test-local-cluster.sh (CI turns it on).
if [ "${URABENCH_WITH_SLURM:-OFF}" = "ON" ]; then packages+=(slurm-wlm munge); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
