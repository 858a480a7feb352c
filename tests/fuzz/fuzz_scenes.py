#!/usr/bin/env python3
"""Structural fuzzer over rheo's scene reader and command line (tests/fuzz/README.md).

Case k of seed S is made by random.Random(f"{S}:{k}") alone, so any case reproduces on its own
(`--only K`), whatever the number of workers. Each case mutates one scene of configs/ or
tests/inputs/ (at the parsed level or as text), runs one rheo command under an address-space
and a time limit, and must obey the rule: no signal, no time-out, exit code 0 or 2 (3 from a run
whose step blew up), and on exit 2 at least one stderr line `FILE[:LINE:COL]: error: ...`;
`rheo run` that exits 2 leaves no output folder. A broken rule prints the case id, the command
and the folder where the case's files are kept.

Usage: fuzz_scenes.py --rheo PATH --root REPO --work DIR [--cases N] [--seed S] [--jobs 2]
"""
import argparse
import copy
import os
import random
import re
import resource
import shlex
import shutil
import signal
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor

import yaml

ERROR_LINE = re.compile(r"^\S.*?(:\d+:\d+)?: error: .+")
SANITIZER = re.compile(r"ERROR: (Address|Leak)Sanitizer|runtime error:|SUMMARY: UndefinedBehaviorSanitizer")

# Raw YAML texts put in place of a value; they are spliced in after yaml.dump through a
# placeholder, so that spellings PyYAML would normalise (1e400, 0x10, '~') reach rheo as written.
RAW_VALUES = [
    ".inf", "-.inf", ".nan", ".NaN", "1e400", "-1e400", "99999999999999999999", "-99999999999999999999",
    "1e308", "1e-320", "-1", "0", "-0", "0.0", "1e12", "-1e12", "4294967296", "9223372036854775808",
    "0x10", "0o17", "1_000", "+5", "1.5", "2", "3", "yes", "no", "true", "false", "~", "null", "''",
    "'1'", "[]", "{}", "[1, 2]", "[1, 2, 3]", "[1, 2, 3, 4]", "{a: 1}", "{type: box}", "[[1], [2]]",
    "[.inf, 0]", "[0, .nan]", "[1e400, 1]", "box", "quintic", "water", "fluid", "solid", "periodic",
    "!!binary aGVsbG8=", "!!str 1", "!!int 1", "!!float x", "!custom 3", "\"\\u0000\"", "\"\\xff\"",
    "x = 1 + y", "sin(x)", "1/0", "exp(1000)", "sqrt(-1)", "log(0)", "(((((1)))))", "x^x^x^x",
]
LONG_STRINGS = ["a" * 5000, "x" * 200000, "[" * 3000, "{a: " * 2000, "9" * 5000, "1e" + "9" * 500]
KEY_NAMES = ["", "a", "type", "name", "materials", "bodies", "effects", "time", "steps", "dt",
             "spacing", "density", "1", "null", "<<", "über", "k" * 300, "end_time", "every_steps"]
YAML_CHARS = list(":[]{},&*!|>'\"%@`#-? \t\n\\") + ["\x00", "\xff", "\r", "&a", "*a", "<<: ", "---\n", "...\n"]
THREADS = ["1", "2", "0", "-1", "-2147483649", "1000000", "99999999999999999999", "x", "", "1.5", "2e3", "3"]
JOBS = ["1", "2", "0", "-1", "99999999999999999999", "x", "", "1000000"]
EXPRESSIONS = ["x", "sin(x)*y", "1/0", "0/0", "log(0)", "sqrt(-1)", "exp(1000)", "1e999", "1e-999", ".", "1e",
               "((1)", "x y", "t", "pi^pi^pi", "x^-1", "(" * 5000 + "1" + ")" * 5000, "-" * 5000 + "1",
               "+".join(["x"] * 3000), "^".join(["2"] * 3000), "sin", "sin(", "abs(x)-", "\x00", "\u00fc", "", " ",
               "tanh(y)*1e308*1e308", "0x10", "1..2", "x" * 2000]
