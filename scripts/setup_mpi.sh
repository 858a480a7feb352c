#!/usr/bin/env bash
# Installs what the MPI build needs (Open MPI, when missing) and builds rheo for several ranks.
# Usage: scripts/setup_mpi.sh [build-dir]   (default: build-mpi); then
#   mpirun -np 4 build-mpi/rheo run configs/dam_break.yaml -o runs/dam_break
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build-mpi}"
"$here/scripts/setup.sh" --packages-only
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRHEO_WITH_MPI=ON -DBUILD_TESTING=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target rheo
