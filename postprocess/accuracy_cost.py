#!/usr/bin/python3
"""Accuracy-cost study: what accuracy costs in time.

For each problem in PROBLEMS (the Taylor-Green vortex, a 3D Beltrami flow, Poiseuille flow, the one-phase Stefan
problem, a slab heated through its faces, the water dam break, gallium melting, the oscillating
drop, the oxidised drop) it runs a ladder of resolutions x kernels (quintic, wendland_c4, rk0, rk1, rk2, or the
problem's own list) at the
scene's options, and at the middle resolution the options (density by summation instead of
continuity, shifting on/off, adaptive/fixed dt). Each run's error against the exact solution or
the experiment (docs/design/VALIDATION.md), wall time, particle-steps per second and peak memory
go into a CSV; then a markdown report with tables, the observed convergence order per kernel,
plots of error against wall time (Pareto front marked) and against resolution, and a per-effect
cost table from the stage timers of a reference scene.

    /usr/bin/python3 postprocess/accuracy_cost.py            # the full study, about 15 min here
    /usr/bin/python3 postprocess/accuracy_cost.py --quick    # two resolutions, a smoke test
    /usr/bin/python3 postprocess/accuracy_cost.py --report-only   # redo the report from the CSV

Writes OUT/study.csv (default OUT = out/accuracy-cost), docs/accuracy-cost.md and
docs/images/accuracy_cost_*.png (with --docs, the default for a full run).
"""
import argparse
import csv
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import time

from dam_break_reference import front as dam_break_front
from dam_break_reference import numerical as dam_break_reference
from rheo_log import cpu_model, stage_rows, summary

try:
    import numpy as np
    import yaml
except ImportError as e:  # pragma: no cover
    print("accuracy_cost.py needs numpy and yaml (Debian: python3-numpy python3-yaml): %s" % e)
    sys.exit(77)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
KERNELS = ["quintic", "wendland_c4", "rk0", "rk1", "rk2"]


# ---- running -----------------------------------------------------------------------------------
def load(name):
    with open(os.path.join(ROOT, "configs", name)) as f:
        return yaml.safe_load(f)