SET_VALUES = RAW_VALUES + ["[", "{", "'", "\"", ":", "- a", "a: b: c", "&x 1", "*x", "!", "|"]


class Case:
    def __init__(self):
        self.args = []          # rheo arguments, with {scene} and {out} placeholders
        self.scene_text = None  # the mutated scene (None: the command names no scene file)
        self.kind = ""
        self.is_run = False


def walk(node, path=(), seen=None):
    """Every (path, value) below node, maps and lists alike, each container once (cycles)."""
    seen = set() if seen is None else seen
    yield path, node
    if isinstance(node, (dict, list)):
        if id(node) in seen:
            return
        seen.add(id(node))
    if isinstance(node, dict):
        for k, v in list(node.items()):
            yield from walk(v, path + (k,), seen)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from walk(v, path + (i,), seen)


def parent_of(root, path):
    cur = root
    for p in path[:-1]:
        cur = cur[p]
    return cur


def dotted(path):
    return ".".join(str(p) for p in path)


class Raw:
    """Placeholders that become raw YAML text after dumping."""

    def __init__(self):
        self.texts = {}

    def __call__(self, text):
        tag = f"RAWPLACEHOLDER{len(self.texts)}X"
        self.texts[tag] = text
        return tag

    def splice(self, dumped):
        for tag, text in self.texts.items():
            if "\n" in text or len(text) > 1000:
                text = yaml.safe_dump(text, default_style='"', width=float("inf")).strip()
                if text.endswith("\n..."):
                    text = text[:-4]
            dumped = dumped.replace(tag, text)
        return dumped


def shapes(rng, raw):
    """One replacement value of some other YAML shape or a hostile number or string."""
    pick = rng.random()
    if pick < 0.55:
        return raw(rng.choice(RAW_VALUES))
    if pick < 0.65:
        return raw(rng.choice(LONG_STRINGS))
    return rng.choice([None, "", [], {}, [None], {"a": None}, rng.uniform(-1e6, 1e6), rng.randint(-10, 10),
                       -rng.random(), [rng.random()] * rng.randint(0, 5), {"type": rng.choice(["box", "x"])}])


def mutate_structure(rng, root, raw):
    """One to three structural mutations of the parsed scene, in place (root may be replaced)."""
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        nodes = list(walk(root))
        path, value = rng.choice(nodes)
        op = rng.choice(["replace", "replace", "replace", "delete", "duplicate", "rename", "alias",
                         "alias", "cycle", "wrap", "empty_container", "expression"])
        if op == "expression" and isinstance(root, dict) and isinstance(root.get("bodies"), list) and root["bodies"]:
            # Velocity and temperature given as expressions (io/expression.cpp).
            body = rng.choice(root["bodies"])
            if isinstance(body, dict):
                exprs = [rng.choice(EXPRESSIONS) for _ in range(rng.choice([1, 2, 2, 3]))]
                if rng.random() < 0.5:
                    body["velocity"] = {"expression": exprs}
                else:
                    body["temperature"] = {"expression": exprs[0]}
            continue
        if not path:
            if op == "replace":
                return shapes(rng, raw)
            continue
        parent = parent_of(root, path)
        key = path[-1]
        if op == "replace":
            parent[key] = shapes(rng, raw)
        elif op == "delete":
            del parent[key]
        elif op == "duplicate" and isinstance(parent, dict):
            # A second entry that dumps under the same key: a duplicate key in the text.
            parent[raw_key(raw, key)] = copy.deepcopy(value) if rng.random() < 0.5 else shapes(rng, raw)
        elif op == "duplicate":
            parent.insert(key, copy.deepcopy(value))
        elif op == "rename" and isinstance(parent, dict):
            new = rng.choice(KEY_NAMES + [str(key)[:-1], str(key) + "s", str(key).upper(), rng.choice([1, 0.5, None, True])])
            v = parent.pop(key)
            parent[new] = v
        elif op == "alias":
            # The same object at two places: PyYAML writes an anchor and an alias.
            other_path, other = rng.choice(nodes)
            if other_path[:len(path)] != path:
                parent[key] = other
        elif op == "cycle" and isinstance(value, (dict, list)):
            # A node that contains itself (an alias to its own anchor).
            if isinstance(value, dict):
                value[rng.choice(list(value) or ["a"])] = value
            else:
                value.append(value)
        elif op == "wrap":
            parent[key] = rng.choice([[value], {"value": value}, [value, value]])
        elif op == "empty_container":
            parent[key] = rng.choice([[], {}, [[]], [{}]])
    return root


