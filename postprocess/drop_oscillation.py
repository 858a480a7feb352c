#!/usr/bin/python3
"""The n = 2 shape mode of a drop run (configs/drop_oscillation.yaml): the quadrupole moment
Q(t) = sum (dx^2 - dy^2) / sum (dx^2 + dy^2) about the centre of mass from every frame, its
period from the zero crossings, and the theory omega^2 = 6 sigma / (rho R^3) (2D), R the
radius of the drop's volume (sum m / rho) at the first frame.

    /usr/bin/python3 postprocess/drop_oscillation.py OUTDIR [--sigma 1 --rho 1 --mass 1] -o FILE.png
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import melt_front  # noqa: E402  (read_pvd, read_frame, fail)

import numpy as np  # noqa: E402


def quadrupole(outdir, mass):
    """(times, Q, R) over the frames of OUTDIR; every particle of mass `mass`."""
    t, q, radius = [], [], None
    for time, path in melt_front.read_pvd(outdir):
        f = melt_front.read_frame(path)
        fluid = f["phase"] == 0
        x = f["points"][fluid, :2]
        d = x - x.mean(axis=0)
        if radius is None:
            if "density" not in f:
                melt_front.fail("%s has no density field (the volume needs it)" % path)
            radius = math.sqrt(mass * np.sum(1.0 / f["density"][fluid]) / math.pi)
        t.append(time)
        q.append(np.sum(d[:, 0] ** 2 - d[:, 1] ** 2) / np.sum(d ** 2))
    return np.array(t), np.array(q), radius


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--sigma", type=float, default=1.0)
    ap.add_argument("--rho", type=float, default=1.0)
    ap.add_argument("--mass", type=float, default=1.0, help="mass of each particle (the scene's: 1)")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    t, q, R = quadrupole(a.outdir, a.mass)
    omega = math.sqrt(6.0 * a.sigma / (a.rho * R ** 3))
    k = np.nonzero((q[:-1] * q[1:] < 0) & (t[:-1] > 0))[0]
    zeros = t[k] + (t[k + 1] - t[k]) * q[k] / (q[k] - q[k + 1])
    period = float(np.mean(zeros[2:] - zeros[:-2])) if len(zeros) >= 3 else float("nan")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.0, 3.4))
    ax.plot(t, q, "o-", ms=3, label="Q(t), the run")
    amp = np.max(np.abs(q))
    tt = np.linspace(t[0], t[-1], 400)
    ax.plot(tt, amp * np.sin(omega * tt), "k--", lw=0.8, label="sin(omega t), omega^2 = 6 sigma / (rho R^3)")
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_xlabel("time")
    ax.set_ylabel("quadrupole moment Q")
    ax.set_title("n = 2 drop, R = %.2f: period %.1f, theory %.1f (%+.2f %%)" % (
        R, period, 2 * math.pi / omega, 100 * (period * omega / (2 * math.pi) - 1)), fontsize=10)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print("period %.2f against %.2f (%+.2f %%); wrote %s" % (period, 2 * math.pi / omega,
                                                            100 * (period * omega / (2 * math.pi) - 1), a.output))


if __name__ == "__main__":
    main()
