#!/usr/bin/python3
"""Performance benchmark (issue 6): one command, one run, results in docs/performance.md.

    scripts/benchmark.sh                                  # set up, install PySPH, run all (about 22 min)
    /usr/bin/python3 postprocess/benchmark.py             # the same, the project already built
    /usr/bin/python3 postprocess/benchmark.py --quick     # small sizes, one repetition (a smoke test)
    /usr/bin/python3 postprocess/benchmark.py --only stages,reference   # some sections

Sections (all measured in this one run, on this machine):
  stages     Google Benchmark (build/tests/rheo_bench) of the neighbour build and each stage, 1 thread.
  reference  the reference scenes of configs/ on one thread, against the per-core figures of the
             reference implementation's example logs (LAMMPS RHEO): several alternating runs, median.
  threads    two threads against one on scenes of 1e5 particles and more.
  scale      time per particle-step and peak memory per particle from 1e4 to 1e6 particles, 2D and 3D.
  pysph      the same scenes in PySPH (postprocess/pysph_compare.py), same particle counts, 2 threads.
  ranks      the MPI build (scripts/setup_mpi.sh) on 2 ranks x 1 thread against 1 rank x 2 threads
             and the serial build, 1e5 and 1e6 particles, and a model of 10^8 particles on up to 1024
             ranks from those costs (postprocess/bench_ranks.py); skipped without build-mpi/rheo.
  contention two 2-thread runs started together against one alone, with the thread governor and
             with --fixed-threads (wall seconds of the whole process); not in the default list
             (it needs the machine to itself): --only contention --docs docs/contention.md

Step times are the solver's own stage timers (the `stage` table at the end of log.txt: the steps,
without start-up, frames and checkpoints); memory is the process's peak resident set (VmHWM).
Writes OUT/benchmark.json (default OUT = out/benchmark) and docs/performance.md. With --only, the
sections measured replace those of the same name in an existing docs file (the others stay, with
the run that made them named in their place).
"""
import argparse
import copy
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import time

import bench_ranks
from rheo_log import cpu_model, stage_rows, summary

try:
    import yaml
except ImportError as e:  # pragma: no cover
    print("benchmark.py needs python3-yaml: %s" % e)
    sys.exit(77)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# Per-core figures of the reference implementation (LAMMPS RHEO example logs, one MPI process; each
# is the rate of a whole run), and the scene of configs/ that matches each, run for all its steps
# as shipped (the ice cubes' melting second half is slower than its start).
REFERENCE = [
    ("dam_break", "dam break", 1.0, 30000),
    ("taylor_green", "Taylor-Green, RK1", 0.26, 10000),
    ("ice_cubes", "ice cubes (heat, phase change, bonds)", 0.29, 30000),
]


def load(name):
    with open(os.path.join(ROOT, "configs", name + ".yaml")) as f:
        return yaml.safe_load(f)


def quiet_output(scene, steps):
    """No frames or checkpoints beyond the unavoidable first frame: the runs measure the steps."""
    scene = copy.deepcopy(scene)
    scene.setdefault("time", {})["steps"] = steps
    scene["time"].pop("end", None)
    out = scene.setdefault("output", {})
    out["every_steps"] = 10 ** 9
    out.pop("every_time", None)
    out["thermo_every"] = 10 ** 6
    out["checkpoint"] = {"at_end": False, "every_wall": 10 ** 6}
    return scene


