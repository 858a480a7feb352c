#!/usr/bin/python3
"""End-to-end test of the postprocessing scripts (postprocess/*.py, not the ParaView one).

usage: test_postprocess.py RHEO SRC WORK

Runs configs/stefan.yaml (full, about 4 s) and a short configs/ice_drop.yaml with the rheo program
RHEO into WORK, then plot_thermo.py, melt_front.py and plot_sweep.py (on the fixture
tests/postprocess/sweep_summary.csv), and checks that the PNGs exist and are not blank and that
the numbers make sense: melt fractions in [0, 1] and equal to 1 - solid_fraction of thermo.csv,
the Stefan melt fraction increasing, the Stefan front within one spacing of the exact
2 lambda sqrt(alpha t) at the last frame (the liquid-volume thickness within half a spacing).
Exit 0 pass, 1 fail, 77 skipped (numpy, matplotlib, vtk or yaml missing from this python).
"""
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import time

SKIP = 77
missing = []
for mod in ("numpy", "matplotlib", "vtk", "yaml"):
    try:
        __import__(mod)
    except ImportError:
        missing.append(mod)
if missing:
    print("SKIP: %s lacks the Python modules %s (Debian: apt-get install python3-numpy "
          "python3-matplotlib python3-vtk9 python3-yaml)" % (sys.executable, ", ".join(missing)))
    sys.exit(SKIP)

failures = []


def check(cond, what):
    print("%s: %s" % ("ok  " if cond else "FAIL", what))
    if not cond:
        failures.append(what)
    return cond


def run(cmd, expect=0):
    t0 = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print("$ %s   (%.1f s, exit %d)" % (" ".join(cmd), time.time() - t0, p.returncode))
    if p.stdout.strip():
        print("  " + p.stdout.strip().replace("\n", "\n  "))
    if p.returncode != expect:
        print("FAIL: expected exit %d" % expect)
        failures.append(" ".join(cmd))
    return p


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(v):
    return float(v) if v not in (None, "") else float("nan")


PNGS = []  # checked for blankness together at the end (one check_png.py call)


def png_ok(paths):
    paths = list(paths)
    ok = all(os.path.isfile(p) for p in paths)
    check(ok, "PNG written: %s" % ", ".join(os.path.basename(p) for p in paths))
    PNGS.extend(p for p in paths if os.path.isfile(p))


def thermo_at(outdir, times, column):
    """thermo.csv's column at the given times (its rows are every few steps, frames on them)."""
    rows = read_csv(os.path.join(outdir, "thermo.csv"))
    out = []
    for t in times:
        best = min(rows, key=lambda r: abs(float(r["time"]) - t))
        out.append(float(best[column]) if abs(float(best["time"]) - t) < 1e-6 * max(1.0, t)
                   else float("nan"))
    return out


