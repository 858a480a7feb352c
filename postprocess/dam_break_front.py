#!/usr/bin/env python3
"""Dam-break surge front against the numerical references and the experiment.

Reads a run folder's particles.pvd (configs/dam_break_water.yaml, Koshizuka & Oka 1996 geometry)
and prints Z = x_front / L against T = t sqrt(2 g / L), the mean of the two numerical solutions of
tests/validation/data/dam_break_front.csv at the same T (the reference: Koshizuka & Oka's MPS
computation and an SPH solution after Violeau 2012) and the relative error against it, and the
experiment (which lags every numerical solution by 10-19 %: gate removal, bed friction, 3D
effects). The front is postprocess/dam_break_reference.py's (the leading particle, droplets
skipped, plus half a spacing). With --plot FILE, draws the run, the two numerical solutions and
the experiment, the band between the experiment and the reference shaded.

usage: dam_break_front.py OUTDIR [--L 0.146] [--g 9.81] [--x0 0] [--spacing 0.00365]
                          [--tmin 0.5] [--tmax 2.7] [--plot FILE]
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dam_break_reference as ref  # noqa: E402


def frames(outdir):
    root = ET.parse(os.path.join(outdir, "particles.pvd")).getroot()
    for ds in root.iter("DataSet"):
        yield float(ds.get("timestep")), os.path.join(outdir, ds.get("file"))


def fluid_x(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    x = vtk_to_numpy(grid.GetPoints().GetData())
    phase = vtk_to_numpy(grid.GetPointData().GetArray("phase"))
    return x[phase == 0, 0]


def compare(outdir, L, g, x0, tmax, spacing):
    rows = []
    for t, path in frames(outdir):
        T = t * np.sqrt(2.0 * g / L)
        if T > tmax + 1e-9:
            break
        Z = (ref.front(fluid_x(path), spacing) - x0) / L
        Zref = float(ref.numerical(T))
        rows.append((T, Z, Zref, Z / Zref - 1.0, float(ref.experiment(T))))
    return np.array(rows)


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    s = ref.series()
    T = np.linspace(0.0, 2.9, 300)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.fill_between(T, ref.experiment(T), ref.numerical(T), color="0.85",
                    label="experiment lags: gate removal, bed friction, 3D")
    ax.plot(*s["ko_exp"], "ks", ms=4, label="Koshizuka & Oka experiment")
    ax.plot(*s["ko_mps"], "b^-", ms=4, lw=0.8, label="Koshizuka & Oka MPS")
    ax.plot(*s["violeau"], "gv-", ms=3, lw=0.8, label="SPH after Violeau (2012)")
    ax.plot(rows[:, 0], rows[:, 1], "r-", lw=2, label="this run")
    ax.set_xlabel("T = t sqrt(2g/L)")
    ax.set_ylabel("Z = x_front / L")
    ax.set_xlim(0, 2.9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    ap.add_argument("--L", type=float, default=0.146)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--x0", type=float, default=0.0)
    ap.add_argument("--spacing", type=float, default=0.00365)
    ap.add_argument("--tmin", type=float, default=0.5)
    ap.add_argument("--tmax", type=float, default=2.7)
    ap.add_argument("--plot", help="write the figure here")
    args = ap.parse_args()
    rows = compare(args.outdir, args.L, args.g, args.x0, args.tmax, args.spacing)
    print("T,Z,Z_numerical_mean,relative_error,Z_experiment")
    for r in rows:
        print(",".join(f"{v:.4f}" for v in r))
    sel = rows[rows[:, 0] >= args.tmin - 1e-9] if len(rows) else rows
    worst = np.max(np.abs(sel[:, 3])) if len(sel) else float("nan")
    print(f"max |relative error| against the numerical references for T in [{args.tmin}, {args.tmax}]: {worst:.4f}",
          file=sys.stderr)
    if args.plot:
        plot(rows, args.plot)


if __name__ == "__main__":
    main()