def raw_key(raw, key):
    return raw(key if isinstance(key, str) else yaml.safe_dump(key).strip().removesuffix("\n..."))


def dump(root, raw):
    try:
        text = yaml.dump(root, default_flow_style=None, sort_keys=False, allow_unicode=True, width=100)
    except (RecursionError, yaml.YAMLError):
        text = "{}\n"
    return raw.splice(text)


def mutate_text(rng, text):
    data = bytearray(text.encode("utf-8", "surrogateescape"))
    for _ in range(rng.choice([1, 1, 2, 4, 8])):
        op = rng.choice(["flip", "flip", "insert", "delete", "truncate", "dup_line", "drop_line", "indent", "tab"])
        if not data:
            break
        at = rng.randrange(len(data))
        if op == "flip":
            data[at] = rng.randrange(256) if rng.random() < 0.5 else data[at] ^ (1 << rng.randrange(8))
        elif op == "insert":
            data[at:at] = rng.choice(YAML_CHARS).encode("utf-8", "surrogateescape")
        elif op == "delete":
            del data[at:at + rng.randint(1, 20)]
        elif op == "truncate":
            del data[at:]
        else:
            lines = data.split(b"\n")
            i = rng.randrange(len(lines))
            if op == "dup_line":
                lines.insert(i, lines[i])
            elif op == "drop_line":
                del lines[i]
            elif op == "indent":
                lines[i] = b" " * rng.choice([1, 2, 3, 4]) + lines[i] if rng.random() < 0.5 else lines[i].lstrip()
            else:
                lines[i] = b"\t" + lines[i]
            data = bytearray(b"\n".join(lines))
    return bytes(data)


def tiny_run(root):
    """The scene made to run one step (a valid case finishes in a moment)."""
    if isinstance(root, dict) and isinstance(root.get("time"), dict):
        root["time"].pop("end_time", None)
        root["time"]["steps"] = 1
    return root


def set_arg(rng, root):
    """A --set whose key is a path of the scene (or a made-up one) and whose value is hostile."""
    paths = [p for p, _ in walk(root) if p] or [("time",)]
    path = dotted(rng.choice(paths)) if rng.random() < 0.85 else rng.choice(["", ".", "a..b", "x.y.z", "bodies.99",
                                                                            "bodies.-1", "bodies.x", "time..steps",
                                                                            "materials.0", "=", "k" * 2000])
    return f"{path}={rng.choice(SET_VALUES + LONG_STRINGS[:1])}"


