#!/usr/bin/python3
"""Every shipped scene runs and round-trips (configs/ and its subfolders).

usage: round_trip.py RHEO CONFIGS WORK [--long] [--only NAME ...]

Short form (default), per scene, on a copy cut to N steps (N = 200, fewer for the largest):
  1. the run finishes (exit 0);
  2. its scene.resolved.yaml passes `rheo check`, and run again gives a byte-identical
     thermo.csv;
  3. `rheo run --restart` with `--set time.steps=2N` and another thread count (1 instead of 2)
     finishes, and its thermo.csv and every frame are byte-identical to an uninterrupted
     2N-step run (results do not depend on the thread count, so neither does a restart);
  4. `rheo sweep` over time.dt (two values, a few steps each) finishes every case.
Long form (--long): every scene as shipped runs to its end (exit 0, status finished), and its
resolved scene passes `rheo check`.
Exit 0 pass, 1 fail, 77 skipped (no PyYAML).
"""
import argparse
import filecmp
import math
import os
import shutil
import subprocess
import sys
import time

try:
    import yaml
except ImportError:
    print("SKIP: this python lacks PyYAML (Debian: apt-get install python3-yaml)")
    sys.exit(77)

# Scenes whose steps cost most are cut shorter (3D, or tens of thousands of particles).
SHORT_STEPS = {"dam_break_3d.yaml": 60, "pysph_dam_break.yaml": 60, "melt_3d.yaml": 20}
failures = []


def run(cmd, **kw):
    t = time.time()
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    return r, time.time() - t


def check(ok, what):
    if not ok:
        failures.append(what)
        print("  FAIL: " + what, flush=True)
    return ok


def cut(scene, steps, every):
    """The scene with `steps` fixed steps, a frame every `every` steps and no wall-clock checkpoints."""
    s = yaml.safe_load(open(scene))
    t = s.setdefault("time", {})
    t.pop("end_time", None)
    t["steps"] = steps
    o = s.get("output") or {}
    o.pop("every_time", None)
    o["every_steps"] = every
    # Rows on a cadence that divides the run: the last row of the first leg of a restarted run
    # is then also a row of the uninterrupted run (a run always ends with a row).
    o["thermo_every"] = math.gcd(int(o.get("thermo_every", 10)), every)
    c = o.get("checkpoint") or {}
    c.pop("every_time", None)
    c["every_wall"] = 0
    c["at_end"] = True
    o["checkpoint"] = c
    s["output"] = o
    return s


def write(s, path):
    with open(path, "w") as f:
        yaml.safe_dump(s, f, sort_keys=False)


def same_files(a, b, what):
    ok = check(filecmp.cmp(os.path.join(a, "thermo.csv"), os.path.join(b, "thermo.csv"), shallow=False),
               what + ": thermo.csv differs")
    fa, fb = sorted(os.listdir(os.path.join(a, "frames"))), sorted(os.listdir(os.path.join(b, "frames")))
    ok = check(fa == fb, what + ": frame files differ: %s vs %s" % (fa, fb)) and ok
    for f in fa if fa == fb else []:
        ok = check(filecmp.cmp(os.path.join(a, "frames", f), os.path.join(b, "frames", f), shallow=False),
                   what + ": frame " + f + " differs") and ok
    return ok


