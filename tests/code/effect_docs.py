#!/usr/bin/python3
"""configs/README.md's effect tables are the ones `rheo help effects --table` prints.

usage: effect_docs.py RHEO README [--write]

Each table sits between `<!-- generated: rheo help effects --table NAME -->` and
`<!-- end of generated table -->`. Without --write: exit 0 when every table equals the
program's, 1 (with a diff) when one differs or a marker is missing. With --write: the tables in
README are replaced by the program's.
"""
import difflib
import re
import subprocess
import sys


def main():
    rheo, readme = sys.argv[1], sys.argv[2]
    write = "--write" in sys.argv[3:]
    text = open(readme, encoding="utf-8").read()
    bad = 0
    for table in ("options", "rules"):
        start = "<!-- generated: rheo help effects --table %s -->\n" % table
        end = "<!-- end of generated table -->"
        m = re.search(re.escape(start) + r"(.*?)" + re.escape(end), text, re.S)
        if not m:
            print("%s: no generated '%s' table (marker %r)" % (readme, table, start.strip()))
            bad += 1
            continue
        want = subprocess.run([rheo, "help", "effects", "--table", table], check=True, stdout=subprocess.PIPE,
                              text=True).stdout
        if m.group(1) == want:
            print("%s: the '%s' table agrees with rheo help effects (%d lines)" % (readme, table, want.count("\n")))
            continue
        if write:
            text = text[:m.start(1)] + want + text[m.end(1):]
            print("%s: '%s' table rewritten" % (readme, table))
            continue
        bad += 1
        print("%s: the '%s' table differs from `rheo help effects --table %s`:" % (readme, table, table))
        sys.stdout.writelines(difflib.unified_diff(m.group(1).splitlines(True), want.splitlines(True), "README", "rheo"))
    if write:
        open(readme, "w", encoding="utf-8").write(text)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