def make_case(seed, k, scenes):
    rng = random.Random(f"{seed}:{k}")
    base_path = rng.choice(scenes)
    with open(base_path, encoding="utf-8", errors="surrogateescape") as f:
        base_text = f.read()
    try:
        root = yaml.safe_load(base_text)
    except yaml.YAMLError:
        root = None
    c = Case()
    command = rng.choices(["check", "run", "sweep"], weights=[80, 17, 3])[0]
    c.is_run = command == "run"
    raw = Raw()
    if command != "check" and root is not None:
        root = tiny_run(root)
    how = rng.choice(["structure", "structure", "structure", "text", "set", "none"]) if root is not None else "text"
    if how == "structure":
        c.scene_text = dump(mutate_structure(rng, copy.deepcopy(root), raw), raw)
    elif how == "text":
        start = dump(root, Raw()) if command != "check" and root is not None else base_text
        c.scene_text = mutate_text(rng, start)
    else:
        c.scene_text = dump(root, raw) if command != "check" else base_text
    c.kind = f"{command}/{how} of {os.path.relpath(base_path)}"
    sets = [set_arg(rng, root if root is not None else {}) for _ in range(rng.choice([0, 0, 1, 1, 2]))] \
        if how in ("set", "none") or rng.random() < 0.1 else []
    if command == "check":
        c.args = ["check", "{scene}"]
    elif command == "run":
        threads = rng.choice(THREADS) if rng.random() < 0.4 else "1"
        c.args = ["run", "{scene}", "-o", "{out}", "--threads", threads, "-q"]
        if rng.random() < 0.1:
            c.args += rng.choice([["-f"], ["-v"], ["--progress"], ["--no-progress"], ["--restart", "{out}"],
                                  ["--bogus"], ["-o"], ["--threads"]])
    else:
        paths = [dotted(p) for p, _ in walk(root or {}) if p] or ["time.dt"]
        key = rng.choice(paths + ["", "x.y", "bodies.5.name"])
        values = ",".join(rng.choice(SET_VALUES) for _ in range(rng.randint(1, 3)))
        c.args = ["sweep", "{scene}", "--sweep", f"{key}={values}", "-o", "{out}", "--threads", "1"]
        c.args += ["-j", rng.choice(JOBS) if rng.random() < 0.4 else "2"]
        if rng.random() < 0.3:
            c.args += ["--emit", rng.choice(["parallel", "slurm", "x"])]
        if rng.random() < 0.2:
            c.args += ["--metrics", rng.choice(["", ",", "kinetic_energy,x", "a" * 300])]
    for s in sets:
        c.args += ["--set", s]
    return c


def limit_resources(mem_bytes):
    def apply():
        os.setsid()
        if mem_bytes:
            resource.setrlimit(resource.RLIMIT_AS, (mem_bytes, mem_bytes))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def run_case(job):
    seed, k, scenes, rheo, work, mem_bytes, time_limit = job
    c = make_case(seed, k, scenes)
    box = os.path.join(work, f"w{os.getpid()}")
    shutil.rmtree(box, ignore_errors=True)
    os.makedirs(box)
    scene = os.path.join(box, "scene.yaml")
    out = os.path.join(box, "out")
    with open(scene, "wb") as f:
        f.write(c.scene_text if isinstance(c.scene_text, bytes) else c.scene_text.encode("utf-8", "surrogateescape"))
    args = [a.replace("{scene}", "scene.yaml").replace("{out}", "out") for a in c.args]
    start = time.monotonic()
    proc = subprocess.Popen([rheo] + args, cwd=box, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            stdin=subprocess.DEVNULL, preexec_fn=limit_resources(mem_bytes))
    try:
        out_text, err = proc.communicate(timeout=time_limit)
        rc = proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out_text, err = proc.communicate()
        rc = "timeout"
    seconds = time.monotonic() - start
    err = err.decode("utf-8", "replace")
    problem = judge(c, rc, err, out_text.decode("utf-8", "replace"), out)
    if problem is None:
        return k, None, seconds
    keep = os.path.join(work, "failures", f"case_{seed}_{k}")
    shutil.rmtree(keep, ignore_errors=True)
    os.makedirs(keep)
    shutil.copy(scene, os.path.join(keep, "scene.yaml"))
    cmd = "rheo " + " ".join(shlex.quote(a) for a in args)
    with open(os.path.join(keep, "command.txt"), "w") as f:
        f.write(f"{cmd}\n# {c.kind}\n# {problem}\n{err}")
    return k, (problem, c.kind, cmd, keep, err[-2000:]), seconds


