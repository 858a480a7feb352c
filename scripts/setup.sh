#!/usr/bin/env bash
# Installs the Debian packages the project needs (when missing) and builds it.
# Usage: scripts/setup.sh [build-dir]   (default: build); --packages-only installs and stops.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"

packages=(build-essential cmake pkg-config libeigen3-dev libhdf5-dev libvtk9-dev libyaml-cpp-dev
          libcli11-dev libfmt-dev libgtest-dev libbenchmark-dev
          python3-numpy python3-matplotlib python3-h5py python3-vtk9 python3-yaml xvfb xauth parallel
          openmpi-bin libopenmpi-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y --no-install-recommends "${missing[@]}"
fi

[ "$build" = --packages-only ] && exit 0
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
