#!/usr/bin/env bash
# Installs maic's build dependencies (Debian 12 packages only), builds it in ./build and makes
# the Python module importable by Debian's python3 (`import maic`, docs/python.md).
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
  pybind11-dev python3-dev  # the Python module maic (python/, docs/python.md)
  liblammps-dev  # dem.lammps, the device on LAMMPS's library under MPI (plugins/dem_lammps)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BUILD_DIR=${BUILD_DIR:-build}
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD_DIR" --parallel "$(nproc)"
echo "setup: built $BUILD_DIR/maic"

# Debian's python3 imports maic from the build tree through a .pth file in its site folder (as
# an editable install does): a rebuild takes effect at once, nothing is copied. Another Python
# 3.11 sets PYTHONPATH=$BUILD_DIR/python instead (docs/python.md).
PYTHON_DIR="$(cd "$BUILD_DIR" && pwd)/python"
if [ -f "$PYTHON_DIR/maic/__init__.py" ]; then
  SITE=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
  $SUDO mkdir -p "$SITE"
  echo "$PYTHON_DIR" | $SUDO tee "$SITE/maic.pth" >/dev/null
  /usr/bin/python3 -c 'import maic' && echo "setup: /usr/bin/python3 imports maic from $PYTHON_DIR"
fi
