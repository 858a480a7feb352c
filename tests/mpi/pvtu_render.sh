#!/usr/bin/env bash
# A run on 3 ranks with output.vtu_pieces: per_rank writes one piece per rank and a .pvtu per
# frame: read back, the pieces hold the serial build's frame (rows in another order), and
# ParaView's pvbatch renders the run from particles.pvd as a user would (PNGs not blank). Exit
# 77 (skipped) only when ParaView cannot be unpacked on this machine.
# Usage: pvtu_render.sh SERIAL_RHEO MPI_RHEO SOURCE_DIR WORKDIR
set -uo pipefail
serial="$1"; mpi="$2"; src="$3"; work="$4"
source "$src/tests/cli/common.sh"
export OMP_WAIT_POLICY=PASSIVE
rm -rf "$work"; mkdir -p "$work"; cd "$work"
opts=(--set time.steps=300 --set output.every_steps=150 -q --threads 1)
"$serial" run "$src/configs/dam_break.yaml" -o serial "${opts[@]}" || fail "serial run"
timeout 600 mpirun --oversubscribe --allow-run-as-root --bind-to none -np 3 "$mpi" run "$src/configs/dam_break.yaml" \
  -o pieces "${opts[@]}" --set output.vtu_pieces=per_rank || fail "3 ranks with vtu_pieces: per_rank"
[ "$(ls pieces/frames/particles_000002.p*.vtu | wc -l)" = 3 ] || fail "expected 3 pieces: $(ls pieces/frames)"
grep -q 'file="frames/particles_000002.pvtu"' pieces/particles.pvd || fail "particles.pvd does not index the .pvtu"
/usr/bin/python3 - <<'PY' || fail "the pieces do not hold the serial frame"
import numpy as np, vtk
from vtk.util.numpy_support import vtk_to_numpy
def load(path, reader):
    r = reader(); r.SetFileName(path); r.Update(); g = r.GetOutput()
    d = {"points": vtk_to_numpy(g.GetPoints().GetData())}
    for k in range(g.GetPointData().GetNumberOfArrays()):
        d[g.GetPointData().GetArrayName(k)] = vtk_to_numpy(g.GetPointData().GetArray(k))
    return d
for k in range(3):
    a = load(f"serial/frames/particles_{k:06d}.vtu", vtk.vtkXMLUnstructuredGridReader)
    b = load(f"pieces/frames/particles_{k:06d}.pvtu", vtk.vtkXMLPUnstructuredGridReader)
    order = np.argsort(b["id"])
    assert sorted(a) == sorted(b), (sorted(a), sorted(b))
    for name in a:
        assert np.array_equal(a[name], b[name][order]), name
print("pieces: the serial frames, bit for bit")
PY
"$src/scripts/paraview.sh" setup || exit $?
"$src/scripts/paraview.sh" pvbatch "$src/postprocess/render_frames.py" "$work/pieces" --color-by pressure --out "$work/png" \
  || fail "pvbatch could not render the .pvtu run"
ls "$work"/png/*.png
/usr/bin/python3 "$src/postprocess/check_png.py" --min-fraction 0.05 "$work"/png/*.png