def short_form(rheo, scene, name, work):
    n = SHORT_STEPS.get(os.path.basename(scene), 200)
    d = os.path.join(work, name)
    os.makedirs(d)
    write(cut(scene, n, n // 4), os.path.join(d, "short.yaml"))
    write(cut(scene, 2 * n, n // 4), os.path.join(d, "long.yaml"))
    a, b, ref = (os.path.join(d, x) for x in ("a", "b", "ref"))
    r, ta = run([rheo, "run", os.path.join(d, "short.yaml"), "-o", a, "--threads", "2", "-q"])
    if not check(r.returncode == 0, "%s: %d-step run exit %d: %s" % (name, n, r.returncode, r.stderr.strip())):
        return
    resolved = os.path.join(a, "scene.resolved.yaml")
    r, _ = run([rheo, "check", resolved])
    check(r.returncode == 0, "%s: rheo check of the resolved scene exit %d: %s" % (name, r.returncode, r.stderr.strip()))
    r, _ = run([rheo, "run", resolved, "-o", b, "--threads", "2", "-q"])
    if check(r.returncode == 0, "%s: run of the resolved scene exit %d: %s" % (name, r.returncode, r.stderr.strip())):
        check(filecmp.cmp(os.path.join(a, "thermo.csv"), os.path.join(b, "thermo.csv"), shallow=False),
              name + ": the resolved scene run again gives another thermo.csv")
    r, tr = run([rheo, "run", os.path.join(d, "long.yaml"), "-o", ref, "--threads", "2", "-q"])
    check(r.returncode == 0, "%s: %d-step reference run exit %d: %s" % (name, 2 * n, r.returncode, r.stderr.strip()))
    r, _ = run([rheo, "run", "--restart", a, "--set", "time.steps=%d" % (2 * n), "--threads", "1", "-q"])
    if check(r.returncode == 0, "%s: restart to %d steps exit %d: %s" % (name, 2 * n, r.returncode, r.stderr.strip())):
        check("differ" not in r.stderr, name + ": the restart warns: " + r.stderr.strip())
        same_files(a, ref, name + ": restart on 1 thread vs uninterrupted on 2")
    # A sweep over one key, a few steps per case.
    s = cut(scene, 5, 5)
    dt = float(s["time"]["dt"])
    write(s, os.path.join(d, "sweep.yaml"))
    sweep = os.path.join(d, "sweep")
    r, _ = run([rheo, "sweep", os.path.join(d, "sweep.yaml"), "--sweep", "time.dt=%r,%r" % (dt, 0.95 * dt),
                "-o", sweep, "-j", "2", "--threads", "1"])
    rows = open(os.path.join(sweep, "summary.csv")).read().splitlines()[1:] if os.path.exists(
        os.path.join(sweep, "summary.csv")) else []
    check(r.returncode == 0 and len(rows) == 2 and all(",finished,0," in x for x in rows),
          "%s: sweep over time.dt exit %d, summary %s: %s" % (name, r.returncode, rows, r.stderr.strip()[-400:]))
    print("  %s: %d steps %.1f s, %d steps %.1f s" % (name, n, ta, 2 * n, tr), flush=True)


def long_form(rheo, scene, name, work):
    out = os.path.join(work, name)
    r, t = run([rheo, "run", scene, "-o", out, "--threads", "2", "-q"])
    if not check(r.returncode == 0, "%s: full run exit %d: %s" % (name, r.returncode, r.stderr.strip()[-400:])):
        return
    check(open(os.path.join(out, "status")).read().strip() == "finished", name + ": status is not finished")
    r, _ = run([rheo, "check", os.path.join(out, "scene.resolved.yaml")])
    check(r.returncode == 0, "%s: rheo check of the resolved scene exit %d: %s" % (name, r.returncode, r.stderr.strip()))
    print("  %s: ran to its end in %.1f s" % (name, t), flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("rheo")
    ap.add_argument("configs")
    ap.add_argument("work")
    ap.add_argument("--long", action="store_true")
    ap.add_argument("--only", nargs="*", default=[])
    args = ap.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    scenes = []
    for root, _, files in os.walk(args.configs):
        scenes += [os.path.join(root, f) for f in files if f.endswith(".yaml")]
    scenes.sort()
    if args.only:
        scenes = [s for s in scenes if os.path.splitext(os.path.basename(s))[0] in args.only]
    start = time.time()
    for scene in scenes:
        name = os.path.relpath(scene, args.configs)[:-5].replace(os.sep, "_")
        print("== " + name, flush=True)
        (long_form if args.long else short_form)(args.rheo, scene, name, args.work)
    print("%d scenes in %.0f s, %d failures" % (len(scenes), time.time() - start, len(failures)))
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
