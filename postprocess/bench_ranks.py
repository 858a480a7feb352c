"""The `ranks` section of benchmark.py: several MPI ranks against threads, measured, and a model of
larger runs built from the measured costs.

The benchmark ladders' dam breaks (2D and 3D) at 1e5 and 1e6 particles, each run as the serial build
on 1 and 2 threads and as the MPI build (`-DRHEO_WITH_MPI=ON`, scripts/setup_mpi.sh) on 1 rank x 2
threads and 2 ranks x 1 thread, alternating, several times; medians. Step times are the stage
timers without set-up (the root rank's); the communication figures are the root rank's tallies
inside the steps (log.txt: "root rank, per step"); the load balance is the busiest rank's computing
time (steps less communication) over the mean.
"""
import math
import os
import re
import statistics
import subprocess

import yaml

# What these 2 cores cannot measure: a current cluster interconnect (InfiniBand HDR class).
NETWORK_LATENCY_S = 2e-6
NETWORK_BANDWIDTH_BPS = 10e9
MODEL_PARTICLES = 1e8
MODEL_RANKS = [1, 8, 64, 512, 1024]


def run(command, threads, scene, outdir, stage_rows):
    os.makedirs(outdir, exist_ok=True)
    path = os.path.join(outdir, "scene.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scene, f, sort_keys=False)
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")
    proc = subprocess.run(command + ["run", path, "-o", outdir, "--force", "-q", "--no-progress",
                                     "--threads", str(threads)],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    if proc.returncode != 0:
        raise RuntimeError("failed (%d) on %s: %s" % (proc.returncode, path, proc.stderr[-2000:]))
    log = open(os.path.join(outdir, "log.txt")).read()
    table = log[log.rindex("\nstage "):]
    rows = [(name, s) for name, s in stage_rows(table.splitlines()[1:]) if name != "setup"]
    m = re.search(r"(\d)D, (\d+) particles", log)
    res = {"particles": int(m.group(2)), "step_seconds": sum(s for _, s in rows),
           "exchange_seconds": sum(s for name, s in rows if name in ("halo exchange", "migration")),
           "steps": int(re.search(r"^(\d+) steps, ", log, re.M).group(1)),
           "peak_mb": float(re.search(r"^peak memory ([0-9.]+) MB", log, re.M).group(1))}
    # The halo's reach in lattice spacings: support radius and neighbour skin.
    resolved = yaml.safe_load(open(os.path.join(outdir, "scene.resolved.yaml")))
    lattice = resolved["bodies"][0]["lattice"]
    spacing = lattice.get("spacing") or lattice["number_density"] ** (-1.0 / int(m.group(1)))
    res["reach"] = resolved["kernel"]["support_radius"] * (1.0 + resolved["numerics"]["neighbor_skin"]) / spacing
    h = re.search(r"bricks placed (\d+) times, (\d+) halo copies for (\d+) owned", log)
    if h:
        b = re.search(r"busiest rank computed ([0-9.]+) s in the steps, the mean ([0-9.]+) s", log)
        c = re.search(r"root rank, per step: ([0-9.]+) s in communication, ([0-9.]+) B sent in ([0-9.]+) exchanges, "
                      r"([0-9.]+) collective calls", log)
        res.update(placed=int(h.group(1)), halo=int(h.group(2)), busiest=float(b.group(1)), mean_busy=float(b.group(2)),
                   comm_per_step=float(c.group(1)), bytes_per_step=float(c.group(2)),
                   exchanges_per_step=float(c.group(3)), collectives_per_step=float(c.group(4)))
    return res


CONFIGS = [("serial, 1 thread", "serial", 1, 1), ("serial, 2 threads", "serial", 1, 2),
           ("MPI, 1 rank x 2 threads", "mpi", 1, 2), ("MPI, 2 ranks x 1 thread", "mpi", 2, 1)]


def section(args, result, bm):
    """Fills result["ranks"]; skipped (with the reason) without an MPI build."""
    if not os.path.exists(args.mpi_rheo):
        result["ranks"] = {"skipped": "no MPI build at %s (scripts/setup_mpi.sh builds it)" % args.mpi_rheo}
        return
    mpirun = ["mpirun", "--oversubscribe", "--allow-run-as-root", "--bind-to", "none"]
    sizes = [1e4] if args.quick else [1e5, 1e6]
    rows = []
    for dim, name in ((2, "dam_break"), (3, "dam_break_3d")):
        for n in sizes:
            sc = bm.scene_for(args.rheo, bm.load(name), dim, n, os.path.join(args.out, "probe"))
            steps = bm.steps_for(n, dim, args.quick)
            scene = bm.quiet_output(sc, steps)
            runs = {label: [] for label, *_ in CONFIGS}
            for _ in range(1 if args.quick else args.reps):  # alternating: a slow spell hits every case
                for label, build, ranks, threads in CONFIGS:
                    command = [args.rheo] if build == "serial" else mpirun + ["-np", str(ranks), args.mpi_rheo]
                    out = os.path.join(args.out, "ranks", "%s_%g_%s" % (name, n, re.sub(r"\W+", "_", label)))
                    runs[label].append(run(command, threads, scene, out, bm.stage_rows))
            for label, build, ranks, threads in CONFIGS:
                ordered = sorted(runs[label], key=lambda x: x["step_seconds"])
                r = dict(ordered[len(ordered) // 2])
                r.update(scene=name, dim=dim, label=label, ranks=ranks, threads=threads,
                         runs=[x["step_seconds"] / x["steps"] for x in runs[label]],
                         s_per_step=r["step_seconds"] / r["steps"])
                rows.append(r)
                print("  ranks %dD %d particles, %-24s %.4f s/step (runs %s)" % (
                    dim, r["particles"], label, r["s_per_step"], ", ".join("%.4f" % x for x in r["runs"])), flush=True)
    result["ranks"] = {"rows": rows, "model": model(rows, args)}


def model(rows, args):
    """Step time of a 3D brick of N particles per rank, from the largest 3D size measured:
    compute c1 N (the serial build on one thread), the extra work per halo copy (what the 2-rank
    run's ranks computed beyond half the serial work, per copy), the halo of a cube brick of side
    N^(1/3) spacings with a reach of r spacings ((N^(1/3) + 2 r)^3 - N copies), its bytes at the
    measured bytes per copy, the exchanges and collective calls per step measured (the exchanges
    of one split axis times three), at the network's latency and bandwidth."""
    three = [r for r in rows if r["dim"] == 3]
    big = max(r["particles"] for r in three)
    by = {r["label"]: r for r in three if r["particles"] == big}
    serial, two = by["serial, 1 thread"], by["MPI, 2 ranks x 1 thread"]
    c1 = serial["s_per_step"] / serial["particles"]
    halo_per_rank = two["halo"] / 2.0
    extra = two["mean_busy"] / two["steps"] - serial["s_per_step"] / 2.0
    c_halo = max(0.0, extra / max(halo_per_rank, 1.0))
    bytes_per_copy = two["bytes_per_step"] / max(halo_per_rank, 1.0)
    reach = two["reach"]
    # One split axis (2 ranks): its exchanges per step; a brick with neighbours on every face: 3 axes.
    exchanges = 3.0 * two["exchanges_per_step"]
    collectives = two["collectives_per_step"]

    def step(n, ranks):
        side = n ** (1.0 / 3.0)
        halo = (side + 2.0 * reach) ** 3 - n if ranks > 1 else 0.0
        compute = c1 * n
        halo_work = c_halo * halo
        comm = 0.0
        if ranks > 1:
            comm = (exchanges * 2.0 * NETWORK_LATENCY_S + bytes_per_copy * halo / NETWORK_BANDWIDTH_BPS +
                    collectives * 2.0 * math.log2(ranks) * NETWORK_LATENCY_S)
        return {"ranks": ranks, "per_rank": n, "halo_ratio": halo / n, "compute": compute, "halo_work": halo_work,
                "comm": comm, "step": compute + halo_work + comm, "efficiency": compute / (compute + halo_work + comm)}

    strong = [step(MODEL_PARTICLES / p, p) for p in MODEL_RANKS]
    weak = [step(big, p) for p in MODEL_RANKS]
    return {"c1": c1, "c_halo": c_halo, "bytes_per_copy": bytes_per_copy, "reach": reach, "exchanges": exchanges,
            "collectives": collectives, "particles": big, "strong": strong, "weak": weak,
            "peak_bytes_per_particle": two["peak_mb"] * 1e6 / two["particles"],
            "imbalance": two["busiest"] / max(two["mean_busy"], 1e-12) - 1.0}


def markdown(sec, command):
    if "skipped" in sec:
        return ["## Several ranks against threads\n", "Skipped: %s\n" % sec["skipped"]]
    rows, m = sec["rows"], sec["model"]
    md = ["## Several ranks against threads\n",
          "Measured by `%s`. The benchmark ladders' dam breaks, each run as the serial build on 1 and 2 threads "
          "and as the MPI build (`scripts/setup_mpi.sh`) on 1 rank x 2 threads and 2 ranks x 1 thread, %d alternating "
          "runs each, median. Step time: the stage timers without set-up, per step (the root rank's). Halo share: "
          "the `halo exchange` and `migration` rows (packing, sending, unpacking) over the step time. Communication: "
          "the root rank's seconds inside MPI calls during the steps (waiting for the other rank included) over the "
          "step time, and its bytes sent per step. Balance: the busiest rank's computing time (its steps less its "
          "communication) over the mean. Target: 2 ranks within 15 %% of 1 rank on 2 threads at 1e6 particles.\n"
          % (command, len(rows[0]["runs"])),
          "| scene | particles | run | s/step (runs) | median | vs 1 rank x 2 threads | halo share | communication "
          "| bytes/step | balance |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    base = {(r["dim"], r["particles"]): r["s_per_step"] for r in rows if r["label"] == "MPI, 1 rank x 2 threads"}
    for r in rows:
        b = base[(r["dim"], r["particles"])]
        several = r["ranks"] > 1
        md.append("| %dD dam break | %d | %s | %s | %.4f | %s | %.1f %% | %s | %s | %s |" % (
            r["dim"], r["particles"], r["label"], ", ".join("%.4f" % x for x in r["runs"]), r["s_per_step"],
            ("**%.2f**" if several else "%.2f") % (r["s_per_step"] / b), 100 * r["exchange_seconds"] / r["step_seconds"],
            "%.1f %%" % (100 * r["comm_per_step"] / r["s_per_step"]) if several else "",
            "%.0f" % r["bytes_per_step"] if several else "",
            "+%.1f %%" % (100 * (r["busiest"] / r["mean_busy"] - 1)) if several else ""))
    md.append("")
    md.append("### A model of larger runs\n")
    md.append(
        "From the 3D runs at %d particles: %.2f us per particle-step on one core (the serial build), %.2f us of extra "
        "work per halo copy per step (what each of the 2 ranks computed beyond half the serial work, over its halo "
        "copies: the halo's neighbour search, pair visits and packing), %.0f bytes per halo copy per step, %.0f "
        "exchanges (the measured %.0f of one split axis, times three for a brick with neighbours on every face) "
        "and %.0f collective calls per step; a halo reach of %.2f spacings (support radius and skin). What these "
        "2 cores cannot measure, the network, is assumed: %.0f us per message, %.0f GB/s per rank, a collective "
        "call 2 log2(P) latencies. A brick of N particles is a cube of side N^(1/3) spacings with (N^(1/3) + "
        "2 x %.2f)^3 - N halo copies. The 3D melt of 10^8 particles at the dam break's cost per particle-step (heat "
        "and bonds add the same work on every rank), one rank per core, perfectly balanced (the measured balance "
        "was within %.1f %%):\n" % (
            m["particles"], 1e6 * m["c1"], 1e6 * m["c_halo"], m["bytes_per_copy"], m["exchanges"], m["exchanges"] / 3,
            m["collectives"], m["reach"], 1e6 * NETWORK_LATENCY_S, NETWORK_BANDWIDTH_BPS / 1e9, m["reach"],
            100 * m["imbalance"]))
    md.append("| scaling | ranks | particles per rank | halo / owned | compute s | halo work s | network s | step s | efficiency |")
    md.append("|---|---|---|---|---|---|---|---|---|")
    for kind in ("strong", "weak"):
        for s in m[kind]:
            md.append("| %s | %d | %.3g | %.2f | %.3g | %.3g | %.3g | %.3g | %.0f %% |" % (
                kind, s["ranks"], s["per_rank"], s["halo_ratio"], s["compute"], s["halo_work"], s["comm"], s["step"],
                100 * s["efficiency"]))
    last = m["strong"][-1]
    md.append("")
    md.append(
        "What limits it, in order. (1) **Start-up**: every rank reads the scene and builds every particle before "
        "keeping its share: at the root rank's measured peak of %.0f bytes per particle of the whole scene that is %.0f GB per rank "
        "for 10^8 particles; a rank must generate only its brick's particles (lattice points and jitter from the id). "
        "(2) **Gathered output**: checkpoints and HDF5 frames go through the root rank (`output.vtu_pieces: per_rank` "
        "already writes vtu frames without gathering); parallel HDF5 would write them collectively. (3) **The halo**: "
        "at 1024 ranks a brick's halo is %.0f %% of its particles and its work %.0f %% of the step: below about 10^5 "
        "particles per rank the halo, not the network, sets the cost. (4) The network itself stays at %.1f %% of a "
        "step or less in every row: the figures to check on a real cluster are the start-up and the balance under "
        "a moving load (here rebalanced at builds by pair counts)." % (
            m["peak_bytes_per_particle"], m["peak_bytes_per_particle"] * MODEL_PARTICLES / 1e9,
            100 * last["halo_ratio"], 100 * last["halo_work"] / last["step"],
            100 * max(s["comm"] / s["step"] for s in m["strong"] + m["weak"])))
    md.append("")
    return md
