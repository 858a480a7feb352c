#!/usr/bin/python3
"""rheo against PySPH on the same scenes, threads and end times (issue 6, acceptance item 1).

Runs, one after the other on this machine:
  1. PySPH's example `pysph.examples.taylor_green` with its EDAC scheme (Re = 100, U = L = 1,
     c0 = 10, nx x nx particles, t = 2) and rheo on configs/bench/pysph_taylor_green.yaml, the
     same flow in the same units and particle count;
  2. PySPH's example `pysph.examples.dam_break_2d` with its default WCSPH scheme (1 x 2 m column
     in a 4 m tank, dx = 0.03 m, 2278 fluid and 1660 wall particles) and rheo on
     configs/bench/pysph_dam_break.yaml, the same geometry and particles, both to t = 0.7 s
     (T = 3.05, the end of the experiment's data; PySPH's own tf = 2.5 s ends in a segmentation
     fault at t = 1.01 s here, after its adaptive step collapsed when the surge hit the far wall);
then prints one table of wall time and error per code and scene, and the ratio of wall times.

Wall time is each code's own timing of its time loop, output writing included: PySPH's
"Run took" (Application.solve, in its log) and rheo's "total (wall)" (log.txt). Neither
includes the interpreter's or the program's start-up, the set-up of the particles, or PySPH's
one-time Cython compilation: each PySPH example is run once with --max-steps 2 beforehand, so
that the compiled extension is in ~/.pysph. The process wall time (start to exit, which adds
PySPH's post-processing plots) and the CPU time (user + system) are reported too.

Errors, computed here the same way from both codes' output files:
  - Taylor-Green at the end time: the L1 error of the speed, mean| |v| - |v_exact| | /
    mean |v_exact| (PySPH's own "l1" of the example's post_process), also the error of the
    largest speed against U exp(-8 pi^2 t / Re) ("linf") and of the kinetic energy;
  - dam break: the surge front, Z = x_front / L against T = t sqrt(2 g / L), x from the left
    wall's face, L = 34/33 m the column width from that face, the front the largest fluid x
    with another fluid particle within 3 dx behind it plus half a spacing
    (postprocess/dam_break_reference.py's rule); the error is the worst |Z / Z_ref - 1| over the
    frames with T in [0.5, 2.7], Z_ref the mean of the two numerical solutions of the same
    problem (tests/validation/data/dam_break_front.csv: Koshizuka & Oka's MPS, an SPH solution
    after Violeau 2012; the experiment lags them by 10-20 %).

    /usr/bin/python3 postprocess/pysph_compare.py                  # the full comparison, ~6 min
    /usr/bin/python3 postprocess/pysph_compare.py --quick --json q.json   # a smoke test, ~1 min

Needs PySPH (Debian: apt-get install -y python3-pysph); exits with 77 when it cannot be
imported, and installs nothing. Run it with the Python that has PySPH (/usr/bin/python3).
"""
import argparse
import glob
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import time

from rheo_log import cpu_model, stage_rows, summary

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

try:
    import numpy as np
    import vtkmodules.vtkIOXML  # noqa: F401  (rheo's frames are read with it, accuracy_cost.frames)
except ImportError as e:  # pragma: no cover
    print("pysph_compare.py needs numpy and vtk (Debian: python3-numpy python3-vtk9): %s" % e)
    sys.exit(77)

import dam_break_reference  # noqa: E402  (the dam-break front and its references)

RE, U, C0 = 100.0, 1.0, 10.0           # pysph/examples/taylor_green.py: L = 1, U = 1, c0 = 10 U
DAM_DX, DAM_G = 0.03, 9.81              # pysph/examples/dam_break_2d.py: dx, g
DAM_L = 34.0 / 33.0                     # column width from the wall face (34 particles 1/33 m apart)
DAM_X0_PYSPH = DAM_DX / 2               # PySPH's wall face: innermost wall particles at x = 0


def pysph_available():
    try:
        import pysph  # noqa: F401
        from pysph.solver.utils import load  # noqa: F401
        return True
    except ImportError:
        return False


