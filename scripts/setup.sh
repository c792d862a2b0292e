#!/usr/bin/env bash
# Installs maic's build dependencies (Debian 12 packages only) and builds it in ./build.
# Idempotent: packages already present are not reinstalled; the build is incremental.
# Usage: scripts/setup.sh            (as root, or with sudo available)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libyaml-cpp-dev libhdf5-dev hdf5-tools libboost-graph-dev
  libgtest-dev googletest libbenchmark-dev libcli11-dev libfmt-dev libspdlog-dev libxxhash-dev
  libopenmpi-dev openmpi-bin  # mpirun -np N maic run (issue 7) and its tests
  python3 python3-numpy python3-matplotlib python3-h5py chromium  # maic report and its render test
  graphviz  # dot: maic graph FILE | dot -Tpng > dag.png
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BUILD_DIR=${BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD_DIR" --parallel "$(nproc)"
echo "setup: built $BUILD_DIR/maic"