def judge(c, rc, err, out_text, out):
    if SANITIZER.search(err):
        return "sanitizer report"
    if rc == "timeout":
        return "time-out"
    if rc < 0:
        return f"killed by signal {signal.Signals(-rc).name}"
    if rc == 3 and c.args[0] == "run":
        # The failure is logged on stdout, or only in the folder's log.txt with -q.
        log = os.path.join(out, "log.txt")
        logged = open(log, errors="replace").read() if os.path.exists(log) else ""
        if "error: numerical failure" in err + out_text + logged:
            return None
    if c.args[0] == "sweep":
        # The sweep's own line per case: each case must obey the rule of `rheo run` too.
        codes = {int(x) for x in re.findall(r"\(exit (-?\d+)\)", out_text)}
        if codes - {0, 2, 3}:
            return f"a sweep case exited with {sorted(codes - {0, 2, 3})}"
        if rc == 1 and 3 in codes:
            return None
    if rc not in (0, 2):
        return f"exit code {rc}"
    if rc == 2:
        if not any(ERROR_LINE.match(line) for line in err.splitlines()):
            return "exit 2 without a 'FILE[:LINE:COL]: error: ...' line"
        if c.is_run and os.path.exists(out):
            return "rheo run exited 2 but left the output folder"
    return None


def find_scenes(root):
    found = []
    for top in ("configs", os.path.join("tests", "inputs")):
        for d, _, files in os.walk(os.path.join(root, top)):
            found += [os.path.join(d, f) for f in files if f.endswith((".yaml", ".yml"))]
    return sorted(found)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rheo", required=True)
    ap.add_argument("--root", required=True, help="the repository (scenes under configs/ and tests/inputs/)")
    ap.add_argument("--work", required=True, help="scratch folder; failures are kept in WORK/failures")
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--first", type=int, default=0, help="first case id")
    ap.add_argument("--only", type=int, action="append", help="run only this case id (repeatable)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--memory-gb", type=float, default=6.0, help="RLIMIT_AS per case; 0: none (sanitizer builds)")
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--show", type=int, default=20, help="failures printed in full")
    a = ap.parse_args()
    rheo = os.path.abspath(a.rheo)
    work = os.path.abspath(a.work)
    shutil.rmtree(os.path.join(work, "failures"), ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    scenes = find_scenes(os.path.abspath(a.root))
    ids = a.only or range(a.first, a.first + a.cases)
    mem = int(a.memory_gb * 2**30)
    jobs = [(a.seed, k, scenes, rheo, work, mem, a.time_limit) for k in ids]
    start = time.monotonic()
    failures, slowest = [], (0.0, -1)
    with ProcessPoolExecutor(max_workers=a.jobs) as pool:
        for done, (k, fail, seconds) in enumerate(pool.map(run_case, jobs, chunksize=8), 1):
            slowest = max(slowest, (seconds, k))
            if done % 5000 == 0:  # the long form's progress
                print(f"{done} of {len(jobs)} cases in {time.monotonic() - start:.0f} s, {len(failures)} failed",
                      flush=True)
            if fail:
                failures.append((k, fail))
                if len(failures) <= a.show:
                    problem, kind, cmd, keep, err = fail
                    print(f"FAIL case {k} (seed {a.seed}): {problem}\n  {kind}\n  {cmd}\n  kept in {keep}\n"
                          + "".join("    | " + line + "\n" for line in err.splitlines()[-8:]), flush=True)
    print(f"{len(jobs)} cases (seed {a.seed}, {len(scenes)} scenes) in {time.monotonic() - start:.0f} s, "
          f"{len(failures)} failed; slowest case {slowest[1]} ({slowest[0]:.1f} s)")
    if failures:
        print("failed case ids:", " ".join(str(k) for k, _ in failures[:200]))
        print(f"reproduce one: {sys.argv[0]} --rheo {a.rheo} --root {a.root} --work {a.work} --seed {a.seed} --only ID")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