# ---- running and timing ------------------------------------------------------------------------
def cpu_snapshot():
    """(total, idle) jiffies of all cores from /proc/stat, or None."""
    try:
        with open("/proc/stat") as f:
            v = [float(x) for x in f.readline().split()[1:]]
        return sum(v), v[3] + (v[4] if len(v) > 4 else 0.0)
    except (OSError, ValueError, IndexError):
        return None


def busy_between(a, b):
    """Busy cores on average between two snapshots (all processes), or NaN."""
    if a is None or b is None or b[0] <= a[0]:
        return float("nan")
    return (os.cpu_count() or 1) * (1.0 - (b[1] - a[1]) / (b[0] - a[0]))


def busy_cores(seconds=1.0):
    """CPU cores kept busy by other processes over the next `seconds`, or NaN."""
    a = cpu_snapshot()
    time.sleep(seconds)
    return busy_between(a, cpu_snapshot())


def wait_for_quiet(limit, threshold=0.3):
    """Waits up to `limit` s until other processes use less than `threshold` cores; returns
    the busy cores measured last."""
    start = time.time()
    busy = busy_cores()
    while busy > threshold and time.time() - start < limit:
        time.sleep(4.0)
        busy = busy_cores()
    return busy


def run_timed(cmd, log_path, env=None, wait=0.0):
    """Runs cmd with stdout and stderr to log_path; returns (exit code, process wall s,
    CPU s (user + system), cores busy with other processes just before the run and on average
    during it (all busy cores less the run's own CPU time))."""
    busy = wait_for_quiet(wait) if wait > 0 else busy_cores()
    with open(log_path, "w") as log:
        a = cpu_snapshot()
        start = time.time()
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, cwd=ROOT)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.time() - start
        b = cpu_snapshot()
    code = os.waitstatus_to_exitcode(status)
    cpu = usage.ru_utime + usage.ru_stime
    others = max(0.0, busy_between(a, b) - cpu / max(wall, 1e-9))
    return code, wall, cpu, dict(before=busy, during=others)


def pysph_env(threads):
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = str(threads)
    return env


def pysph_cmd(example, args):
    return [sys.executable, "-m", "pysph.examples." + example, "--openmp"] + args


def pysph_warm(example, args, outdir, threads):
    """One two-step run with the same options, so that the timed run finds its extension
    compiled (the compile happens in set-up and, for some examples, in the first step)."""
    d = outdir + "_warmup"
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    code, wall, _, _ = run_timed(pysph_cmd(example, args + ["--max-steps", "2", "--disable-output", "-d", d]),
                                 os.path.join(d, "stdout.txt"), pysph_env(threads))
    if code != 0:
        raise RuntimeError("PySPH warm-up run failed (exit %d), see %s" % (code, d))
    return wall


def pysph_run(example, args, outdir, threads, wait):
    shutil.rmtree(outdir, ignore_errors=True)
    os.makedirs(outdir)
    code, wall, cpu, busy = run_timed(pysph_cmd(example, args + ["-d", outdir]),
                                      os.path.join(outdir, "stdout.txt"), pysph_env(threads), wait)
    if code != 0:
        raise RuntimeError("PySPH %s failed (exit %d), see %s" % (example, code, outdir))
    loop = float("nan")
    for log in glob.glob(os.path.join(outdir, "*.log")):
        for line in open(log):
            m = re.search(r"Run took: ([0-9.]+) secs", line)
            if m:
                loop = float(m.group(1))
    return dict(loop_wall_s=loop, process_wall_s=wall, cpu_s=cpu, other_cores_before=busy["before"],
                other_cores_during=busy["during"])


def pysph_frames(outdir, array):
    """[(t, iteration, particle array)] of the output files, in time order."""
    from pysph.solver.utils import get_files, load
    out = []
    for f in get_files(outdir):
        d = load(f)
        out.append((float(d["solver_data"]["t"]), int(d["solver_data"]["count"]), d["arrays"][array]))
    out.sort(key=lambda r: r[0])
    return out


