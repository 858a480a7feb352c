#!/usr/bin/python3
"""Two rheo binaries give the same results on every shipped scene (a refactoring check).

usage: same_results.py OLD_RHEO NEW_RHEO CONFIGS WORK [--steps N] [--only NAME ...]

Each scene of CONFIGS (and its subfolders) is cut to N steps (default 200; fewer for the
largest) with a frame every N/4 steps, run by both binaries on 2 threads, and their thermo.csv
and every frame compared byte for byte. Exit 0 when all agree, 1 otherwise.
"""
import argparse
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from round_trip import SHORT_STEPS, cut, failures, same_files, write  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("configs")
    ap.add_argument("work")
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--only", nargs="*", default=[])
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    scenes = []
    for root, _, files in os.walk(a.configs):
        scenes += [os.path.join(root, f) for f in sorted(files) if f.endswith(".yaml")]
    compared = 0
    for scene in sorted(scenes):
        name = os.path.relpath(scene, a.configs)[:-5].replace(os.sep, "_")
        if a.only and name not in a.only:
            continue
        n = min(a.steps, SHORT_STEPS.get(os.path.basename(scene), a.steps))
        d = os.path.join(a.work, name)
        os.makedirs(d)
        write(cut(scene, n, max(1, n // 4)), os.path.join(d, "scene.yaml"))
        ok = True
        for tag, rheo in (("old", a.old), ("new", a.new)):
            r = subprocess.run([rheo, "run", os.path.join(d, "scene.yaml"), "-o", os.path.join(d, tag),
                                "--threads", "2", "-q"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            if r.returncode != 0:
                failures.append("%s: %s binary exit %d: %s" % (name, tag, r.returncode, r.stderr.strip()[-300:]))
                print("  FAIL: " + failures[-1], flush=True)
                ok = False
        if ok and same_files(os.path.join(d, "old"), os.path.join(d, "new"), name):
            compared += 1
            print("  %s: %d steps, thermo.csv and %d frames identical" %
                  (name, n, len(os.listdir(os.path.join(d, "new", "frames")))), flush=True)
    print("%d scenes identical, %d failures" % (compared, len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
