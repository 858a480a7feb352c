#!/usr/bin/env python3
"""Gallium melting (configs/gallium_melting.yaml) against Gau & Viskanta's experiment and Blais &
Ilinca's 2D simulation (tests/validation/data/gallium_melting.csv, with its sources).

Reads a run folder: `scene.resolved.yaml` (the melting material, the gallium body's box and
lattice spacing, the hot wall's temperature), `thermo.csv` (liquid_mass, mass) and the frames of
`particles.pvd`. Time is tau = Ste Fo, Ste = c_v (T_hot - T_m) / L, Fo = alpha t / W^2 with W the
width of the gallium body. Writes OUTDIR/gallium.csv (tau, melted fraction, fronts at the top,
centre and bottom rows, each the row's molten length over W) and
OUTDIR/gallium.png, and prints the melted fraction against Blais & Ilinca at their points.

  /usr/bin/python3 postprocess/gallium.py out/gallium [--data FILE] [-o FILE.png]
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import melt_front  # noqa: E402  (read_pvd, read_frame, read_scene)

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.path.join(HERE, "..", "tests", "validation", "data", "gallium_melting.csv")


def fail(msg):
    print("gallium.py: " + msg, file=sys.stderr)
    sys.exit(2)


def reference(path):
    """{series: (tau array, value array)} from the data file."""
    series = {}
    try:
        with open(path) as f:
            for row in csv.reader(line for line in f if not line.startswith("#")):
                if len(row) != 3 or row[0] == "series":
                    continue
                series.setdefault(row[0], ([], []))
                series[row[0]][0].append(float(row[1]))
                series[row[0]][1].append(float(row[2]))
    except OSError as e:
        fail("cannot read %s: %s" % (path, e))
    return {k: (np.array(t), np.array(v)) for k, (t, v) in series.items()}


def geometry(scene):
    """(material index, its properties, x0, W, y0, H, dx, Ste, alpha) from the resolved scene."""
    materials = list((scene.get("materials") or {}).items())
    bodies = scene.get("bodies") or []
    melting = [b for b in bodies if b.get("motion") in ("anchored", "free") and
               float(materials[[m for m, _ in materials].index(b["material"])][1].get("latent_heat", 0)) > 0]
    if len(melting) != 1:
        fail("expected one melting body (free or anchored, latent_heat > 0); found %d" % len(melting))
    body = melting[0]
    k = [m for m, _ in materials].index(body["material"])
    props = materials[k][1]
    shape = body["shape"]
    if shape.get("type") != "box":
        fail("the melting body must be a box")
    lo, hi = shape["lo"], shape["hi"]
    held = [float(b["temperature"]) for b in bodies if b.get("hold_temperature")]
    if not held:
        fail("no held (hot) wall in the scene")
    c, kappa, rho = float(props.get("specific_heat", 1)), float(props.get("conductivity", 0)), float(props["density"])
    ste = c * (max(held) - float(props["melt_temperature"])) / float(props["latent_heat"])
    alpha = kappa / (rho * c)
    return (k, props, lo[0], hi[0] - lo[0], lo[1], hi[1] - lo[1], float(body["lattice"]["spacing"]), ste, alpha)


def row_length(x, phi, solid, y, dx, W):
    """The molten length of the lattice rows within dx/2 of height y (averaged): W less the
    unmolten part sum((1 - phi) dx) of the row's solid particles, which are anchored on their
    lattice sites (the melt's particles leave their rows)."""
    lengths = []
    for r in (0, 1):
        yr = (np.floor(y / dx - 0.5) + r + 0.5) * dx
        if abs(yr - y) <= 0.5 * dx + 1e-9:
            row = solid & (np.abs(x[:, 1] - yr) < 0.5 * dx)
            lengths.append(W - (1.0 - phi[row]).sum() * dx)
    return float(np.mean(lengths))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--data", default=DEFAULT_DATA, help="reference CSV (default: %(default)s)")
    ap.add_argument("-o", "--output", help="PNG to write (default OUTDIR/gallium.png)")
    a = ap.parse_args()
    ref = reference(a.data)
    for s in ("front_top", "front_center", "front_bottom", "melt_fraction_exp", "melt_fraction_blais_ilinca_2018"):
        if s not in ref:
            fail("%s has no series %s" % (a.data, s))
    scene = melt_front.read_scene(a.outdir)
    k, props, x0, W, y0, H, dx, ste, alpha = geometry(scene)
    tau_of = lambda t: ste * alpha * np.asarray(t) / W**2  # noqa: E731

    rows = []
    for t, path in melt_front.read_pvd(a.outdir):
        f = melt_front.read_frame(path)
        if any(name not in f for name in ("liquid_fraction", "material", "phase")):
            fail("%s lacks liquid_fraction, material or phase (output.fields)" % path)
        mine = f["material"] == k
        x, phi = f["points"][mine] - np.array([x0, y0, 0.0]), f["liquid_fraction"][mine].astype(float)
        solid = f["phase"][mine] == 1
        rows.append((float(tau_of(t)), float(phi.mean())) +
                    tuple(row_length(x, phi, solid, y, dx, W) / W for y in (H - 0.5 * dx, 0.5 * H, 0.5 * dx)))
    with open(os.path.join(a.outdir, "gallium.csv"), "w") as out:
        out.write("tau,melted_fraction,front_top,front_centre,front_bottom\n")
        for r in rows:
            out.write(",".join("%.6g" % v for v in r) + "\n")

    # The melted fraction at every step from thermo.csv: liquid_mass over the body's mass (every
    # particle of the body has the same mass, the first frame's count of them gives it).
    try:
        with open(os.path.join(a.outdir, "thermo.csv")) as f:
            th = list(csv.DictReader(f))
    except OSError as e:
        fail("cannot read thermo.csv: %s" % e)
    if not th or "liquid_mass" not in th[0]:
        fail("thermo.csv has no liquid_mass column (effect phase_change)")
    first = melt_front.read_frame(melt_front.read_pvd(a.outdir)[0][1])
    share = float(np.mean(first["material"] == k))
    t = np.array([float(r["time"]) for r in th])
    melted = np.array([float(r["liquid_mass"]) for r in th]) / (share * float(th[0]["mass"]))
    tau = tau_of(t)

    bt, bv = ref["melt_fraction_blais_ilinca_2018"]
    print("tau      melted   Blais & Ilinca   difference")
    for tb, vb in zip(bt, bv):
        if tb <= tau[-1]:
            m = float(np.interp(tb, tau, melted))
            print("%.4f   %.4f   %.4f           %+.1f %%" % (tb, m, vb, 100 * (m / vb - 1)))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    ax1.plot(tau, melted, "k-", label="rheo")
    ax1.plot(bt, bv, "b--", label="Blais & Ilinca 2018 (2D)")
    et, ev = ref["melt_fraction_exp"]
    ax1.plot(et, ev, "ro", label="Gau & Viskanta 1986 (experiment)")
    ax1.set_xlabel("tau = Ste Fo")
    ax1.set_ylabel("melted fraction")
    ax1.set_xlim(0, max(0.1, tau[-1]))
    ax1.legend(loc="upper left", fontsize=8)
    arr = np.array(rows)
    for col, name, colour in ((2, "top", "C3"), (3, "center", "C2"), (4, "bottom", "C0")):
        ax2.plot(arr[:, 0], arr[:, col], "-", color=colour, label="rheo, " + name)
        rt, rv = ref["front_" + name]
        ax2.plot(rt, rv, "o", color=colour, mfc="none", label="experiment, " + name)
    ax2.set_xlabel("tau = Ste Fo")
    ax2.set_ylabel("melt front / W")
    ax2.set_xlim(0, max(0.1, tau[-1]))
    ax2.legend(loc="upper left", fontsize=7, ncol=2)
    fig.suptitle("Gallium melting, Ra = 6e5, Ste = 0.039, Pr = 0.0216 (%d particles across)" % round(W / dx))
    fig.tight_layout()
    png = a.output or os.path.join(a.outdir, "gallium.png")
    fig.savefig(png, dpi=110)
    print("wrote %s and %s" % (png, os.path.join(a.outdir, "gallium.csv")))


if __name__ == "__main__":
    main()
