#!/usr/bin/env bash
# Sets everything up (Debian packages incl. PySPH for the side-by-side runs, build) and runs the
# performance benchmark, which writes docs/performance.md (about 35 minutes on 2 cores).
# Usage: scripts/benchmark.sh [postprocess/benchmark.py arguments, e.g. --quick or --only scale]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
"$here/scripts/setup_mpi.sh"  # the MPI build, for the ranks section
if ! dpkg-query -W -f='${Status}' python3-pysph 2>/dev/null | grep -q "install ok installed"; then
  echo "benchmark: installing python3-pysph"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y --no-install-recommends python3-pysph
fi
exec /usr/bin/python3 "$here/postprocess/benchmark.py" "$@"
