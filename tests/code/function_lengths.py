#!/usr/bin/python3
"""Functions longer than a limit in solver/, physics/ and io/ (default 80 lines).

usage: function_lengths.py REPO [--limit N] [--check]

A function is a definition that starts at the beginning of a line (namespace scope, or a member
defined inside its class at two spaces) and ends at its matching closing brace. Lists every one
longer than the limit, longest first. A function may stay longer when the comment line just
above its definition (and its template line) has a line starting `// long:` with the reason. With --check, exit 1 if any other is over the limit.
"""
import os
import re
import sys

START = re.compile(r"^(  )?[A-Za-z_][\w:<>,\s\*&~]*\b([\w:~]+)\s*\([^;]*$")


def code_only(line):
    """The line without comments, string and character literals (their braces do not count)."""
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])'", "''", line)
    return line.split("//")[0]


def functions(path):
    lines = [code_only(l) for l in open(path, encoding="utf-8").read().split("\n")]
    raw = open(path, encoding="utf-8").read().split("\n")
    k = 0
    while k < len(lines):
        line = lines[k]
        m = START.match(line)
        if not m or line.strip().startswith(("return", "else", "if", "for", "while", "switch", "#")):
            k += 1
            continue
        # The signature may go on over a few lines; the body opens with "{" at its end.
        j = k
        while j < len(lines) and "{" not in lines[j] and ";" not in lines[j] and j - k < 6:
            j += 1
        if j >= len(lines) or "{" not in lines[j] or ";" in lines[j].split("{")[0]:
            k += 1
            continue
        depth = 0
        end = j
        for e in range(j, len(lines)):
            depth += lines[e].count("{") - lines[e].count("}")
            if depth <= 0:
                end = e
                break
        b = k - 1
        while b > 0 and raw[b].startswith("template"):
            b -= 1
        reason = ""
        while b >= 0 and raw[b].strip().startswith("//"):
            if raw[b].strip().startswith("// long:"):
                reason = raw[b].strip()
            b -= 1
        yield m.group(2), k + 1, end - k + 1, reason.startswith("// long:")
        k = end + 1


def main():
    repo = sys.argv[1]
    limit = int(sys.argv[sys.argv.index("--limit") + 1]) if "--limit" in sys.argv else 80
    found = []
    for folder in ("solver", "physics", "io"):
        for name in sorted(os.listdir(os.path.join(repo, folder))):
            if name.endswith((".cpp", ".hpp")):
                for fn, line, n, excused in functions(os.path.join(repo, folder, name)):
                    if n > limit:
                        found.append((n, "%s/%s:%d" % (folder, name, line), fn, excused))
    bad = 0
    for n, where, fn, excused in sorted(found, reverse=True):
        print("%4d lines  %s  %s%s" % (n, where, fn, "  (reason given)" if excused else ""))
        bad += not excused
    print("%d functions over %d lines, %d without a written reason" % (len(found), limit, bad))
    return 1 if "--check" in sys.argv and bad else 0


if __name__ == "__main__":
    sys.exit(main())
