#!/usr/bin/python3
"""The source folders form layers: each includes only its own folder and those below it.

usage: layers.py REPO

    io/       scene reading, particle generation, output, the run driver, the `rheo` program
     |
    physics/  material laws, pair formulas, the effects and their declarations (the registry)
     |
    solver/   the engine: particles, neighbours, kernel, state, the effect interface, the step

A `#include "folder/..."` of a folder above the includer's is reported with its file and line.
The engine also names no effect: solver/ may not compare a string with an effect's name as the
declarations give it (`s.name = "..."` in physics/), as in `e->name() == "pressure"`.
Exit 0 when the layering holds, 1 otherwise.
"""
import os
import re
import sys

BELOW = {"solver": {"solver"}, "physics": {"solver", "physics"}, "io": {"solver", "physics", "io"}}


def main():
    repo = sys.argv[1]
    bad = []
    for folder, allowed in BELOW.items():
        for name in sorted(os.listdir(os.path.join(repo, folder))):
            path = os.path.join(folder, name)
            for n, line in enumerate(open(os.path.join(repo, path), encoding="utf-8"), 1):
                m = re.match(r'\s*#\s*include\s+"([a-z_]+)/', line)
                if m and m.group(1) not in allowed:
                    bad.append("%s:%d: %s includes %s/, a layer above it" % (path, n, folder, m.group(1)))
    # Effect names as the declarations give them (`.name = "..."` in physics/).
    names = set()
    for name in os.listdir(os.path.join(repo, "physics")):
        text = open(os.path.join(repo, "physics", name), encoding="utf-8").read()
        names.update(re.findall(r'\bs\.name\s*=\s*"([a-z_0-9]+)"', text))
    for name in sorted(os.listdir(os.path.join(repo, "solver"))):
        path = os.path.join("solver", name)
        for n, line in enumerate(open(os.path.join(repo, path), encoding="utf-8"), 1):
            code = line.split("//")[0]
            for lit in re.findall(r'(?:==|!=)\s*"([a-z_0-9]+)"', code) + re.findall(r'"([a-z_0-9]+)"\s*(?:==|!=)', code):
                if lit in names:
                    bad.append('%s:%d: the engine names the effect "%s"' % (path, n, lit))
    for b in bad:
        print(b)
    print("%d layering violations (%d effect names known)" % (len(bad), len(names)))
    return 1 if bad or not names else 0


if __name__ == "__main__":
    sys.exit(main())
