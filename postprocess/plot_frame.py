#!/usr/bin/env python3
"""One frame of one or more runs side by side: fluid particles coloured by a field (default
temperature), solid particles in grey, walls (fixed solids) in light grey, and the velocity as
arrows on a coarse grid of the fluid particles. A 3D run is shown as a slice: the particles
within half a spacing of z = Z (--slice-z), seen along z.

  /usr/bin/python3 postprocess/plot_frame.py OUTDIR [OUTDIR ...] [--time T] [--field NAME]
        [--titles "a|b"] [--vmin X --vmax Y] [--arrows N] [--slice-z Z] -o FILE.png

Reads OUTDIR/particles.pvd and the frame nearest to --time (default the last; "T1|T2" gives each
run its own, and the same OUTDIR twice shows two moments of one run)."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import melt_front  # noqa: E402  (read_pvd, read_frame)


def fail(msg):
    print("plot_frame.py: " + msg, file=sys.stderr)
    sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("outdirs", nargs="+")
    ap.add_argument("--time", help="frame nearest to this time (default: the last); one per run, separated by |, "
                                   "or one for all")
    ap.add_argument("--field", default="temperature")
    ap.add_argument("--titles", help="panel titles separated by |")
    ap.add_argument("--vmin", type=float)
    ap.add_argument("--vmax", type=float)
    ap.add_argument("--arrows", type=int, default=24, help="arrows across each panel (0: none)")
    ap.add_argument("--slice-z", type=float, help="3D runs: show the particles within half a spacing of z = Z")
    ap.add_argument("--window", type=float, nargs=4, metavar=("X0", "X1", "Y0", "Y1"),
                    help="show only the particles in this rectangle")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    titles = a.titles.split("|") if a.titles else [os.path.basename(d.rstrip("/")) for d in a.outdirs]
    try:
        times = [None if a.time is None else float(v) for v in (a.time or "").split("|")] if a.time else [None]
    except ValueError:
        fail("--time expects numbers separated by |, got %r" % a.time)
    if len(times) == 1:
        times = times * len(a.outdirs)
    if len(times) != len(a.outdirs):
        fail("--time gives %d times for %d runs" % (len(times), len(a.outdirs)))
    if len(titles) != len(a.outdirs):
        fail("--titles gives %d titles for %d runs" % (len(titles), len(a.outdirs)))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(a.outdirs), figsize=(4.6 * len(a.outdirs), 4.4), squeeze=False)
    for ax, outdir, title, when in zip(axes[0], a.outdirs, titles, times):
        frames = melt_front.read_pvd(outdir)
        t, path = frames[-1] if when is None else min(frames, key=lambda f: abs(f[0] - when))
        f = melt_front.read_frame(path)
        if a.field not in f:
            fail("%s has no field %s (it has: %s)" % (path, a.field, ", ".join(k for k in f if k != "points")))
        if a.slice_z is not None:
            pts = f["points"]
            spacing_3d = (np.prod(np.ptp(pts, axis=0)) / len(pts)) ** (1.0 / 3.0)  # the mean spacing
            keep = np.abs(pts[:, 2] - a.slice_z) < 0.5 * spacing_3d
            if not keep.any():
                fail("no particle within half a spacing of z = %g in %s" % (a.slice_z, path))
            f = {k: v[keep] for k, v in f.items()}
        if a.window is not None:
            x0, x1, y0, y1 = a.window
            pts = f["points"]
            keep = (pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
            if not keep.any():
                fail("no particle in the window %s in %s" % (a.window, path))
            f = {k: v[keep] for k, v in f.items()}
        x, phase = f["points"], f["phase"]
        wall = np.zeros(len(x), bool)
        if "material" in f:  # a material none of whose particles is fluid at the first frame: walls
            first = melt_front.read_frame(frames[0][1])
            fluid_mats = set(first["material"][first["phase"] == 0]) | set(f["material"][phase == 0])
            wall = ~np.isin(f["material"], list(fluid_mats)) & (phase == 1)
        fluid = phase == 0
        extent = max(np.ptp(x[:, 0]), np.ptp(x[:, 1]), 1e-300)
        spacing = np.sqrt(np.ptp(x[:, 0]) * np.ptp(x[:, 1]) / max(len(x), 1))
        size = (260.0 * spacing / extent) ** 2  # a marker about one spacing wide, in points^2
        ax.scatter(x[wall, 0], x[wall, 1], s=size, c="0.85", marker="s", linewidths=0)
        ax.scatter(x[~wall & ~fluid, 0], x[~wall & ~fluid, 1], s=size, c="0.45", marker="s", linewidths=0)
        sc = ax.scatter(x[fluid, 0], x[fluid, 1], s=size, c=f[a.field][fluid], cmap="coolwarm",
                        vmin=a.vmin, vmax=a.vmax, marker="s", linewidths=0)
        if a.arrows > 0 and fluid.any() and "velocity" in f:
            lo, hi = x[fluid, :2].min(0), x[fluid, :2].max(0)
            step = (hi[0] - lo[0]) / a.arrows
            cell = np.floor((x[fluid, :2] - lo) / step).astype(int)
            keys, first_of = np.unique(cell[:, 0] * 100000 + cell[:, 1], return_index=True)
            pick = np.flatnonzero(fluid)[first_of]
            ax.quiver(x[pick, 0], x[pick, 1], f["velocity"][pick, 0], f["velocity"][pick, 1], color="k",
                      width=0.003)
        ax.set_aspect("equal")
        if a.window is not None:
            ax.set_xlim(a.window[0], a.window[1])
            ax.set_ylim(a.window[2], a.window[3])
        ax.set_title("%s, t = %.3g" % (title, t), fontsize=10)
        ax.set_xticks([])
        ax.set_yticks([])
        fig.colorbar(sc, ax=ax, shrink=0.8, label=a.field)
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print("wrote " + a.output)


if __name__ == "__main__":
    main()