def rheo_run(rheo, scene, outdir, threads, sets, wait, reps=1):
    """Runs rheo `reps` times (the same output each time: the runs are deterministic) and keeps
    the run of median loop time: a PySPH run lasts minutes and averages over the host's drift,
    a rheo run of seconds samples it, so one short run would be a lottery."""
    cmd = [rheo, "run", scene, "-o", outdir, "--force", "-q", "--no-progress", "--threads", str(threads)]
    for s in sets:
        cmd += ["--set", s]
    os.makedirs(outdir, exist_ok=True)
    runs = []
    for _ in range(max(1, reps)):
        code, wall, cpu, busy = run_timed(cmd, outdir + ".stdout.txt", None, wait)
        if code != 0:
            raise RuntimeError("rheo failed on %s (exit %d), see %s/log.txt" % (scene, code, outdir))
        lines = open(os.path.join(outdir, "log.txt")).read().splitlines()
        stages = stage_rows(lines)
        s = summary(lines)
        loop, steps = s.get("total_wall_s", float("nan")), s.get("steps", 0)
        runs.append(dict(loop_wall_s=loop, process_wall_s=wall, cpu_s=cpu, other_cores_before=busy["before"],
                         other_cores_during=busy["during"], steps=steps, stages=stages))
    ordered = sorted(runs, key=lambda r: r["loop_wall_s"])
    res = dict(ordered[len(ordered) // 2])
    res["loop_wall_runs"] = [r["loop_wall_s"] for r in runs]
    return res


def rheo_frames(outdir):
    """[(t, positions (n, 3), point arrays)] of particles.pvd (the study's reader)."""
    from accuracy_cost import frames
    return frames(outdir)


# ---- errors ------------------------------------------------------------------------------------
def tg_errors(t, x, y, u, v, m):
    """The example's exact solution (pysph/examples/taylor_green.py, exact_solution):
    u = -U e^{bt} cos(2 pi x) sin(2 pi y), v = U e^{bt} sin(2 pi x) cos(2 pi y), b = -8 pi^2 / Re."""
    f = U * math.exp(-8.0 * math.pi ** 2 * t / RE)
    ue = -f * np.cos(2 * np.pi * x) * np.sin(2 * np.pi * y)
    ve = f * np.sin(2 * np.pi * x) * np.cos(2 * np.pi * y)
    speed, speed_e = np.hypot(u, v), np.hypot(ue, ve)
    return dict(l1=float(np.mean(np.abs(speed - speed_e)) / np.mean(speed_e)),
                linf=float(abs(speed.max() - f) / f),
                ke=float(np.sum(m * speed ** 2) / np.sum(m * speed_e ** 2) - 1.0))


def front_rows(frames, tmin=0.5, tmax=2.7, dx=DAM_DX):
    """frames: [(t, fluid x measured from the wall face)] -> [(T, Z, Z_ref, rel. error)] for T in
    [tmin, tmax], Z_ref the mean of the numerical references."""
    rows = []
    for t, xs in frames:
        T = t * math.sqrt(2.0 * DAM_G / DAM_L)
        if T < tmin - 1e-9 or T > tmax + 1e-9:
            continue
        Z = dam_break_reference.front(xs, dx) / DAM_L
        Zref = float(dam_break_reference.numerical(T))
        rows.append((T, Z, Zref, Z / Zref - 1.0))
    return rows


# ---- the two scenes ----------------------------------------------------------------------------
def taylor_green(args, out):
    nx, tf, th = args.nx, args.tg_tf, args.threads
    rows = []
    # PySPH: EDAC (with its transport velocity and background pressure c0^2), quintic, h = dx.
    pargs = ["--scheme", "edac", "--nx", str(nx), "--tf", repr(tf), "--pfreq", "1000000000", "-q"]
    pd = os.path.join(out, "pysph_taylor_green")
    warm = pysph_warm("taylor_green", pargs, pd, th)
    print("PySPH taylor_green warm-up (compile) %.1f s" % warm, flush=True)
    res = pysph_run("taylor_green", pargs, pd, th, args.wait_quiet)
    t, count, fl = pysph_frames(pd, "fluid")[-1]
    err = tg_errors(t, fl.x, fl.y, fl.u, fl.v, fl.m)
    rows.append(dict(code="PySPH " + pysph_version(), scene="taylor_green", scheme="EDAC (pysph.examples.taylor_green "
                     "--scheme edac)", particles=int(fl.get_number_of_particles()), fluid_particles=int(
                         fl.get_number_of_particles()), steps=count, end_time=t, threads=th,
                     error_measure="L1 speed error at t = %g" % tf, error=err["l1"], errors=err, **res))
    rows.append(rheo_taylor_green(args, out, nx, "rheo"))
    if args.matched:
        rows += matched_error(rows[0], [rheo_taylor_green(args, out, n, "rheo, matched error") for n in (40, 30, 25, 20)
                                        if n < nx])
    return rows


def rheo_taylor_green(args, out, nx, code):
    """configs/bench/pysph_taylor_green.yaml at nx x nx (support 3 spacings, dt 0.4 dx / (c0 + U),
    diffusion 0.3 h c0: the scene's rules at its own resolution)."""
    tf, th = args.tg_tf, args.threads
    scene = os.path.join(ROOT, "configs", "bench", "pysph_taylor_green.yaml")
    sets = ["time.end_time=%r" % tf, "output.every_time=%r" % tf]
    if nx != 50:
        sets += ["bodies.0.lattice.spacing=%r" % (1.0 / nx), "kernel.support_radius=%r" % (3.0 / nx),
                 "time.dt=%r" % (0.4 / ((C0 + U) * nx)), "effects.continuity.diffusion=%r" % (9.0 / nx)]
    rd = os.path.join(out, "rheo_taylor_green" + ("" if code == "rheo" else "_%d" % nx))
    res = rheo_run(args.rheo, scene, rd, th, sets, args.wait_quiet, args.rheo_reps)
    t, x, d = rheo_frames(rd)[-1]
    m = np.ones(len(x))  # equal masses
    err = tg_errors(t, x[:, 0], x[:, 1], d["velocity"][:, 0], d["velocity"][:, 1], m)
    return dict(code=code, scene="taylor_green", scheme="RK1, shifting, continuity + diffusion "
                "(configs/bench/pysph_taylor_green.yaml%s)" % ("" if nx == 50 else " at %d x %d" % (nx, nx)),
                particles=len(x), fluid_particles=len(x), end_time=t, threads=th,
                error_measure="L1 speed error at t = %g" % tf, error=err["l1"], errors=err, **res)


def matched_error(pysph_row, ladder):
    """Of rheo's coarser runs (finest first), the coarsest whose error is at most PySPH's: what
    PySPH's accuracy costs rheo. Empty when none is that accurate."""
    ok = [r for r in ladder if r["error"] <= pysph_row["error"]]
    return [ok[-1]] if ok else []


def dam_break(args, out):
    tf, th = args.dam_tf, args.threads
    rows = []
    pargs = ["--tf", repr(tf), "--pfreq", str(args.dam_pfreq), "-q"]
    pd = os.path.join(out, "pysph_dam_break")
    warm = pysph_warm("dam_break_2d", pargs, pd, th)
    print("PySPH dam_break_2d warm-up (compile) %.1f s" % warm, flush=True)
    res = pysph_run("dam_break_2d", pargs, pd, th, args.wait_quiet)
    frames = pysph_frames(pd, "fluid")
    from pysph.solver.utils import load, get_files
    nwall = int(load(get_files(pd)[0])["arrays"]["boundary"].get_number_of_particles())
    fr = front_rows([(t, a.x - DAM_X0_PYSPH) for t, _, a in frames])
    t_end, count, fl = frames[-1]
    rows.append(dict(code="PySPH " + pysph_version(), scene="dam_break", scheme="WCSPH (pysph.examples.dam_break_2d)",
                     particles=int(fl.get_number_of_particles()) + nwall,
                     fluid_particles=int(fl.get_number_of_particles()), steps=count, end_time=t_end, threads=th,
                     error_measure="worst front error vs the numerical references, T in [0.5, 2.7]",
                     error=max(abs(r[3]) for r in fr) if fr else float("nan"), front=fr, **res))
    rows.append(rheo_dam_break(args, out, 1.0, "rheo"))
    if args.matched:
        rows += matched_error(rows[0], [rheo_dam_break(args, out, k, "rheo, matched error") for k in (1.25, 1.5, 1.75, 2.0)])
    return rows


def dam_break_sets(k):
    """--set overrides that coarsen configs/bench/pysph_dam_break.yaml k times: the column's and the
    walls' spacings, the support (3 spacings), the mass (0.9 k^2) and the largest step (1e-3 k s);
    four wall layers, the left and bottom faces at 0, the right face on the wall lattice nearest
    3.99 m (the surge does not reach it before T = 2.7)."""
    if k == 1.0:
        return []
    s, w = k / 33.0, DAM_DX * k
    t = 4 * w
    right = (round((3.99 + 0.5 * w) / w) - 0.5) * w
    return ["time.dt=%r" % (1e-3 * k), "kernel.support_radius=%r" % (3 * s), "bodies.0.lattice.spacing=%r" % s,
            "bodies.0.mass=%r" % (0.9 * k * k),
            "bodies.1.shape={type: box, lo: [%r, %r], hi: [%r, 4.11], exclude: [{type: box, lo: [0, 0], hi: [%r, 4.2]}]}" % (
                -t, -t, right + t, right),
            "bodies.1.lattice={type: square, spacing: %r, offset: 0.5, origin: [%r, %r]}" % (w, -t, -t),
            "domain.lo=[%r, %r]" % (-t - 1e-4, -t - 1e-4), "domain.hi=[%r, 12.0]" % (right + t + 1e-4)]


def rheo_dam_break(args, out, k, code):
    tf, th = args.dam_tf, args.threads
    scene = os.path.join(ROOT, "configs", "bench", "pysph_dam_break.yaml")
    rd = os.path.join(out, "rheo_dam_break" + ("" if k == 1.0 else "_%g" % k))
    res = rheo_run(args.rheo, scene, rd, th, ["time.end_time=%r" % tf] + dam_break_sets(k), args.wait_quiet,
                   args.rheo_reps)
    frames = rheo_frames(rd)
    fr = front_rows([(t, x[d["phase"] == 0, 0]) for t, x, d in frames], dx=DAM_DX * k)
    t_end, x, d = frames[-1]
    return dict(code=code, scene="dam_break", scheme="quintic, continuity + diffusion, Monaghan AV 0.1 "
                "(configs/bench/pysph_dam_break.yaml%s)" % ("" if k == 1.0 else ", spacings %g times PySPH's" % k),
                particles=len(x), fluid_particles=int(np.sum(d["phase"] == 0)), end_time=t_end, threads=th,
                error_measure="worst front error vs the numerical references, T in [0.5, 2.7]",
                error=max(abs(r[3]) for r in fr) if fr else float("nan"), front=fr, **res)


def pysph_version():
    import pysph
    return getattr(pysph, "__version__", "?")


# ---- report ------------------------------------------------------------------------------------
def machine():
    cpu = cpu_model(platform.processor() or "?")
    return "%s, %s, %d cores" % (platform.node(), cpu, os.cpu_count() or 0)


def add_ratios(rows):
    for scene in sorted({r["scene"] for r in rows}):
        p = [r for r in rows if r["scene"] == scene and r["code"].startswith("PySPH")]
        for q in [r for r in rows if r["scene"] == scene and r["code"].startswith("rheo")]:
            if not p:
                continue
            ratio = p[0]["loop_wall_s"] / q["loop_wall_s"]
            q["speedup_vs_pysph"] = ratio
            q["cpu_speedup_vs_pysph"] = p[0]["cpu_s"] / q["cpu_s"]
            q["error_le_pysph"] = bool(q["error"] <= p[0]["error"])
            q["meets_10x_at_equal_error"] = bool(ratio >= 10.0 and q["error"] <= p[0]["error"])


COLS = ["code", "scene", "particles", "fluid_particles", "steps", "end_time", "threads", "loop_wall_s",
        "process_wall_s", "cpu_s", "other_cores_during", "error_measure", "error", "speedup_vs_pysph"]


def fmt(v):
    if isinstance(v, float):
        return "%.4g" % v
    return str(v)


def table(rows):
    lines = ["| " + " | ".join(COLS) + " |", "|" + "---|" * len(COLS)]
    for r in rows:
        lines.append("| " + " | ".join(fmt(r.get(c, "")) for c in COLS) + " |")
    return lines


def markdown(rows, args, started, where, argv):
    md = ["## rheo against PySPH (`postprocess/pysph_compare.py`)", "",
          "Run on %s, %s, `%s`." % (where, started, " ".join(["pysph_compare.py"] + argv)), "",
          "`loop_wall_s`: each code's own time of its time loop with output writing (PySPH's "
          "\"Run took\", rheo's \"total (wall)\"), excluding start-up, set-up and PySPH's Cython "
          "compilation (a two-step warm-up run first); rheo's is the median of its runs (listed below: "
          "a rheo run of seconds samples the host's drift, a PySPH run of a minute averages it). "
          "`process_wall_s`: start to exit. `cpu_s`: "
          "user + system CPU of the process. `other_cores_during`: cores kept busy by other "
          "processes during the run, on average (all busy cores less the run's own CPU time; the "
          "timings are only comparable when it is about 0). "
          "`speedup_vs_pysph`: PySPH's loop wall / rheo's. Errors are computed by this script from "
          "both codes' output files in the same way (see its docstring). The dam break ends at "
          "t = %g s, not at PySPH's tf = 2.5 s: PySPH 1.0b1 ended that run with a segmentation fault at "
          "t = 1.01 s, after its adaptive step fell from 1.8e-4 to 1e-5 s once the surge hit the far wall." % args.dam_tf,
          ""]
    return md + table(rows) + [""] + notes(rows)


def notes(rows):
    md = []
    for r in rows:
        if "errors" in r:
            e = r["errors"]
            md.append("- %s, %s: L1 speed error %.4f, max-speed error %.4f, kinetic-energy error %+.4f "
                      "at t = %.4g; %s." % (r["code"], r["scene"], e["l1"], e["linf"], e["ke"], r["end_time"],
                                             r["scheme"]))
        if "front" in r and r["front"]:
            worst = max(r["front"], key=lambda f: abs(f[3]))
            md.append("- %s, %s: worst front error %+.4f at T = %.3f (Z = %.3f, numerical references %.3f), "
                      "%d frames with T in [0.5, 2.7]; %s." % (r["code"], r["scene"], worst[3], worst[0], worst[1],
                                                        worst[2], len(r["front"]), r["scheme"]))
        if r.get("loop_wall_runs") and len(r["loop_wall_runs"]) > 1:
            md.append("- %s %s: loop wall of its %d runs %s s, the median kept." % (
                r["code"], r["scene"], len(r["loop_wall_runs"]), ", ".join("%.2f" % x for x in r["loop_wall_runs"])))
        if r.get("stages"):
            tot = sum(s for _, s in r["stages"] if _ != "total (wall)")
            parts = ", ".join("%s %.0f%%" % (n, 100 * s / tot) for n, s in r["stages"]
                              if n != "total (wall)" and tot > 0 and s / tot >= 0.03)
            md.append("- %s %s, where its time goes (log.txt): %s." % (r["code"], r["scene"], parts))
    for r in rows:
        if "meets_10x_at_equal_error" in r:
            sp = r["speedup_vs_pysph"]
            md.append("- %s, %s: %s than PySPH (loop wall; PySPH / rheo = %.3g, CPU time %.3g), error %s "
                      "PySPH's: 10x at equal or smaller error %s." % (
                          r["scene"], r["code"], ("%.2fx faster" % sp) if sp >= 1 else ("%.2fx slower" % (1 / sp)), sp,
                          r["cpu_speedup_vs_pysph"], "<=" if r["error_le_pysph"] else ">",
                          "met" if r["meets_10x_at_equal_error"] else "NOT met"))
    return md


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rheo", default=os.path.join(ROOT, "build", "rheo"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "pysph-compare"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--rheo-reps", type=int, default=3, help="rheo runs per scene, the median kept (--quick: 1)")
    ap.add_argument("--nx", type=int, default=None, help="Taylor-Green particles across (default 50, PySPH's)")
    ap.add_argument("--tg-tf", type=float, default=None, help="Taylor-Green end time (default 2)")
    ap.add_argument("--dam-tf", type=float, default=None,
                    help="dam-break end time (default 0.7 s; PySPH's own 2.5 s crashes at 1.01 s, see the docstring)")
    ap.add_argument("--dam-pfreq", type=int, default=100, help="PySPH's output interval in steps (dam break)")
    ap.add_argument("--only", choices=["taylor_green", "dam_break"], action="append")
    ap.add_argument("--quick", action="store_true", help="Taylor-Green 20 x 20 to t = 0.05, dam break to 0.02 s")
    ap.add_argument("--no-matched", dest="matched", action="store_false",
                    help="skip the matched-error rows (rheo at the coarsest of a few coarser resolutions whose error "
                         "is at most PySPH's)")
    ap.add_argument("--wait-quiet", type=float, default=0.0, metavar="S",
                    help="before each timed run, wait up to S seconds for other processes to leave the cores")
    ap.add_argument("--json", metavar="FILE")
    ap.add_argument("--markdown", metavar="FILE")
    ap.add_argument("--from-json", metavar="FILE", help="run nothing: redo the table and --markdown from a --json file")
    args = ap.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            saved = json.load(f)
        rows, failed = saved["rows"], saved.get("failed", [])
        args.dam_tf = next((r["end_time"] for r in rows if r["scene"] == "dam_break"), 0.7)
        print("\n".join(table(rows) + [""] + notes(rows)))
        if args.markdown:
            md = markdown(rows, args, saved["started"], saved["machine"], saved["argv"])
            with open(args.markdown, "w") as f:
                f.write("\n".join(md + ["- FAILED: " + m for m in failed]) + "\n")
            print("wrote %s" % args.markdown)
        return 0
    if not pysph_available():
        print("pysph_compare.py: PySPH cannot be imported by %s; install it with "
              "'apt-get install -y python3-pysph' (Debian) and run this script with /usr/bin/python3. "
              "Skipped." % sys.executable)
        return 77
    if not os.access(args.rheo, os.X_OK):
        print("pysph_compare.py: no rheo executable at %s (build it, or give --rheo)" % args.rheo)
        return 2
    if args.nx is None:
        args.nx = 20 if args.quick else 50
    if args.tg_tf is None:
        args.tg_tf = 0.05 if args.quick else 2.0
    if args.dam_tf is None:
        args.dam_tf = 0.02 if args.quick else 0.7
    if args.quick:
        args.matched = False
        args.dam_pfreq = min(args.dam_pfreq, 20)
        args.rheo_reps = 1
    os.makedirs(args.out, exist_ok=True)
    started = time.strftime("%Y-%m-%d %H:%M")
    rows, failed = [], []
    for name, fn in (("taylor_green", taylor_green), ("dam_break", dam_break)):
        if args.only and name not in args.only:
            continue
        try:
            rows += fn(args, args.out)
        except RuntimeError as e:  # a failed run: report it, go on with the other scene
            print("pysph_compare.py: FAILED %s" % e, flush=True)
            failed.append("%s: %s" % (name, e))
    if not rows:
        return 1
    add_ratios(rows)
    print("\n".join(table(rows) + [""] + notes(rows)))
    md = markdown(rows, args, started, machine(), sys.argv[1:])
    if args.json:
        with open(args.json, "w") as f:
            json.dump(dict(machine=machine(), started=started, argv=sys.argv[1:], rows=rows, failed=failed), f,
                      indent=1)
        print("wrote %s" % args.json)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(md + ["- FAILED: " + m for m in failed]) + "\n")
        print("wrote %s" % args.markdown)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