def run_case(rheo, scene, outdir, threads):
    """Runs one scene; returns exit code, wall seconds, M particle-steps/s, peak RSS (MB)."""
    os.makedirs(outdir, exist_ok=True)
    path = os.path.join(outdir, "scene.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scene, f, sort_keys=False)
    start = time.time()
    proc = subprocess.Popen([rheo, "run", path, "-o", outdir, "--force", "-q", "--no-progress",
                             "--threads", str(threads)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.time() - start
    code = os.waitstatus_to_exitcode(status) if hasattr(os, "waitstatus_to_exitcode") else (status >> 8)
    rate, rss = float("nan"), usage.ru_maxrss / 1024.0  # (includes the forked Python: a fallback)
    log = os.path.join(outdir, "log.txt")
    if os.path.exists(log):
        s = summary(open(log).read().splitlines())
        rate, wall, rss = s.get("rate_mps", rate), s.get("total_wall_s", wall), s.get("peak_mb", rss)
    return code, wall, rate, rss


def thermo(outdir):
    with open(os.path.join(outdir, "thermo.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def frames(outdir):
    """(time, points, point-data dict) for every frame of particles.pvd."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    pvd = open(os.path.join(outdir, "particles.pvd")).read()
    out = []
    for t, f in re.findall(r'timestep="([^"]+)" group="" part="0" file="([^"]+)"', pvd):
        r = vtkXMLUnstructuredGridReader()
        r.SetFileName(os.path.join(outdir, f))
        r.Update()
        g = r.GetOutput()
        pd = g.GetPointData()
        data = {pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k)) for k in range(pd.GetNumberOfArrays())}
        out.append((float(t), vtk_to_numpy(g.GetPoints().GetData()), data))
    return out


# ---- the problems: scene at a resolution, kernel and options; error of a finished run ------------
def set_kernel(sc, kernel, s):
    sc["kernel"]["type"] = kernel
    sc["kernel"]["support_radius"] = 3.0 * s
    if kernel.startswith("rk"):
        sc["kernel"].setdefault("z_min", 8)


def apply_options(sc, opts, dt_fixed):
    fx = sc["effects"]
    if "summation" in opts:
        fx.pop("continuity", None)
        fx["summation"] = {}
    if "shifting" in opts:
        fx["shifting"] = {}
    if "no_shifting" in opts:
        fx.pop("shifting", None)
    if "adaptive" in opts:
        sc["time"]["adaptive"] = True
    if "plain_gradient" in opts:
        fx["pressure"]["corrected_gradient"] = False
    if "fixed_dt" in opts:
        sc["time"]["adaptive"] = False
        sc["time"]["dt"] = dt_fixed


def finish_scene(sc, kernel, opts, s, t_end, thermo_every):
    """Kernel at spacing s, dt = 0.1 s (the reference scenes' step scaled), a run to t_end with
    one frame at the end, then the options (fixed dt: 0.05 s)."""
    set_kernel(sc, kernel, s)
    sc["time"]["dt"] = 0.1 * s
    sc["time"]["steps"] = int(round(t_end / sc["time"]["dt"]))
    sc["output"] = {"every_steps": sc["time"]["steps"], "thermo_every": thermo_every}
    apply_options(sc, opts, 0.05 * s)


def velocity_errors(out, exact):
    """(L1, L2) error of the velocity at the last frame against exact(t, x) (an n x dim array), in
    % of the exact field's norms: 100 sum|u - u_e| / sum|u_e| and 100 sqrt(sum|u - u_e|^2 / sum|u_e|^2),
    over the particles at their positions at that time."""
    t, x, d = frames(out)[-1]
    ue = exact(t, x)
    e = np.linalg.norm(d["velocity"][:, :ue.shape[1]] - ue, axis=1)
    n = np.linalg.norm(ue, axis=1)
    return 100.0 * e.sum() / n.sum(), 100.0 * math.sqrt((e ** 2).sum() / (n ** 2).sum())


class TaylorGreen:
    """configs/taylor_green.yaml (periodic 40 x 40, U = 0.05, nu = 0.05, c = 1) at n particles across,
    started from the exact pressure p = -rho0 U^2/4 (cos 2kx + cos 2ky) (the body's `pressure`) so
    that no acoustic wave from a uniform start pollutes the error; the error is that of the velocity
    field at t = 200 against u = u0(x) exp(-2 nu k^2 t), k = 2 pi / 40 (it has decayed to 0.61 u0).
    The support radius stays 3 spacings; dt = 0.1 spacing (the Mach number, 0.05, is fixed)."""
    name, label = "taylor_green", "Taylor-Green vortex, 40 x 40 box, velocity at t = 200"
    resolutions = [20, 30, 40, 60, 80]  # particles across
    metric = "L1 velocity error at t = 200 (%)"
    options = ["summation", "no_shifting", "adaptive", "uniform_start"]
    target = 1.0  # %
    L, U, nu = 40.0, 0.05, 0.05

    def scene(self, n, kernel, opts):
        sc = load("taylor_green.yaml")
        s = self.L / n
        b = sc["bodies"][0]
        b["lattice"]["spacing"] = s
        b["lattice"]["jitter"] = 0.1 * s
        b.pop("mass", None)  # rho x cell volume, the density following the pressure
        if "uniform_start" not in opts:
            b["pressure"] = {"expression": "-%g^2/4*(cos(4*pi*x/%g)+cos(4*pi*y/%g))" % (self.U, self.L, self.L)}
        finish_scene(sc, kernel, opts, s, 200.0, 10)
        return sc

    def exact(self, t, x):
        k = 2 * math.pi / self.L
        f = self.U * math.exp(-2 * self.nu * k * k * t)
        return np.stack([-f * np.sin(k * x[:, 1]) * np.cos(k * x[:, 0]), f * np.sin(k * x[:, 0]) * np.cos(k * x[:, 1])], 1)

    def error(self, out, n):
        l1, l2 = velocity_errors(out, self.exact)
        return l1, {"error_l2": l2}


class Beltrami3D:
    """A 3D exact solution: the Arnold-Beltrami-Childress flow with A = B = C = U in a periodic cube
    of side 40, u = U (sin kz + cos ky, sin kx + cos kz, sin ky + cos kx), k = 2 pi / 40. It is a
    Beltrami field (curl u = k u), so u x curl u = 0 and the Navier-Stokes equations reduce to
    u = u0 exp(-nu k^2 t) with p = -rho |u|^2 / 2 (Ethier & Steinman 1994 give the family); it
    starts from that pressure. The fluid of configs/taylor_green.yaml (nu = 0.05, c = 1), U = 0.02
    (top speed 0.057, Mach as the 2D vortex), the error of the velocity field at t = 200 (decayed to
    0.78 u0); support 3 spacings, dt = 0.1 spacing."""
    name, label = "beltrami_3d", "3D Beltrami (ABC) flow, 40^3 periodic cube, velocity at t = 200"
    resolutions = [10, 14, 20, 28]  # particles across
    kernels = ["quintic", "rk1"]
    metric = "L1 velocity error at t = 200 (%)"
    options = []
    target = 1.0  # %
    config = "taylor_green.yaml"
    L, U, nu = 40.0, 0.02, 0.05

    def scene(self, n, kernel, opts):
        sc = load("taylor_green.yaml")
        s, L = self.L / n, self.L
        sc["dimension"] = 3
        sc["domain"] = {"lo": [0, 0, 0], "hi": [L, L, L], "boundary": ["periodic"] * 3}
        b = sc["bodies"][0]
        b["shape"] = {"type": "box", "lo": [0, 0, 0], "hi": [L, L, L]}
        b["lattice"].update({"type": "cubic", "spacing": s, "jitter": 0.1 * s})
        b.pop("mass", None)
        k = "(2*pi/%g)" % L
        b["velocity"] = {"expression": ["%g*(sin(%s*z)+cos(%s*y))" % (self.U, k, k), "%g*(sin(%s*x)+cos(%s*z))" % (self.U, k, k),
                                        "%g*(sin(%s*y)+cos(%s*x))" % (self.U, k, k)]}
        b["pressure"] = {"expression": "-%g*(3+2*(sin(%s*z)*cos(%s*y)+sin(%s*x)*cos(%s*z)+sin(%s*y)*cos(%s*x)))/2" % (
            self.U ** 2, k, k, k, k, k, k)}
        finish_scene(sc, kernel, opts, s, 200.0, 10)
        return sc

    def exact(self, t, x):
        k = 2 * math.pi / self.L
        f = self.U * math.exp(-self.nu * k * k * t)
        X, Y, Z = x[:, 0], x[:, 1], x[:, 2]
        return f * np.stack([np.sin(k * Z) + np.cos(k * Y), np.sin(k * X) + np.cos(k * Z), np.sin(k * Y) + np.cos(k * X)], 1)

    def error(self, out, n):
        l1, l2 = velocity_errors(out, self.exact)
        return l1, {"error_l2": l2}


def poiseuille_u(y, t, F=1e-4, nu=0.1, L=15.0):
    u = F / (2 * nu) * y * (L - y)
    for n in range(200):
        k = 2 * n + 1
        u -= 4 * F * L * L / (nu * math.pi ** 3 * k ** 3) * np.sin(k * math.pi * y / L) * \
            math.exp(-k * k * math.pi ** 2 * nu * t / (L * L))
    return u


class Poiseuille:
    name, label = "poiseuille", "Poiseuille flow, channel 15 wide, t = 500"
    resolutions = [15, 20, 30]
    metric = "L2 error of u(y, t) (%)"
    options = ["summation", "no_shifting", "adaptive"]
    target = 1.0  # %, issue 5 at 40 across (this study stops at 30)

    def scene(self, n, kernel, opts):
        sc = load("poiseuille.yaml")
        s = 15.0 / n
        wall = 3 * s
        sc["domain"]["lo"] = [-6.0, -7.5 - wall]
        sc["domain"]["hi"] = [6.0, 7.5 + wall]
        fl, wl = sc["bodies"]
        for b in (fl, wl):
            b["lattice"].update({"spacing": s, "origin": [-6.0, -7.5], "offset": 0.5})
            b["mass"] = s * s
        fl["lattice"]["jitter"] = 0.1 * s
        fl["shape"] = {"type": "box", "lo": [-6.0, -7.5], "hi": [6.0, 7.5]}
        wl["shape"] = {"type": "box", "lo": [-6.0, -7.5 - wall], "hi": [6.0, 7.5 + wall],
                       "exclude": [{"type": "box", "lo": [-6.0, -7.5], "hi": [6.0, 7.5]}]}
        finish_scene(sc, kernel, opts, s, 500.0, 100)
        return sc

    def error(self, out, n):
        t, x, d = frames(out)[-1]
        fluid = d["phase"] == 0
        u = d["velocity"][fluid, 0]
        ue = poiseuille_u(x[fluid, 1] + 7.5, t)
        return 100.0 * math.sqrt(np.sum((u - ue) ** 2) / np.sum(ue ** 2))


class Stefan:
    name, label = "stefan", "one-phase Stefan, St = 0.1, to t = 400"
    resolutions = [1.0, 0.75, 0.5]  # spacing; reported as 1/spacing
    kernels = ["quintic", "wendland_c4"]  # heat conduction uses the plain kernel for every kernel type
    metric = "worst |s - s_exact| once s_exact >= 4 (length; reference spacing 1)"
    options = ["adaptive"]
    target = 0.5  # in units of the run's own spacing: see meets()

    def meets(self, r):
        return r["error"] <= 0.5 / r["resolution"]  # within half a spacing of the run

    def scene(self, s, kernel, opts):
        sc = load("stefan.yaml")
        height = 6.0
        sc["domain"]["lo"] = [-3.5 * s, 0.0]
        sc["domain"]["hi"] = [64.0, height]
        heater, solid = sc["bodies"]
        heater["shape"] = {"type": "box", "lo": [-3 * s, 0.0], "hi": [0.0, height]}
        solid["shape"] = {"type": "box", "lo": [s, 0.0], "hi": [63.0, height]}
        for b in (heater, solid):
            b["lattice"].update({"spacing": s, "origin": [-3 * s, 0.0], "offset": 0.0})
        set_kernel(sc, kernel, s)
        sc["time"]["dt"] = 0.05 * s * s
        sc["time"]["end_time"] = 400.0
        sc["output"] = {"every_time": 20.0, "thermo_every": 1000}
        apply_options(sc, opts, 0.05 * s * s)
        if "adaptive" in opts:
            sc["time"]["dt"] = 0.2 * s * s  # the conduction bound (0.1 s^2) decides
        self.height, self.s = height, s
        return sc

    def error(self, out, s):
        lam, worst = 0.22002, 0.0
        for t, x, d in frames(out):
            free = x[:, 0] > 0.5 * s
            front = 0.5 * s + np.sum(d["liquid_fraction"][free]) * s * s / 6.0
            exact = 2 * lam * math.sqrt(t)
            if exact >= 4.0:
                worst = max(worst, abs(front - exact))
        return worst


class SurfaceFlux:
    """configs/cooling_rod.yaml as a slab 200 long, periodic along y, heated on both faces by a
    prescribed flux q = 1 (kappa = rho = c_v = 1), against the solution from each face at t = 400:
    T = 1 + 2 q sqrt(t) [ierfc(x / 2 sqrt t) + ierfc((200 - x) / 2 sqrt t)] (the next images, 400
    away, add 1e-12)."""
    name, label = "surface_flux", "slab heated by a prescribed surface flux, to t = 400"
    config = "cooling_rod.yaml"
    resolutions = [1.0, 0.75, 0.5]  # spacing; reported as 1/spacing
    kernels = ["quintic", "wendland_c4"]  # heat conduction and the surface area use the plain kernel
    metric = "worst |T - T_exact| over the slab, % of the surface rise"
    options = ["adaptive"]
    target = 1.0  # %, issue 19

    def scene(self, s, kernel, opts):
        sc = load("cooling_rod.yaml")
        height = 6.0
        sc["domain"] = {"lo": [-10.0, 0.0], "hi": [210.0, height], "boundary": ["open", "periodic"]}
        sc["materials"]["metal"]["conductivity"] = 1.0
        sc["bodies"][0]["shape"] = {"type": "box", "lo": [0.0, 0.0], "hi": [200.0, height]}
        sc["bodies"][0]["lattice"]["spacing"] = s
        sc["effects"]["surface_heat"] = {"flux": 1.0, "sigma": 1.0}
        sc["effects"]["heat_conduction"] = {"c_heat": 0.1}
        set_kernel(sc, kernel, s)
        sc["time"] = {"dt": 0.1 * s * s, "end_time": 400.0}
        sc["output"] = {"every_time": 400.0, "thermo_every": 1000}
        apply_options(sc, opts, 0.1 * s * s)
        if "adaptive" in opts:
            sc["time"]["dt"] = 0.2 * s * s  # the conduction bound (0.1 s^2) decides
        return sc

    def error(self, out, s):
        t, x, d = frames(out)[-1]
        erfc = np.vectorize(math.erfc)

        def ierfc(u):
            return np.exp(-u * u) / math.sqrt(math.pi) - u * erfc(u)
        # The far face half a spacing beyond the last lattice column (200 unless s does not divide it).
        far = float(np.max(x[:, 0])) + 0.5 * s
        exact = 1.0 + 2.0 * math.sqrt(t) * (ierfc(x[:, 0] / (2 * math.sqrt(t))) + ierfc((far - x[:, 0]) / (2 * math.sqrt(t))))
        rise = 2.0 * math.sqrt(t / math.pi)
        return 100.0 * float(np.max(np.abs(d["temperature"] - exact))) / rise



class DamBreak:
    """configs/dam_break_water.yaml (physical settings, no artificial viscosity) at n particles
    across the column width L: the worst front error against the mean of the two numerical
    solutions of tests/validation/data/dam_break_front.csv (Koshizuka & Oka's MPS, an SPH solution
    after Violeau 2012) for T in [0.5, 2.7]; the front is the leading particle (droplets more than
    3 spacings ahead skipped) plus half a spacing. The experiment lags them by 10-19 %."""
    name, label = "dam_break", "water dam break, front vs the numerical references, T in [0.5, 2.7]"
    config = "dam_break_water.yaml"
    resolutions = [20, 30, 40]  # particles across the column width L
    metric = "worst front error vs the mean of MPS and SPH references (%)"
    options = ["summation", "shifting", "fixed_dt"]
    target = 3.0  # %, the issue's

    def scene(self, n, kernel, opts):
        sc = load("dam_break_water.yaml")
        L = 0.146
        s = L / n
        col, tank = sc["bodies"]
        col["lattice"]["spacing"] = s
        w = 3 * s
        tank["shape"] = {"type": "box", "lo": [-w, -w], "hi": [4 * L + w, 0.40],
                         "exclude": [{"type": "box", "lo": [0, 0], "hi": [4 * L, 0.5]}]}
        tank["lattice"] = {"type": "square", "spacing": s, "origin": [-w, -w]}
        sc["domain"]["lo"] = [-w - 0.05 * s, -w - 0.05 * s]
        sc["domain"]["hi"] = [4 * L + w + 0.05 * s, 0.7]
        set_kernel(sc, kernel, s)
        sc["time"]["end_time"] = 0.236  # T = 2.74
        sc["output"] = {"every_time": 0.005, "thermo_every": 100}
        apply_options(sc, opts, 0.5 * 0.1 * s / (20.0 + 3.4))  # half the CFL bound at the top speed
        self.s = s
        return sc

    def error(self, out, n):
        L, g = 0.146, 9.81
        worst = 0.0
        for t, x, d in frames(out):
            T = t * math.sqrt(2 * g / L)
            if T < 0.5 - 1e-9 or T > 2.7 + 1e-9:
                continue
            front = dam_break_front(x[d["phase"] == 0, 0], self.s)
            worst = max(worst, abs(front / L / dam_break_reference(T) - 1.0))
        return 100.0 * worst


class Gallium:
    """configs/gallium_melting.yaml (Gau & Viskanta 1986) at n particles across the cavity's width,
    to tau = 0.07: the melted fraction against the 2D simulation of Blais & Ilinca (2018)."""
    name, label = "gallium", "gallium melting (Gau & Viskanta), tau <= 0.07"
    config = "gallium_melting.yaml"
    resolutions = [14, 21, 28]  # particles across W; H = 5/7 W
    kernels = ["rk1"]  # the scene's: the flow turning at floor and lid needs the corrected gradient
    metric = "worst melted-fraction error vs Blais & Ilinca for 0.005 <= tau <= 0.07 (%)"
    options = ["no_shifting"]
    target = 10.0  # %, issue 19
    ste = 381.5 * 8.22 / 80160.0

    def scene(self, n, kernel, opts):
        sc = load("gallium_melting.yaml")
        s, H = 1.0 / n, 5.0 / 7.0
        w = 3 * s
        sc["domain"]["lo"] = [-w - 0.5 * s, -w - 0.5 * s]
        sc["domain"]["hi"] = [1 + w + 0.5 * s, H + w + 0.5 * s]
        shapes = [(0, 0, 1, H), (-w, -w, 0, H + w), (1, -w, 1 + w, H + w), (0, -w, 1, 0), (0, H, 1, H + w)]
        for b, (x0, y0, x1, y1) in zip(sc["bodies"], shapes):
            b["shape"] = {"type": "box", "lo": [x0, y0], "hi": [x1, y1]}
            b["lattice"]["spacing"] = s
        set_kernel(sc, kernel, s)
        sc["time"]["end_time"] = 0.07 / self.ste
        sc["output"] = {"every_time": sc["time"]["end_time"], "thermo_every": 20}
        apply_options(sc, opts, 0.0)
        return sc

    def error(self, out, n):
        data = os.path.join(ROOT, "tests", "validation", "data", "gallium_melting.csv")
        ref = [(float(r[1]), float(r[2])) for r in csv.reader(line for line in open(data) if not line.startswith("#"))
               if r and r[0] == "melt_fraction_blais_ilinca_2018"]
        th = thermo(out)
        first = frames(out)[0][2]
        share = float(np.mean(first["material"] == 0))  # every particle has the same mass
        melted = th["liquid_mass"] / (share * th["mass"][0])
        tau = self.ste * th["time"]
        return 100.0 * max(abs(np.interp(t, tau, melted) / v - 1.0) for t, v in ref if 0.005 <= t <= 0.07)


class OscillatingDrop:
    """configs/drop_oscillation.yaml: a drop of radius 30 in its n = 2 capillary mode, resolved by n
    particles per radius, against omega^2 = 6 sigma / (rho R^3) of the radius of its volume: the
    period from the zero crossings of the quadrupole moment (frames every T / 60, two periods)."""
    name, label = "drop_oscillation", "oscillating drop, n = 2, radius 30, two periods"
    resolutions = [20, 30, 40]  # particles per radius
    kernels = ["quintic", "wendland_c4"]  # surface_tension refuses the rk kernels
    metric = "period error vs omega^2 = 6 sigma / (rho R^3) (%)"
    options = ["summation", "shifting", "fixed_dt"]
    target = 3.0  # %, the acceptance of the oscillating drop
    R0 = 30.0

    def scene(self, n, kernel, opts):
        sc = load("drop_oscillation.yaml")
        s = self.R0 / n
        b = sc["bodies"][0]
        b["lattice"] = {"type": "hex", "number_density": 1.0 / (s * s)}
        b["mass"] = s * s
        T0 = 2 * math.pi / math.sqrt(6.0 / self.R0 ** 3)
        set_kernel(sc, kernel, s)
        sc["time"]["dt"] = 0.1 * s
        sc["time"]["end_time"] = 2.2 * T0
        sc["output"] = {"every_time": T0 / 60.0, "thermo_every": 100, "fields": ["velocity", "density"]}
        # The capillary bound at the spacing s: 0.25 sqrt(rho s^3 / (2 pi sigma)); half of it.
        apply_options(sc, opts, 0.125 * math.sqrt(s ** 3 / (2 * math.pi)))
        return sc

    def error(self, out, n):
        fr = frames(out)
        volume = np.sum(1.0 / fr[0][2]["density"]) * (self.R0 / n) ** 2  # m / rho, m = s^2
        R = math.sqrt(volume / math.pi)
        t = np.array([f[0] for f in fr])
        q = []
        for _, x, _ in fr:
            d = x[:, :2] - x[:, :2].mean(axis=0)
            q.append(np.sum(d[:, 0] ** 2 - d[:, 1] ** 2) / np.sum(d ** 2))
        q = np.array(q)
        k = np.nonzero((q[:-1] * q[1:] < 0) & (t[:-1] > 1.0))[0]
        zeros = t[k] + (t[k + 1] - t[k]) * q[k] / (q[k] - q[k + 1])
        period = 0.5 * (zeros[2] - zeros[0] + zeros[3] - zeros[1])
        return 100.0 * abs(period / (2 * math.pi / math.sqrt(6.0 / R ** 3)) - 1.0)


class OxidisedDrop:
    """configs/oxidised_drop.yaml (a drop of radius 12 in an oxide skin on a plate, to t = 1000) at n
    particles per radius: the final height of its top over the start, against a run at 20 per
    radius (no exact solution: self-convergence). The skin is kept physically the same: its
    depth (thickness) stays 1.5 and k stays (a triangulated spring network in 2D has a modulus
    proportional to k whatever its spacing, so the skin's tension at a strain goes as k times its
    thickness); the bond cutoff scales with the spacing."""
    name, label = "oxidised_drop", "oxidised drop on a plate, t = 1000"
    resolutions = [10, 12, 16]  # particles per radius; depth 1.5 must stay under the support 3 s
    kernels = ["quintic", "wendland_c4"]
    metric = "final height / start height vs the run at 20 per radius (% of it)"
    options = ["shifting", "fixed_dt"]
    target = 2.0  # %
    R0, reference = 12.0, None

    def scene(self, n, kernel, opts):
        sc = load("oxidised_drop.yaml")
        s = self.R0 / n
        drop, plate = sc["bodies"]
        drop["lattice"] = {"type": "hex", "number_density": 1.0 / (s * s)}
        drop["mass"] = s * s
        drop["shape"]["center"] = [0.0, self.R0 + 0.6 * s]
        plate["lattice"] = {"type": "square", "spacing": s, "origin": [-60.0, -3.0], "offset": 0.5}
        plate["mass"] = s * s
        skin = sc["effects"]["oxide_skin"]
        skin["cutoff"] *= s
        set_kernel(sc, kernel, s)
        sc["time"]["dt"] = 0.1 * s
        sc["output"] = {"every_time": 1000.0, "thermo_every": 1000}
        apply_options(sc, opts, 0.5 * 0.1 * math.sqrt(s * s / skin["stiffness"]))  # half the spring bound
        return sc

    def height_ratio(self, out):
        t, x, d = frames(out)[-1]
        top0 = frames(out)[0][1][frames(out)[0][2]["material"] == 0, 1].max()
        return x[d["material"] == 0, 1].max() / top0

    def error(self, out, n):
        if self.reference is None:
            ref = os.path.join(os.path.dirname(out), "reference_20")
            code, _, _, _ = run_case(self.args.rheo, self.scene(20, "quintic", ()), ref, self.args.threads)
            if code != 0:
                raise RuntimeError("the reference run at 20 per radius failed (exit %d)" % code)
            self.reference = self.height_ratio(ref)
            print("  oxidised drop: reference height ratio at 20 per radius %.4f" % self.reference)
        return 100.0 * abs(self.height_ratio(out) / self.reference - 1.0)


class FilmFlow:
    """configs/film_flow.yaml (a viscous film 20 deep down an incline, hydrostatic pressure 2000
    times the wall shear stress) at n particles across its depth, to t = 600: the worst row-mean
    velocity against Nusselt's half parabola, in % of the surface speed. The rk kernels run without
    `corrected_gradient` (refused with them: their gradients are exact for linear fields already);
    the option `plain_gradient` is the plain pressure sum with the scene's kernel."""
    name, label = "film_flow", "viscous film down an incline, 20 deep, t = 600"
    resolutions = [10, 20, 30]  # particles across the depth
    metric = "worst row |u - u_exact| / U (%)"
    options = ["plain_gradient"]
    target = 3.0  # %
    depth, length, gx, nu = 20.0, 100.0, 2.5e-5, 2.0

    def scene(self, n, kernel, opts):
        sc = load("film_flow.yaml")
        s = self.depth / n
        sc["domain"]["lo"] = [0.0, -3.5 * s]
        film, floor = sc["bodies"]
        for b in (film, floor):
            b["lattice"].update({"spacing": s, "origin": [0.0, 0.0], "offset": 0.5})
        floor["mass"] = s * s  # the film's masses follow its hydrostatic density (the scene's start)
        floor["shape"]["lo"] = [0.0, -3 * s]
        if kernel.startswith("rk"):
            sc["effects"]["pressure"]["corrected_gradient"] = False
        set_kernel(sc, kernel, s)
        sc["time"]["dt"] = 0.1 * s
        sc["time"]["end_time"] = 600.0
        sc["output"] = {"every_time": 600.0, "thermo_every": 1000}
        apply_options(sc, opts, 0.05 * s)
        self.s = s
        return sc

    def error(self, out, n):
        t, x, d = frames(out)[-1]
        s, U = self.depth / n, self.gx * self.depth ** 2 / (2 * self.nu)
        fluid = d["phase"] == 0
        y, u = x[fluid, 1], d["velocity"][fluid, 0]
        rows = np.clip(np.floor(y / s).astype(int), 0, n - 1)
        worst = 0.0
        for r in range(n):
            yc = (r + 0.5) * s
            exact = self.gx / self.nu * (self.depth * yc - 0.5 * yc * yc)
            worst = max(worst, abs(u[rows == r].mean() - exact) / U)
        return 100.0 * worst


SPACING_LADDERS = ("stefan", "surface_flux")  # ladders given as spacings, reported as 1 / spacing
PROBLEMS = [TaylorGreen(), Beltrami3D(), Poiseuille(), Stefan(), SurfaceFlux(), DamBreak(), Gallium(), OscillatingDrop(), OxidisedDrop(),
            FilmFlow()]


def study(args):
    rows = []
    csv_path = os.path.join(args.out, "study.csv")
    for prob in PROBLEMS:
        if args.only and prob.name not in args.only:
            continue
        prob.args = args  # a problem with a reference run of its own runs it with these
        res = prob.resolutions[:2] if args.quick else prob.resolutions
        kernels = getattr(prob, "kernels", KERNELS)
        cases = [(n, k, ()) for n in res for k in kernels]
        mid = res[len(res) // 2] if not args.quick else res[-1]
        default_kernel = load(getattr(prob, "config", prob.name + ".yaml"))["kernel"]["type"]
        cases += [(mid, default_kernel, (o,)) for o in prob.options]
        for n, kernel, opts in cases:
            tag = "%s_%s_%s%s" % (prob.name, str(n).replace(".", "p"), kernel, "".join("_" + o for o in opts))
            out = os.path.join(args.out, prob.name, tag)
            sc = prob.scene(n, kernel, opts)
            code, wall, rate, rss = run_case(args.rheo, sc, out, args.threads)
            err, extra = float("nan"), {}
            if code == 0:
                try:
                    err = prob.error(out, n)
                    if isinstance(err, tuple):
                        err, extra = err
                except Exception as e:  # a run that finished but cannot be measured
                    print("  could not measure %s: %s" % (tag, e))
            resolution = (1.0 / n) if prob.name in SPACING_LADDERS else n
            th = thermo(out) if os.path.exists(os.path.join(out, "thermo.csv")) else None
            particles = int(th["particles"][0]) if th is not None else 0
            steps = int(th["step"][-1]) if th is not None else 0
            row = dict(problem=prob.name, resolution=resolution, kernel=kernel, options="+".join(opts) or "scene",
                       exit_code=code, error=err, error_l2=extra.get("error_l2", float("nan")), wall_s=wall, mps=rate,
                       peak_mb=rss, particles=particles, steps=steps)
            rows.append(row)
            print("%-48s exit %d  error %8.3f  wall %7.1f s  %.3f Mps/s  %.0f MB" % (tag, code, err, wall, rate, rss),
                  flush=True)
            if not args.keep:
                for sub in ("frames", "checkpoints"):
                    shutil.rmtree(os.path.join(out, sub), ignore_errors=True)
    if args.only and os.path.exists(csv_path):  # keep the other problems' rows
        kept = [r for r in csv.DictReader(open(csv_path)) if r["problem"] not in args.only]
        rows = kept + rows
        rows.sort(key=lambda r: [p.name for p in PROBLEMS].index(r["problem"]))
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[-1]), restval="nan")
        w.writeheader()
        w.writerows(rows)
    return csv_path


def effect_costs(args):
    """Stage timers of the main melt scene, the bonded ice drop, the fluid-only dam break, a radiating
    melt, the cavity, an anchored solid melting with a temperature-dependent viscosity, the 3D
    melt, and a drop under surface tension."""
    out = {}
    for name, sets in (("melt.yaml", ["time.end_time=0.5"]), ("ice_drop.yaml", ["time.steps=3000"]),
                       ("dam_break.yaml", ["time.steps=1500"]),
                       ("stability/radiating_splash.yaml", ["time.steps=1500"]),
                       ("cavity_convection.yaml", ["time.end_time=0.03"]),
                       ("stability/melting_wall.yaml", ["time.steps=3000"]), ("melt_3d.yaml", ["time.end_time=0.1"]),
                       ("drop_oscillation.yaml", ["time.end_time=200"]), ("oxidised_drop.yaml", ["time.end_time=200"])):
        d = os.path.join(args.out, "costs", name.split(".")[0])
        cmd = [args.rheo, "run", os.path.join(ROOT, "configs", name), "-o", d, "--force", "-q", "--no-progress",
               "--threads", str(args.threads)]
        for s in sets:
            cmd += ["--set", s]
        cmd += ["--set", "output.checkpoint.at_end=false"]
        subprocess.run(cmd, check=True)
        lines = open(os.path.join(d, "log.txt")).read().splitlines()
        # Per step: the `setup` row (first neighbour build and forces) is left out.
        stages, ps = [row for row in stage_rows(lines) if row[0] != "setup"], 0
        for line in lines:
            m = re.search(r"(\d+) particle-steps, ([0-9.]+) M", line)
            if m:
                ps, rate = int(m.group(1)), float(m.group(2))
        out[name] = (stages, ps, rate)
    return out


def build_comparison(args, runs=3):
    """Fluid-only dam break: the full build against one without heat and solids compiled in."""
    fluid_only = os.path.join(ROOT, "build-fluid-only")
    if not os.path.exists(os.path.join(fluid_only, "CMakeCache.txt")):
        subprocess.run(["cmake", "-S", ROOT, "-B", fluid_only, "-DCMAKE_BUILD_TYPE=Release", "-DBUILD_TESTING=OFF",
                        "-DRHEO_WITH_THERMAL_SOLIDS=OFF"], check=True, stdout=subprocess.DEVNULL)
    if True:  # incremental: the fluid-only build follows the sources
        subprocess.run(["cmake", "--build", fluid_only, "--target", "rheo", "-j", str(os.cpu_count())], check=True,
                       stdout=subprocess.DEVNULL)
    rates = {"full build": [], "fluid-only build": []}
    for k in range(runs):  # alternate, so drifts of the machine hit both alike
        for name, exe in (("full build", args.rheo), ("fluid-only build", os.path.join(fluid_only, "rheo"))):
            d = os.path.join(args.out, "costs", "build_%s_%d" % (name.split()[0], k))
            subprocess.run([exe, "run", os.path.join(ROOT, "configs", "dam_break.yaml"), "-o", d, "--force", "-q",
                            "--no-progress", "--threads", str(args.threads), "--set", "time.steps=1500",
                            "--set", "output.checkpoint.at_end=false"], check=True)
            for line in open(os.path.join(d, "log.txt")):
                m = re.search(r"([0-9.]+) M particle-steps/s", line)
                if m:
                    rates[name].append(float(m.group(1)))
    return rates


# ---- report ------------------------------------------------------------------------------------
def read_rows(path):
    rows = list(csv.DictReader(open(path)))
    for r in rows:
        for k in ("resolution", "error", "wall_s", "mps", "peak_mb"):
            r[k] = float(r[k])
        r["error_l2"] = float(r.get("error_l2") or "nan")
        for k in ("exit_code", "particles", "steps"):
            r[k] = int(r[k])
    return rows


def pareto(points):
    """Indices of the points not beaten in both wall time and error."""
    idx = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], float("inf")
    for i in idx:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def order(rows, key="error"):
    """Observed convergence order: minus the least-squares slope of ln error against ln resolution,
    with the fit's residual (root mean square of the ln-error residuals; 0.1 means the points lie
    about 10 % off the fitted power law) and the number of points; nan with fewer than three."""
    ok = [r for r in rows if r["exit_code"] == 0 and r[key] > 0 and math.isfinite(r[key])]
    if len(ok) < 3:
        return float("nan"), float("nan"), len(ok)
    x, y = np.log([r["resolution"] for r in ok]), np.log([r[key] for r in ok])
    slope, icpt = np.polyfit(x, y, 1)
    return -slope, float(np.sqrt(np.mean((y - (slope * x + icpt)) ** 2))), len(ok)


def order_text(o):
    p, res, n = o
    return "%.2f (residual %.2f, %d points)" % (p, res, n) if math.isfinite(p) else "not fitted (%d points)" % n


def report(args, csv_path, costs, builds=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = read_rows(csv_path)
    img_dir = os.path.join(args.docs_dir, "images")
    os.makedirs(img_dir, exist_ok=True)
    md = []
    cpu = cpu_model()
    md.append("# What accuracy costs in time\n")
    md.append("Generated by `/usr/bin/python3 postprocess/accuracy_cost.py` on %s (%s, %d cores, %s threads per run), %s. "
              "Do not edit by hand: rerun the command.\n" % (platform.node(), cpu, os.cpu_count(), args.threads,
                                                            time.strftime("%Y-%m-%d")))
    md.append("Every run is one `rheo run` of a scene derived from `configs/` (the derived scenes are in "
              "`postprocess/accuracy_cost.py`): a ladder of resolutions for each kernel at the scene's options, "
              "then, at the middle resolution and the scene's kernel, one option changed at a time. Wall time is the "
              "run's own `total (wall)`, so it excludes start-up; peak memory is the process's maximum resident set. "
              "A failed run (exit code 3: the health check stopped it) has no error.\n")
    for prob in PROBLEMS:
        pr = [r for r in rows if r["problem"] == prob.name]
        if not pr:
            continue
        md.append("## %s\n" % prob.label)
        md.append("Error: %s. Target: %s.\n" % (
            prob.metric, "half the run's spacing" if prob.name == "stefan" else "%g" % prob.target))
        l2 = any(math.isfinite(r["error_l2"]) for r in pr)
        md.append("| resolution | kernel | options | error |%s wall s | M particle-steps/s | peak MB | particles | steps |" % (
            " L2 error |" if l2 else ""))
        md.append("|---|---|---|---|" + ("---|" if l2 else "") + "---|---|---|---|---|")
        for r in pr:
            err = "failed (exit %d)" % r["exit_code"] if r["exit_code"] else "%.3g" % r["error"]
            if l2:
                err += " | " + ("%.3g" % r["error_l2"] if not r["exit_code"] else "")
            md.append("| %g | %s | %s | %s | %.1f | %.3f | %.0f | %d | %d |" % (
                r["resolution"], r["kernel"], r["options"], err, r["wall_s"], r["mps"], r["peak_mb"], r["particles"],
                r["steps"]))
        md.append("")
        ladder = [r for r in pr if r["options"] == "scene"]
        kernels = sorted(set(r["kernel"] for r in ladder), key=KERNELS.index)
        orders = {k: order([r for r in ladder if r["kernel"] == k]) for k in kernels}
        md.append("Observed convergence order (minus the least-squares slope of ln error against ln resolution, over "
                  "the ladder's %d resolutions; the residual is the root mean square of the fit's ln-error residuals): " %
                  len(set(r["resolution"] for r in ladder)) + "; ".join(
                      "%s %s" % (k, order_text(orders[k])) for k in kernels) + ".\n")
        if l2:
            o2 = {k: order([r for r in ladder if r["kernel"] == k], "error_l2") for k in kernels}
            md.append("The same for the L2 error: " + "; ".join("%s %s" % (k, order_text(o2[k])) for k in kernels) + ".\n")
        finest = max(r["resolution"] for r in ladder)
        base = [r["mps"] for r in ladder if r["resolution"] == finest and r["kernel"] == "quintic"]
        if base and len(kernels) > 2:
            md.append("Time per particle-step relative to quintic at resolution %g: " % finest + ", ".join(
                "%s %.2f" % (r["kernel"], base[0] / r["mps"]) for r in ladder
                if r["resolution"] == finest and r["kernel"] != "quintic" and r["mps"] > 0) + ".\n")
        good = [r for r in pr if r["exit_code"] == 0 and math.isfinite(r["error"])]
        pts = [(r["wall_s"], r["error"]) for r in good]
        front = [good[i] for i in pareto(pts)]
        md.append("Pareto front (no other run is both faster and more accurate): " +
                  "; ".join("%s %s at %g (%.3g in %.1f s)" % (r["kernel"], r["options"], r["resolution"], r["error"],
                                                           r["wall_s"]) for r in front) + ".\n")
        meets = getattr(prob, "meets", lambda r: r["error"] <= prob.target)
        meet = [r for r in good if meets(r)]
        if meet:
            best = min(meet, key=lambda r: r["wall_s"])
            md.append("Cheapest run within the target: **%s, %s, resolution %g: error %.3g in %.1f s**.\n" % (
                best["kernel"], best["options"], best["resolution"], best["error"], best["wall_s"]))
        else:
            md.append("No run of this ladder reaches the target.\n")
        # plots
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        markers = {"scene": "o", "summation": "s", "no_shifting": "^", "shifting": "v", "adaptive": "D", "fixed_dt": "x",
                   "uniform_start": "*", "plain_gradient": "P"}
        for k in kernels:
            kr = [r for r in good if r["kernel"] == k]
            for opt in sorted(set(r["options"] for r in kr)):
                sel = [r for r in kr if r["options"] == opt]
                ax[0].scatter([r["wall_s"] for r in sel], [r["error"] for r in sel], marker=markers.get(opt, "o"),
                              label="%s%s" % (k, "" if opt == "scene" else " " + opt))
            lad = sorted([r for r in ladder if r["kernel"] == k and r["exit_code"] == 0 and math.isfinite(r["error"])],
                         key=lambda r: r["resolution"])
            if lad:
                ax[1].plot([r["resolution"] for r in lad], [r["error"] for r in lad], "o-",
                           label="%s (order %.2f)" % (k, orders[k][0]))
        fr = sorted(front, key=lambda r: r["wall_s"])
        ax[0].plot([r["wall_s"] for r in fr], [r["error"] for r in fr], "k--", lw=1, label="Pareto front")
        ax[0].axhline(prob.target, color="grey", lw=0.8, ls=":")
        ax[1].axhline(prob.target, color="grey", lw=0.8, ls=":")
        for a in ax:
            a.set_xscale("log")
            a.set_yscale("log")
            a.set_ylabel(prob.metric)
            a.grid(True, which="both", alpha=0.3)
        ax[0].set_xlabel("wall time (s)")
        ax[1].set_xlabel("resolution" + (" (1 / spacing)" if prob.name in SPACING_LADDERS else " (particles across)"))
        ax[0].legend(fontsize=6, ncol=2)
        ax[1].legend(fontsize=7)
        fig.suptitle(prob.label)
        fig.tight_layout()
        png = os.path.join(img_dir, "accuracy_cost_%s.png" % prob.name)
        fig.savefig(png, dpi=90)
        plt.close(fig)
        md.append("![%s](images/%s)\n" % (prob.name, os.path.basename(png)))
    if costs:
        md.append("## What each effect costs\n")
        md.append("Stage timers (`log.txt`) of the main scene `configs/melt.yaml` (to t = 0.5: an anchored ice block "
                  "melting in a buoyant water bath over a freezing floor: fluid, walls, shifting, conduction with "
                  "held walls, phase change, buoyancy, gravity taken off by a body force), of "
                  "`configs/ice_drop.yaml` (3000 steps: fluid, heat, phase change, bonds, "
                  "contact, surface detection, shifting), of `configs/dam_break.yaml` (1500 steps, fluid only), of "
                  "`configs/stability/radiating_splash.yaml` (1500 steps: fluid, conduction, heat through the free "
                  "surface) and of `configs/cavity_convection.yaml` (to t = 0.03: fluid with RK1 and shifting, "
                  "conduction, buoyancy) and of `configs/stability/melting_wall.yaml` (3000 steps: an anchored solid "
                  "melting into a buoyant melt whose viscosity is Arrhenius with a mushy zone, conduction with the "
                  "held walls mirrored) and of `configs/melt_3d.yaml` (to t = 0.1, about 280 steps: the same physics as "
                  "`ice_in_water.yaml` in 3D, 110 592 particles) and of `configs/drop_oscillation.yaml` (to t = 200: "
                  "fluid, surface detection, surface tension) and of `configs/oxidised_drop.yaml` (to t = 200: fluid, walls, "
                  "surface detection, gravity, an oxide skin), in microseconds per particle-step. A stage that "
                  "is not in a scene does not appear in its table: it is not run, and its fields are not allocated "
                  "(`Engine.SceneWithoutEffectsDriftsAndAllocatesNothingElse`, and the no-thermal-fields test).\n")
        names = []
        for stages, _, _ in costs.values():
            for n, _ in stages:
                if n not in names:
                    names.append(n)
        hdr = list(costs)
        md.append("| stage | " + " | ".join(hdr) + " |")
        md.append("|---|" + "---|" * len(hdr))
        for n in names:
            cells = []
            for h in hdr:
                stages, ps, _ = costs[h]
                v = dict(stages).get(n)
                cells.append("%.3f" % (1e6 * v / ps) if v is not None else "not run")
            md.append("| %s | %s |" % (n, " | ".join(cells)))
        md.append("| **M particle-steps/s** | " + " | ".join("%.3f" % costs[h][2] for h in hdr) + " |\n")
    if builds:
        full, lean = builds["full build"], builds["fluid-only build"]
        md.append("**An effect a scene does not list costs nothing.** `configs/dam_break.yaml` (fluid only), 1500 "
                  "steps, %d runs each, alternating, with the full build and with a build that has no heat or solid "
                  "code compiled in (`cmake -DRHEO_WITH_THERMAL_SOLIDS=OFF`, in `build-fluid-only/`):\n" % len(full))
        md.append("| build | M particle-steps/s (each run) | median |")
        md.append("|---|---|---|")
        for name, v in builds.items():
            md.append("| %s | %s | %.3f |" % (name, ", ".join("%.3f" % x for x in v), float(np.median(v))))
        spread = (max(full + lean) - min(full + lean)) / float(np.median(full + lean))
        md.append("\nMedian ratio full / fluid-only: %.3f; the spread of all runs is %.1f %% of the median.\n" % (
            float(np.median(full)) / float(np.median(lean)), 100 * spread))
    path = os.path.join(args.docs_dir, "accuracy-cost.md")
    with open(path, "w") as f:
        f.write("\n".join(md) + "\n")
    print("wrote", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rheo", default=os.path.join(ROOT, "build", "rheo"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "accuracy-cost"))
    ap.add_argument("--docs-dir", default=os.path.join(ROOT, "docs"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="two resolutions per ladder (a smoke test)")
    ap.add_argument("--only", nargs="*", help="problems to run (taylor_green beltrami_3d poiseuille stefan surface_flux dam_break gallium drop_oscillation oxidised_drop film_flow)")
    ap.add_argument("--report-only", action="store_true", help="rewrite the report from OUT/study.csv")
    ap.add_argument("--keep", action="store_true", help="keep the runs' frames")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    csv_path = os.path.join(args.out, "study.csv")
    if not args.report_only:
        csv_path = study(args)
    costs = None if args.quick else effect_costs(args)
    builds = None if args.quick else build_comparison(args)
    report(args, csv_path, costs, builds)


if __name__ == "__main__":
    main()
