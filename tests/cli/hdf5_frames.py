"""The HDF5 frames (output.formats: [vtu, hdf5]) read with h5py hold the same particles as the
.vtu frames read with VTK: positions, every array, the time. Exit 77 when h5py or vtk is missing.
Usage: hdf5_frames.py RHEO CONFIGS WORKDIR"""
import os
import shutil
import subprocess
import sys

try:
    import h5py
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError as e:
    print("skipped: this Python lacks %s" % e.name)
    sys.exit(77)

rheo, configs, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
subprocess.run([rheo, "run", os.path.join(configs, "ice_drop.yaml"), "-o", work, "-q", "--threads", "1",
                "--set", "time.steps=200", "--set", "output.every_steps=100",
                "--set", "output.formats=[vtu, hdf5]"], check=True)
frames = sorted(f for f in os.listdir(os.path.join(work, "frames")) if f.startswith("particles_") and f.endswith(".h5"))
assert len(frames) == 3, frames
for name in frames:
    h5 = h5py.File(os.path.join(work, "frames", name), "r")
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(work, "frames", name.replace(".h5", ".vtu")))
    reader.Update()
    grid = reader.GetOutput()
    pos = vtk_to_numpy(grid.GetPoints().GetData())
    assert np.array_equal(h5["position"][...], pos), name
    pd = grid.GetPointData()
    names = sorted(pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays()))
    assert sorted(k for k in h5.keys() if k != "position") == names, (list(h5.keys()), names)
    for a in names:
        ref = vtk_to_numpy(pd.GetArray(a))
        assert np.array_equal(h5[a][...].reshape(ref.shape), ref), (name, a)
    t_vtu = vtk_to_numpy(grid.GetFieldData().GetArray("TimeValue"))[0]
    assert h5.attrs["time"] == t_vtu, (h5.attrs["time"], t_vtu)
    print("%s: %d particles, %d arrays equal to the .vtu frame, t = %g" % (name, len(pos), len(names), t_vtu))
xmf = open(os.path.join(work, "particles.xmf")).read()
assert xmf.count("<Grid Name=\"frame_") == 3 and "CollectionType=\"Temporal\"" in xmf
print("PASS")
