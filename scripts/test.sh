#!/usr/bin/env bash
# Sets everything up (Debian packages, build) and runs the default test suite:
# unit, command-line, ParaView, validation, stability (short form), fuzz (short form) and MPI
# tests (about 20 minutes on 2 cores in the last runs, the builds included). The long forms of
# the validation (label validation_long) and stability (label stability_long), the PySPH
# side-by-side check (label benchmark) and the long forms of the round-trip (label scenes_long),
# kill -9 (label kill_long) and fuzzer (label fuzz_long, tests/fuzz/README.md) tests are left
# out: ctest -L validation_long, ctest -L kill_long, ctest -L fuzz_long. The label
# validation_open (checks that do not pass yet) is left out too; it holds none today.
# The MPI build (build-mpi, scripts/setup_mpi.sh) is built too, and the tests labelled mpi
# compare its runs on 1 to 4 ranks with the serial build's.
# Usage: scripts/test.sh [extra ctest arguments]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
"$here/scripts/setup_mpi.sh"
cmake -S "$here" -B "$here/build" -DRHEO_MPI_RHEO="$here/build-mpi/rheo" >/dev/null
ctest --test-dir "$here/build" --output-on-failure -j1 -LE 'validation_open|validation_long|stability_long|benchmark|scenes_long|kill_long|fuzz_long' "$@"
