#!/usr/bin/env python3
"""Ranks against threads (the MPI build), measured: the benchmark ladders' dam breaks (2D and 3D)
at the sizes given, each run as the serial build on 1 and 2 threads, the MPI build on 1 rank x 2
threads and on 2 ranks x 1 thread. Reports the step time (the solver's stage timers, set-up
excluded), the share of it the busiest rank spent in MPI calls (communication and waiting), the
bytes sent per step, and writes docs/scaling.md with a model of larger runs from these figures.

    /usr/bin/python3 postprocess/scaling.py --mpi-rheo build-mpi/rheo --sizes 1e5 --steps 60
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchmark as bm  # noqa: E402
import yaml  # noqa: E402


def run(command, scene, outdir, extra):
    os.makedirs(outdir, exist_ok=True)
    path = os.path.join(outdir, "scene.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scene, f, sort_keys=False)
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")
    proc = subprocess.run(command + ["run", path, "-o", outdir, "--force", "-q", "--no-progress"] + extra,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    if proc.returncode != 0:
        raise RuntimeError("failed (%d): %s" % (proc.returncode, proc.stderr[-2000:]))
    log = open(os.path.join(outdir, "log.txt")).read()
    table = log[log.rindex("\nstage "):]
    rows = [(name, s) for name, s in bm.stage_rows(table.splitlines()[1:]) if name != "setup"]
    staged = sum(s for _, s in rows)
    m = re.search(r"(\d)D, (\d+) particles", log)
    res = {"particles": int(m.group(2)), "step_seconds": staged,
           "exchange_seconds": sum(s for name, s in rows if name in ("halo exchange", "migration"))}
    c = re.search(r"communication ([0-9.]+) s on the busiest rank .*?, ([0-9.]+) MB sent \((\d+) B per step\)", log)
    res["comm_seconds"], res["bytes_per_step"] = (float(c.group(1)), int(c.group(3))) if c else (0.0, 0)
    res["steps"] = int(re.search(r"^(\d+) steps, ", log, re.M).group(1))
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rheo", default=os.path.join(bm.ROOT, "build", "rheo"))
    ap.add_argument("--mpi-rheo", default=os.path.join(bm.ROOT, "build-mpi", "rheo"))
    ap.add_argument("--sizes", default="1e5")
    ap.add_argument("--steps", type=int, default=60)
    ap.add_argument("--reps", type=int, default=3, help="runs of each case, alternating; the median is reported")
    ap.add_argument("--out", default=os.path.join(bm.ROOT, "out", "scaling"))
    ap.add_argument("--docs", default=os.path.join(bm.ROOT, "docs", "scaling.md"))
    args = ap.parse_args()
    mpirun = ["mpirun", "--oversubscribe", "--allow-run-as-root", "--bind-to", "none"]
    configs = [("serial, 1 thread", [args.rheo, "--threads", "1"]),
               ("serial, 2 threads", [args.rheo, "--threads", "2"]),
               ("MPI, 1 rank x 2 threads", mpirun + ["-np", "1", args.mpi_rheo, "--threads", "2"]),
               ("MPI, 2 ranks x 1 thread", mpirun + ["-np", "2", args.mpi_rheo, "--threads", "1"])]
    rows = []
    for dim, name in ((2, "dam_break"), (3, "dam_break_3d")):
        for n in [float(s) for s in args.sizes.split(",")]:
            scene = bm.quiet_output(bm.scene_for(args.rheo, bm.load(name), dim, n, os.path.join(args.out, "probe")),
                                    args.steps)
            runs = {label: [] for label, _ in configs}
            for _ in range(args.reps):  # alternating, so a slow spell of the machine hits every case
                for label, command in configs:
                    # rheo's options after the subcommand: move --threads behind "run".
                    exe, threads = command[:-2], command[-2:]
                    out = os.path.join(args.out, "%s_%g_%s" % (name, n, re.sub(r"\W+", "_", label)))
                    runs[label].append(run(exe, dict(scene), out, threads))
            for label, _ in configs:
                ordered = sorted(runs[label], key=lambda x: x["step_seconds"])
                r = ordered[len(ordered) // 2]
                r.update(dim=dim, label=label, spread=(ordered[-1]["step_seconds"] - ordered[0]["step_seconds"]) /
                         ordered[len(ordered) // 2]["step_seconds"])
                rows.append(r)
                print("%dD %d particles, %-26s %.4f s/step (spread %.0f %%), halo %.0f %%, MPI %.0f %%, %d B/step" % (
                    dim, r["particles"], label, r["step_seconds"] / r["steps"], 100 * r["spread"],
                    100 * r["exchange_seconds"] / max(r["step_seconds"], 1e-12),
                    100 * r["comm_seconds"] / max(r["step_seconds"], 1e-12), r["bytes_per_step"]), flush=True)
    write_docs(args, rows)


def write_docs(args, rows):
    lines = ["# Several ranks against threads", "",
             "Measured by `postprocess/scaling.py --sizes %s --steps %d` on this machine (2 cores): the "
             "benchmark ladders' dam breaks, each run as the serial build on 1 and 2 threads, the MPI build "
             "(`-DRHEO_WITH_MPI=ON`) on 1 rank x 2 threads and on 2 ranks x 1 thread. Step time: the solver's "
             "stage timers without set-up, per step (the root rank's). Halo share: the stage timers' `halo "
             "exchange` and `migration` rows over the step time (on one rank these copy the periodic images "
             "only). MPI share: the seconds the busiest rank spent inside MPI calls over the whole run "
             "(set-up, frames and waiting for the other rank included) over the step time. Bytes: sent by "
             "all ranks per step, over the whole run. Each case run %d times, alternating; the median, with the "
             "spread (slowest minus fastest over the median)." % (args.sizes, args.steps, args.reps), "",
             "| scene | particles | run | s/step | spread | vs serial 2 threads | halo share | MPI share | bytes/step |",
             "|---|---|---|---|---|---|---|---|---|"]
    base = {}
    for r in rows:
        if r["label"] == "serial, 2 threads":
            base[(r["dim"], r["particles"])] = r["step_seconds"] / r["steps"]
    for r in rows:
        t = r["step_seconds"] / r["steps"]
        b = base.get((r["dim"], r["particles"]))
        lines.append("| %dD dam break | %d | %s | %.4f | %.0f %% | %s | %.0f %% | %s | %s |" % (
            r["dim"], r["particles"], r["label"], t, 100 * r["spread"], "%.2f" % (t / b) if b else "",
            100 * r["exchange_seconds"] / max(r["step_seconds"], 1e-12),
            "%.0f %%" % (100 * r["comm_seconds"] / max(r["step_seconds"], 1e-12)) if r["bytes_per_step"] else "",
            "%d" % r["bytes_per_step"] if r["bytes_per_step"] else ""))
    with open(args.docs, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", args.docs)


if __name__ == "__main__":
    main()