def main():
    global SRC
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    rheo, SRC, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
    pp = lambda name: [sys.executable, os.path.join(SRC, "postprocess", name)]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    stefan, melt = os.path.join(work, "stefan"), os.path.join(work, "melt")
    run([rheo, "run", os.path.join(SRC, "configs", "stefan.yaml"), "-o", stefan, "-q",
         "--threads", "1"])
    run([rheo, "run", os.path.join(SRC, "configs", "ice_drop.yaml"), "-o", melt, "-q", "--threads",
         "1", "--set", "time.steps=1000", "--set", "output.every_steps=250"])
    if failures:
        return 1

    # plot_thermo.py
    run(pp("plot_thermo.py") + [melt])
    png_ok([os.path.join(melt, "thermo.png")])
    out = os.path.join(work, "plots", "stefan_thermo.png")
    run(pp("plot_thermo.py") + [stefan, "--columns", "solid_fraction,liquid_mass", "-o", out])
    png_ok([out])
    p = run(pp("plot_thermo.py") + [stefan, "--columns", "no_such_column"], expect=2)
    check("no_such_column" in p.stdout, "unknown column named in the error")

    # melt_front.py on Stefan: exact front
    run(pp("melt_front.py") + [stefan, "--axis", "x", "--stefan-st", "0.1"])
    rows = read_csv(os.path.join(stefan, "melt_front.csv"))
    png_ok([os.path.join(stefan, "melt_front.png")])
    check(list(rows[0].keys()) == ["time", "melt_fraction", "front", "front_liquid", "exact"],
          "melt_front.csv columns: %s" % ",".join(rows[0].keys()))
    t = [num(r["time"]) for r in rows]
    mf = [num(r["melt_fraction"]) for r in rows]
    check(len(rows) >= 10, "%d frames" % len(rows))
    check(all(0.0 <= v <= 1.0 for v in mf), "Stefan melt fraction within [0, 1]")
    check(all(b >= a for a, b in zip(mf, mf[1:])) and mf[-1] > mf[0],
          "Stefan melt fraction increases (%.4f -> %.4f)" % (mf[0], mf[-1]))
    solid = thermo_at(stefan, t, "solid_fraction")
    err = max(abs(m - (1.0 - s)) for m, s in zip(mf, solid))
    check(err < 1e-9, "Stefan melt fraction = 1 - thermo solid_fraction (max diff %.2g)" % err)
    last = rows[-1]
    s_exact = 2.0 * 0.22002 * math.sqrt(float(last["time"]))  # alpha = 1, x0 = 0, spacing 1
    check(abs(num(last["exact"]) - s_exact) < 1e-3, "exact front %.4f (lambda solved from St)"
          % num(last["exact"]))
    e_front = num(last["front"]) - s_exact
    e_liquid = num(last["front_liquid"]) - s_exact
    check(abs(e_front) < 1.0, "Stefan isotherm front at t = %s: %.4f vs exact %.4f, error %+.3f "
          "spacings (< 1)" % (last["time"], num(last["front"]), s_exact, e_front))
    check(abs(e_liquid) < 0.5, "Stefan liquid-volume front: error %+.3f spacings (< 0.5)" % e_liquid)
    fronts = [num(r["front"]) for r in rows[1:]]
    check(all(math.isfinite(v) for v in fronts) and all(b >= a for a, b in zip(fronts, fronts[1:])),
          "Stefan front found in every frame after t = 0 and never recedes")

    # --method phase (the no-temperature fallback) and a custom prefix
    prefix = os.path.join(work, "plots", "stefan_phase")
    run(pp("melt_front.py") + [stefan, "--method", "phase", "--stefan-lambda", "0.22002",
                               "-o", prefix])
    rows = read_csv(prefix + ".csv")
    e_phase = num(rows[-1]["front"]) - s_exact
    check(abs(e_phase) < 1.0, "Stefan phase-boundary front: error %+.3f spacings (< 1)" % e_phase)
    png_ok([prefix + ".png"])

    # melt_front.py on the melt scene: the crust freezing up from the cold floor
    run(pp("melt_front.py") + [melt, "--axis", "y"])
    rows = read_csv(os.path.join(melt, "melt_front.csv"))
    png_ok([os.path.join(melt, "melt_front.png")])
    t = [num(r["time"]) for r in rows]
    mf = [num(r["melt_fraction"]) for r in rows]
    check(all(0.0 <= v <= 1.0 for v in mf), "melt: melt fraction within [0, 1]")
    solid = thermo_at(melt, t, "solid_fraction")
    err = max(abs(m - (1.0 - s)) for m, s in zip(mf, solid))
    check(err < 1e-9, "melt: melt fraction = 1 - thermo solid_fraction (max diff %.2g)" % err)
    front = num(rows[-1]["front"])
    check(1.0 < front < 10.0, "melt: crust front at t = %s is y = %.3f (above the floor, y = 1)"
          % (rows[-1]["time"], front))
    p = run(pp("melt_front.py") + [melt, "--material", "no_such_material"], expect=2)
    check("no_such_material" in p.stdout, "unknown material named in the error")

    # plot_sweep.py on the fixture
    sweep = os.path.join(work, "sweep")
    os.makedirs(sweep)
    shutil.copy(os.path.join(SRC, "tests", "postprocess", "sweep_summary.csv"),
                os.path.join(sweep, "summary.csv"))
    p = run(pp("plot_sweep.py") + [sweep])
    png_ok([os.path.join(sweep, "sweep_solid_fraction.png")])
    check("case_012" in p.stdout, "the failed case is reported")
    out = os.path.join(work, "plots", "sweep_liquid.png")
    run(pp("plot_sweep.py") + [sweep, "--x", "latent_heat", "--group", "conductivity", "--y",
                               "liquid_mass", "--logx", "-o", out])
    png_ok([out])
    out = os.path.join(work, "plots", "sweep_where.png")
    run(pp("plot_sweep.py") + [os.path.join(sweep, "summary.csv"), "--group", "none", "--where",
                               "materials.slab.latent_heat=10", "--y", "wall_seconds", "-o", out])
    png_ok([out])
    p = run(pp("plot_sweep.py") + [sweep, "--y", "no_such_metric"], expect=2)
    check("no_such_metric" in p.stdout, "unknown metric named in the error")

    # drop_oscillation.py on a drop of radius 10 (period 81) over two periods, and plot_frame.py
    # with a window on it
    drop = os.path.join(work, "drop")
    run([rheo, "run", os.path.join(SRC, "configs", "drop_oscillation.yaml"), "-o", drop, "-q", "--threads", "2",
         "--set", "bodies.0.shape={type: disc, center: [0, 0], radius: 10}", "--set", "time.end_time=200",
         "--set", "output.every_time=4",
         "--set", 'bodies.0.velocity={expression: ["3.873e-3 * x", "-3.873e-3 * y"]}'])
    out = os.path.join(work, "plots", "drop.png")
    p = run(pp("drop_oscillation.py") + [drop, "-o", out])
    png_ok([out])
    m = re.search(r"period ([0-9.]+) against ([0-9.]+) \(([-+0-9.]+) %\)", p.stdout)
    check(m is not None and abs(float(m.group(3))) < 10.0,
          "drop_oscillation.py: period within 10 %% of the theory at radius 10: %s" % p.stdout.strip())
    out = os.path.join(work, "plots", "drop_frame.png")
    run(pp("plot_frame.py") + [drop, "--field", "pressure", "--window", "-12", "12", "-12", "12", "-o", out])
    png_ok([out])
    p = run(pp("plot_frame.py") + [drop, "--field", "pressure", "--window", "50", "60", "50", "60", "-o", out],
            expect=2)
    check("no particle in the window" in p.stdout, "an empty window is refused")

    p = run([sys.executable, os.path.join(SRC, "postprocess", "check_png.py")] + PNGS)
    check(p.returncode == 0 and len(PNGS) == 10, "%d PNGs, none blank" % len(PNGS))

    print("%d failure(s)" % len(failures))
    for f in failures:
        print("  " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