def run(rheo, scene, outdir, threads):
    """Runs a scene; returns a dict with particles, steps, stage seconds, M particle-steps/s
    (from the stage time), pairs per particle, peak MB."""
    os.makedirs(outdir, exist_ok=True)
    path = os.path.join(outdir, "scene.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scene, f, sort_keys=False)
    proc = subprocess.run([rheo, "run", path, "-o", outdir, "--force", "-q", "--no-progress",
                           "--threads", str(threads)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        raise RuntimeError("rheo failed (%d) on %s: %s" % (proc.returncode, path, proc.stderr[-2000:]))
    log = open(os.path.join(outdir, "log.txt")).read()
    res = {"threads": threads}
    m = re.search(r"(\d)D, (\d+) particles", log)
    res["dim"], res["particles"] = int(m.group(1)), int(m.group(2))
    table = log[log.rindex("\nstage "):]
    staged = 0.0
    stages = {}
    for name, seconds in stage_rows(table.splitlines()[1:]):
        stages[name] = seconds
        if name != "setup":  # the first neighbour build and forces, before step 1
            staged += seconds
    res["stages"] = stages
    res["step_seconds"] = staged
    s = summary(table.splitlines())
    res["steps"] = s["steps"]
    res["mps"] = res["particles"] * res["steps"] / staged / 1e6
    res["neighbours"] = s.get("neighbours", 0.0)
    res["peak_mb"] = s["peak_mb"]
    res["bytes_per_particle"] = res["peak_mb"] * 1e6 / res["particles"]
    return res


# ---- scaled scenes -------------------------------------------------------------------------------
def scale_lengths(node, s):
    """Scales every box corner of the domain and the bodies (lattice spacing stays)."""
    if isinstance(node, dict):
        for k, v in node.items():
            if k in ("lo", "hi") and isinstance(v, list):
                node[k] = [x * s for x in v]
            else:
                scale_lengths(v, s)
    elif isinstance(node, list):
        for v in node:
            scale_lengths(v, s)


def scaled(base, s):
    sc = copy.deepcopy(base)
    scale_lengths(sc["domain"], s)
    for b in sc["bodies"]:
        scale_lengths(b["shape"], s)
    # The tank's wall stays three spacings thick: its inner box grows, its outer box grows with it.
    for b in sc["bodies"]:
        if b.get("phase") == "solid":
            inner = b["shape"]["exclude"][0]
            thick = 3.0
            b["shape"]["lo"] = [x - thick for x in inner["lo"]]
            b["shape"]["hi"] = [b["shape"]["hi"][k] if k == 1 else inner["hi"][k] + thick
                                for k in range(len(inner["hi"]))]
            if "origin" in b.get("lattice", {}):
                b["lattice"]["origin"] = list(b["shape"]["lo"])
            sc["domain"]["lo"] = list(b["shape"]["lo"])
            sc["domain"]["hi"] = [max(sc["domain"]["hi"][k], b["shape"]["hi"][k]) for k in range(len(inner["hi"]))]
    return sc


def count(rheo, scene, outdir):
    """Particle count of a scene, from `rheo check`."""
    os.makedirs(outdir, exist_ok=True)
    path = os.path.join(outdir, "check.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scene, f, sort_keys=False)
    out = subprocess.run([rheo, "check", path], capture_output=True, text=True, check=True).stdout
    return int(re.search(r"^particles\s+(\d+)", out, re.M).group(1))


def count_body(rheo, scene, body):
    """Particles of one body of a scene, from `rheo check` (its per-body lines)."""
    with open(os.path.join(os.path.dirname(rheo) or ".", ".count_body.yaml"), "w") as f:
        yaml.safe_dump(scene, f, sort_keys=False)
    out = subprocess.run([rheo, "check", f.name], capture_output=True, text=True, check=True).stdout
    os.remove(f.name)
    material = next(b["material"] for b in scene["bodies"] if b["name"] == body)
    m = re.search(r"^\s+%s\s+(\d+)\s*$" % re.escape(material), out, re.M)
    return int(m.group(1)) if m else 0


def scene_for(rheo, base, dim, target, outdir):
    """The base scene scaled so that it has about `target` particles (within a few %)."""
    s = 1.0
    for _ in range(4):
        n = count(rheo, scaled(base, s), outdir)
        if abs(n / target - 1.0) < 0.03:
            break
        s *= (target / n) ** (1.0 / dim)
    return scaled(base, s)


# ---- sections ------------------------------------------------------------------------------------
def section_stages(args, result):
    bench = args.bench
    out = os.path.join(args.out, "stages.json")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    cmd = [bench, "--benchmark_format=console", "--benchmark_out=" + out, "--benchmark_out_format=json",
           "--benchmark_min_time=%s" % ("0.05" if args.quick else "0.5")]
    if not args.quick:
        cmd += ["--benchmark_repetitions=3", "--benchmark_report_aggregates_only=true"]
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL)
    data = json.load(open(out))
    rows = []
    for b in data["benchmarks"]:
        if args.quick or b.get("aggregate_name") == "median":
            name = b.get("run_name", b["name"])
            rows.append({"name": name, "us": b["real_time"] if b["time_unit"] == "us" else b["real_time"] / 1e3,
                         "items_per_second": b.get("items_per_second", 0.0), "pairs_per_second": b.get("pairs/s", 0.0),
                         "particles": b.get("particles", 0.0)})
    result["stages"] = rows
    result["benchmark_context"] = {k: data["context"].get(k) for k in ("library_build_type", "num_cpus", "mhz_per_cpu")}


def section_reference(args, result):
    """With --baseline OLD: the old binary runs each scene right after the new one, and each row
    also gets the old median and new / old (the check that a change costs no speed)."""
    reps = 1 if args.quick else args.reps
    runs = {name: [] for name, *_ in REFERENCE}
    base = {name: [] for name, *_ in REFERENCE}
    for r in range(reps):  # alternating scenes, so slow phases of the machine hit all of them
        for name, _, _, steps in REFERENCE:
            steps = steps // 100 if args.quick else steps
            res = run(args.rheo, quiet_output(load(name), steps), os.path.join(args.out, "reference", name), 1)
            runs[name].append(res)
            if args.baseline:
                base[name].append(run(args.baseline, quiet_output(load(name), steps),
                                      os.path.join(args.out, "reference_baseline", name), 1))
    rows = []
    for name, label, ref, _ in REFERENCE:
        mps = [x["mps"] for x in runs[name]]
        med = statistics.median(mps)
        row = {"scene": name, "label": label, "particles": runs[name][0]["particles"],
               "steps": runs[name][0]["steps"], "runs": mps, "median": med, "reference": ref,
               "ratio": med / ref, "neighbours": runs[name][0]["neighbours"]}
        if args.baseline:
            old = [x["mps"] for x in base[name]]
            row.update({"baseline_runs": old, "baseline_median": statistics.median(old),
                        "vs_baseline": med / statistics.median(old)})
            print("reference %s: new %s, old %s M particle-steps/s; median new / old %.3f" % (
                name, ", ".join("%.3f" % x for x in mps), ", ".join("%.3f" % x for x in old), row["vs_baseline"]),
                flush=True)
        rows.append(row)
    result["reference"] = rows
    if args.baseline:
        result["reference_baseline"] = subprocess.run([args.baseline, "--version"], stdout=subprocess.PIPE,
                                                      stderr=subprocess.STDOUT, text=True).stdout.strip()


def scale_ladder(args):
    sizes = [1e4, 1e5] if args.quick else [1e4, 1e5, 1e6]
    ladders = []
    for dim, name in ((2, "dam_break"), (3, "dam_break_3d")):
        base = load(name)
        for n in sizes:
            ladders.append((dim, name, n, scene_for(args.rheo, base, dim, n, os.path.join(args.out, "probe"))))
    return ladders


def fluid_box(dim, n):
    """A periodic box of the dam breaks' fluid (continuity with diffusion, pressure, viscosity,
    artificial viscosity; no walls, no gravity), about n particles on a square or cubic lattice of
    spacing 1, kernel support 3, stirred by a divergence-free shear flow of amplitude 0.05 (Mach
    0.05): every particle is fluid at every size, so its time per particle-step shows what size
    alone costs. (The scaled dam breaks are mostly wall particles at 1e4 and mostly fluid at 1e6.)"""
    base = load("dam_break" if dim == 2 else "dam_break_3d")
    side = max(8, int(round(n ** (1.0 / dim))))
    water = copy.deepcopy(base["materials"]["water"])
    axes = ["x", "y", "z"][:dim]
    # u_a depends on the next axis only: divergence-free.
    velocity = ["0.05 * sin(2 * pi * %s / %d)" % (axes[(a + 1) % dim], side) for a in range(dim)]
    effects = {k: copy.deepcopy(v) for k, v in base["effects"].items() if k not in ("walls", "gravity")}
    return {
        "title": "Periodic fluid box, %dD, %d^%d particles (benchmark ladder)" % (dim, side, dim),
        "dimension": dim,
        "domain": {"lo": [0.0] * dim, "hi": [float(side)] * dim, "boundary": ["periodic"] * dim},
        "kernel": {"type": "quintic", "support_radius": 3.0},
        "materials": {"water": water},
        "bodies": [{"name": "fluid", "material": "water",
                    "shape": {"type": "box", "lo": [0.0] * dim, "hi": [float(side)] * dim},
                    "lattice": {"type": "square" if dim == 2 else "cubic", "spacing": 1.0, "offset": 0.5},
                    "velocity": {"expression": velocity}}],
        "effects": effects,
        "time": {"dt": 0.1, "steps": 100},
        "output": {"every_steps": 100},
    }


def box_ladder(args):
    sizes = [1e4, 1e5] if args.quick else [1e4, 1e5, 1e6]
    return [(dim, "fluid_box" if dim == 2 else "fluid_box_3d", n, fluid_box(dim, n)) for dim in (2, 3) for n in sizes]


def steps_for(n, dim, quick):
    budget = 2e6 if quick else (3e7 if dim == 2 else 1.5e7)  # particle-steps per run
    return int(max(5, min(400, budget / n)))


def section_scale(args, result):
    rows = []
    for dim, name, n, sc in scale_ladder(args) + box_ladder(args):
        steps = steps_for(n, dim, args.quick)
        res = run(args.rheo, quiet_output(sc, steps), os.path.join(args.out, "scale", "%s_%d" % (name, n)), 2)
        fluid = sum(count_body(args.rheo, sc, b["name"]) for b in sc["bodies"] if b.get("phase", "fluid") == "fluid")
        res.update({"scene": name, "target": n, "us_per_particle_step": 1e6 / (res["mps"] * 1e6),
                    "fluid_fraction": fluid / res["particles"]})
        rows.append(res)
        print("  scale %dD %8d particles: %.3f us/particle-step, %.0f B/particle" %
              (dim, res["particles"], res["us_per_particle_step"], res["bytes_per_particle"]), flush=True)
    result["scale"] = rows


def section_threads(args, result):
    rows = []
    targets = [1e5] if args.quick else [1e5, 1e6]
    for dim, name, n, sc in scale_ladder(args):
        if n not in targets:
            continue
        steps = steps_for(n, dim, args.quick)
        # Paired runs, the order alternating between rounds (1-2, 2-1, 1-2): the host's speed
        # drifts by tens of % within minutes, so each round's ratio is taken on neighbouring
        # runs and the speed-up is the median of those ratios.
        one, two, ratios = [], [], []
        for r in range(1 if args.quick else args.reps):
            order = (1, 2) if r % 2 == 0 else (2, 1)
            got = {}
            for threads in order:
                got[threads] = run(args.rheo, quiet_output(sc, steps),
                                   os.path.join(args.out, "threads", "%s_%d_%d" % (name, n, threads)), threads)
            one.append(got[1])
            two.append(got[2])
            ratios.append(got[1]["step_seconds"] / got[2]["step_seconds"])
        t1 = statistics.median(x["step_seconds"] for x in one)
        t2 = statistics.median(x["step_seconds"] for x in two)
        speedup = statistics.median(ratios)
        rows.append({"scene": name, "dim": dim, "particles": one[0]["particles"], "steps": steps,
                     "seconds_1": t1, "seconds_2": t2, "speedup": speedup, "round_speedups": ratios})
        print("  threads %s %d particles: %.2f s vs %.2f s, speed-up %.2f (rounds %s)"
              % (name, one[0]["particles"], t1, t2, speedup, ", ".join("%.2f" % x for x in ratios)), flush=True)
    result["threads"] = rows


def section_pysph(args, result):
    script = os.path.join(HERE, "pysph_compare.py")
    if not os.path.exists(script):
        result["pysph"] = {"skipped": "postprocess/pysph_compare.py missing"}
        return
    js = os.path.join(args.out, "pysph.json")
    md = os.path.join(args.out, "pysph.md")
    cmd = [sys.executable, script, "--rheo", args.rheo, "--json", js, "--markdown", md,
           "--out", os.path.join(args.out, "pysph")]
    if args.quick:
        cmd.append("--quick")
    proc = subprocess.run(cmd)
    if proc.returncode == 77:
        result["pysph"] = {"skipped": "PySPH not installed (apt-get install python3-pysph)"}
        return
    if proc.returncode != 0:
        raise RuntimeError("pysph_compare.py failed with %d" % proc.returncode)
    result["pysph"] = {"json": json.load(open(js)), "markdown": open(md).read()}


# ---- report --------------------------------------------------------------------------------------
def section_contention(args, result):
    """Two runs sharing the cores against one alone, with the thread governor and without."""
    steps = 300 if args.quick else 1500
    sc = quiet_output(load("taylor_green"), steps)
    d = os.path.join(args.out, "contention")
    os.makedirs(d, exist_ok=True)
    path = os.path.join(d, "scene.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(sc, f, sort_keys=False)

    def start(name, fixed):
        cmd = [args.rheo, "run", path, "-o", os.path.join(d, name), "--force", "-q", "--no-progress", "--threads", "2"]
        return subprocess.Popen(cmd + (["--fixed-threads"] if fixed else []), stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)

    def timed(names, fixed):
        """Starts one run per name at once; returns each one's wall seconds."""
        t0 = time.time()
        procs = [start(n, fixed) for n in names]
        walls = []
        for p in procs:
            if p.wait() != 0:
                raise RuntimeError("rheo failed in the contention section")
            walls.append(time.time() - t0)
        return walls

    rounds = []
    for r in range(1 if args.quick else args.reps):
        got = {}
        # The order alternates between rounds: the host drifts within minutes.
        for fixed in ((False, True) if r % 2 == 0 else (True, False)):
            key = "fixed" if fixed else "governed"
            got["alone_" + key] = timed(["alone_" + key], fixed)[0]
            got["pair_" + key] = timed(["pair_a_" + key, "pair_b_" + key], fixed)
        rounds.append(got)
        print("  contention round %d: %s" % (r, got), flush=True)
    med = lambda key: statistics.median(x[key] for x in rounds)
    pair = lambda key: statistics.median(v for x in rounds for v in x[key])
    worst = lambda key: max(v for x in rounds for v in x[key])
    result["contention"] = {
        "scene": "taylor_green", "steps": steps, "particles": 1600, "rounds": rounds,
        "alone_governed": med("alone_governed"), "alone_fixed": med("alone_fixed"),
        "pair_governed": pair("pair_governed"), "pair_fixed": pair("pair_fixed"),
        "pair_governed_worst": worst("pair_governed"), "pair_fixed_worst": worst("pair_fixed")}


def machine():
    info = {"python": platform.python_version(), "kernel": platform.release()}
    info["cpu"] = cpu_model()
    try:
        info["cores"] = os.cpu_count()
        for line in open("/proc/meminfo"):
            if line.startswith("MemTotal"):
                info["memory_gb"] = round(int(line.split()[1]) / 1024 ** 2, 1)
        info["os"] = open("/etc/debian_version").read().strip()
    except OSError:
        pass
    info["compiler"] = subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    info["commit"] = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                                    text=True).stdout.strip()
    info["date"] = datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC")
    return info


def report(result, path, merge=False):
    m = result["machine"]
    # docs/performance.md holds the default sections; another --docs file (docs/contention.md) says
    # how it was made.
    full = os.path.basename(path) == "performance.md"
    sections = [k for k in result if k != "machine"]
    command = ("scripts/benchmark.sh" if full and not merge else "/usr/bin/python3 postprocess/benchmark.py --only %s --docs %s"
               % (",".join(sections), os.path.relpath(path, ROOT)))
    md = ["# Performance\n" if full else "# Performance: %s\n" % ", ".join(sections),
          "Measured by `%s` in one run on %s: %s, %s cores, %s GB, "
          "Debian %s, %s, commit %s. Every figure below comes from that one run (`benchmark.json` in the "
          "output folder).\n" %
          (command, m.get("date"), m.get("cpu"), m.get("cores"), m.get("memory_gb"), m.get("os"), m.get("compiler"),
           m.get("commit")),
          "Step times are the solver's own stage timers (the steps only: no start-up, frames or checkpoints). "
          "The machine is a shared virtual machine; single runs vary by up to 30 %, hence medians of "
          "alternating runs.\n"]
    if "reference" in result:
        md.append("## Per core, against the reference implementation\n")
        md.append("One thread, the whole run of each scene as shipped (its time loop, frames off), %d alternating runs "
                  "each, median. Reference: the per-core figures of the LAMMPS RHEO example logs (one process, whole "
                  "runs). Target: 3 x.\n" % len(result["reference"][0]["runs"]))
        md.append("| scene (configs/) | particles | neighbours per particle | steps | M particle-steps/s (runs) | median | reference | ratio |")
        md.append("|---|---|---|---|---|---|---|---|")
        for r in result["reference"]:
            md.append("| %s (`%s.yaml`) | %d | %.1f | %d | %s | **%.3f** | %.2f | **%.2f x** |" % (
                r["label"], r["scene"], r["particles"], r["neighbours"], r["steps"],
                ", ".join("%.3f" % x for x in r["runs"]), r["median"], r["reference"], r["ratio"]))
        md.append("")
        if "vs_baseline" in result["reference"][0]:
            md.append("Against the baseline binary (`--baseline`: %s), run right after each run above:\n"
                      % result.get("reference_baseline", "version not recorded"))
            md.append("| scene | baseline M particle-steps/s (runs) | baseline median | new / baseline |")
            md.append("|---|---|---|---|")
            for r in result["reference"]:
                md.append("| `%s.yaml` | %s | %.3f | **%.3f** |" % (
                    r["scene"], ", ".join("%.3f" % x for x in r["baseline_runs"]), r["baseline_median"],
                    r["vs_baseline"]))
            md.append("")
    if "threads" in result:
        md.append("## Two threads against one\n")
        md.append("Scaled dam breaks (2D and 3D). Each round runs 1 and 2 threads back to back (the order alternating "
                  "between rounds); the speed-up is the median of the rounds' ratios, the seconds the medians of the "
                  "runs. Target: at least 1.8 x at 1e5 particles and more.\n")
        md.append("| scene | particles | steps | 1 thread s | 2 threads s | ratio per round | speed-up |")
        md.append("|---|---|---|---|---|---|---|")
        for r in result["threads"]:
            rounds = ", ".join("%.2f" % x for x in r.get("round_speedups", []))
            md.append("| %s | %d | %d | %.2f | %.2f | %s | **%.2f** |" % (r["scene"], r["particles"], r["steps"], r["seconds_1"],
                                                                      r["seconds_2"], rounds, r["speedup"]))
        md.append("")
    if "scale" in result:
        md.append("## From 1e4 to 1e6 particles\n")
        md.append("Two ladders, 2 threads. `dam_break`, `dam_break_3d`: the dam breaks of configs/ scaled up (the lattice "
                  "spacing kept, the column and tank enlarged, the wall three spacings thick), so the share of wall "
                  "particles, which skip the fluid passes, falls with size (the fluid fraction column). `fluid_box`, "
                  "`fluid_box_3d`: a periodic box of the same fluid and effects (walls and gravity left out), "
                  "every particle fluid at every size (benchmark.py `fluid_box`), which isolates what size alone costs. "
                  "Memory is the whole process's peak resident set divided by the particle count (it includes the "
                  "libraries, about 25 MB, which dominate at 1e4). Targets: time per particle-step within 1.5 x over "
                  "the ladder; under 1 KB per particle in 2D and 2 KB in 3D.\n")
        md.append("| scene | dim | particles | fluid fraction | steps | neighbours per particle | us per particle-step | M particle-steps/s | peak MB | B per particle |")
        md.append("|---|---|---|---|---|---|---|---|---|---|")
        for r in result["scale"]:
            md.append("| %s | %dD | %d | %.2f | %d | %.1f | %.3f | %.3f | %.1f | %.0f |" % (
                r.get("scene", ""), r["dim"], r["particles"], r.get("fluid_fraction", float("nan")), r["steps"],
                r["neighbours"], r["us_per_particle_step"], r["mps"], r["peak_mb"], r["bytes_per_particle"]))
        scenes = []
        for r in result["scale"]:
            if r.get("scene") not in scenes:
                scenes.append(r.get("scene"))
        for name in scenes:
            rows = [r for r in result["scale"] if r.get("scene") == name]
            if len(rows) > 1:
                t = [r["us_per_particle_step"] for r in rows]
                md.append("\n%s (%dD): time per particle-step varies by %.2f x (max / min) from %d to %d particles; "
                          "memory at the largest size %.0f B per particle." % (
                              name, rows[0]["dim"], max(t) / min(t), rows[0]["particles"], rows[-1]["particles"],
                              rows[-1]["bytes_per_particle"]))
        md.append("")
    if "pysph" in result:
        md.append("## Side by side with PySPH\n")
        p = result["pysph"]
        md.append(p.get("markdown", "Skipped: %s\n" % p.get("skipped")))
        md.append("")
    if "contention" in result:
        c = result["contention"]
        md.append("## Two runs sharing the cores\n")
        md.append("`configs/taylor_green.yaml`, %d steps, no frames, `--threads 2` on the %s cores: one run alone, then two "
                  "started together, with the thread governor (the default: fewer threads while the run's threads wait "
                  "for a core) and with `--fixed-threads` (two threads throughout); %d rounds, the order alternating, "
                  "wall seconds of the whole process, medians (pairs: the median and the slower of every run of every "
                  "round). Targets: each of two runs together within 2.5 x of one alone; one run alone no slower than "
                  "with fixed threads.\n" % (c["steps"], result["machine"].get("cores"), len(c["rounds"])))
        md.append("| threads | alone s | two together s (median, slowest) | together / alone (slowest) |")
        md.append("|---|---|---|---|")
        for key, label in (("governed", "governed (default)"), ("fixed", "`--fixed-threads`")):
            md.append("| %s | %.2f | %.2f, %.2f | **%.2f x** (%.2f x) |" % (
                label, c["alone_" + key], c["pair_" + key], c["pair_%s_worst" % key],
                c["pair_" + key] / c["alone_" + key], c["pair_%s_worst" % key] / c["alone_" + key]))
        md.append("\nOne run alone, governed against fixed: **%.2f x** the time.\n" % (c["alone_governed"] / c["alone_fixed"]))
        md.append("Rounds: " + "; ".join("alone %.2f / %.2f, together %s / %s" % (
            r["alone_governed"], r["alone_fixed"], ", ".join("%.2f" % v for v in r["pair_governed"]),
            ", ".join("%.2f" % v for v in r["pair_fixed"])) for r in c["rounds"]) + " (governed / fixed).\n")
    if "ranks" in result:
        md += bench_ranks.markdown(result["ranks"], command)
    if "stages" in result:
        md.append("## Stages (Google Benchmark, one thread)\n")
        ctx = result.get("benchmark_context", {})
        md.append("`build/tests/rheo_bench`: each stage hook of each effect called again and again on the state of the "
                  "scene after 20 steps; median of 3 repetitions. Particles/s is particles processed per second by that "
                  "stage alone; pairs/s counts neighbour-list entries. (Debian's Google Benchmark library reports itself "
                  "as a %s build; that concerns its own timing loop, not the solver code, which is a Release build.)\n"
                  % ctx.get("library_build_type", "?"))
        md.append("| benchmark | us per call | M particles/s | M pairs/s |")
        md.append("|---|---|---|---|")
        for r in result["stages"]:
            md.append("| %s | %.1f | %.2f | %s |" % (r["name"], r["us"], r["items_per_second"] / 1e6,
                                                   "%.1f" % (r["pairs_per_second"] / 1e6) if r["pairs_per_second"] else ""))
        md.append("")
    text = "\n".join(md) + "\n"
    if merge and os.path.exists(path):
        text = merged(open(path).read(), text, command, m)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    print("wrote " + path)


def split_sections(text):
    """(head, [(title, body)]) of a markdown file at its '## ' headings."""
    parts = re.split(r"^(## .*)$", text, flags=re.M)
    return parts[0], [(parts[k], parts[k + 1]) for k in range(1, len(parts), 2)]


def merged(old, new, command, machine):
    """The old file with the sections of the new one put in place (same heading) or added before
    the stages section; each one carried over says which run measured it. A new section with no
    body of its own heads the ones after it (the PySPH section's generated report): the note goes
    under it once, not again under the report's own heading."""
    head, old_sections = split_sections(old)
    _, new_sections = split_sections(new)
    note = ("\n(This section: `%s`, %s, commit %s; the rest of the file comes from the run named at the top.)\n"
            % (command, machine.get("date"), machine.get("commit")))
    noted, after_heading = {}, False
    for title, body in new_sections:
        noted[title] = body.rstrip("\n") + "\n" + ("" if after_heading else note) + "\n"
        after_heading = not body.strip()
    out, placed = [], set()
    for title, body in old_sections:
        if title in noted and title not in placed:
            out.append((title, noted[title]))
            placed.add(title)
        elif title not in noted:
            out.append((title, body))
    at = next((k for k, (title, _) in enumerate(out) if title.startswith("## Stages")), len(out))
    for title, _ in new_sections:
        if title not in placed:
            out.insert(at, (title, noted[title]))
            at += 1
    return head + "".join(title + body for title, body in out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rheo", default=os.path.join(ROOT, "build", "rheo"))
    ap.add_argument("--bench", default=os.path.join(ROOT, "build", "tests", "rheo_bench"))
    ap.add_argument("--mpi-rheo", default=os.path.join(ROOT, "build-mpi", "rheo"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "benchmark"))
    ap.add_argument("--docs", default=os.path.join(ROOT, "docs", "performance.md"))
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--baseline", help="an older rheo to compare with in the reference section (same runs, alternating)")
    ap.add_argument("--quick", action="store_true")
    default_sections = "reference,threads,scale,pysph,ranks,stages"
    ap.add_argument("--only", default=default_sections)
    args = ap.parse_args()
    args.rheo = os.path.abspath(args.rheo)
    args.mpi_rheo = os.path.abspath(args.mpi_rheo)
    if args.baseline:
        args.baseline = os.path.abspath(args.baseline)
    os.makedirs(args.out, exist_ok=True)
    result = {"machine": machine()}
    sections = {"stages": section_stages, "reference": section_reference, "threads": section_threads,
                "scale": section_scale, "pysph": section_pysph, "contention": section_contention,
                "ranks": lambda a, r: bench_ranks.section(a, r, sys.modules[__name__])}
    for name in args.only.split(","):
        print("benchmark: %s" % name, flush=True)
        sections[name](args, result)
        with open(os.path.join(args.out, "benchmark.json"), "w") as f:
            json.dump(result, f, indent=1)
    report(result, args.docs, merge=args.only != default_sections)


if __name__ == "__main__":
    main()
