#!/usr/bin/env python3
"""Lists functions longer than a limit (default 80 lines) in the workspace's library and binary
sources, outside `#[cfg(test)]` modules, tests/, benches/ and examples/. rustfmt puts a
function's closing brace at its `fn` line's indentation, which is what this relies on.

Usage: tools/long_fns.py [--limit N] [--allow FILE:FN ...]; exits 1 if any is over the limit
and not allowed."""
import pathlib
import re
import sys

FN = re.compile(r"^(\s*)(pub(\([a-z]+\))? )?(const )?(async )?fn ([A-Za-z0-9_]+)")
TESTS = re.compile(r"^(\s*)mod tests \{")


def functions(path):
    lines = path.read_text().splitlines()
    i = 0
    while i < len(lines):
        t = TESTS.match(lines[i])
        if t:
            close = t.group(1) + "}"
            i += 1
            while i < len(lines) and lines[i] != close:
                i += 1
            continue
        m = FN.match(lines[i])
        if m and not lines[i].rstrip().endswith(";"):
            close = m.group(1) + "}"
            j = i
            while j < len(lines) and lines[j].rstrip() != close:
                j += 1
            yield m.group(6), i + 1, j - i + 1
            i = j
        i += 1


def main():
    args = sys.argv[1:]
    limit = 80
    allowed = set()
    while args:
        a = args.pop(0)
        if a == "--limit":
            limit = int(args.pop(0))
        elif a == "--allow":
            while args and not args[0].startswith("--"):
                allowed.add(args.pop(0))
    root = pathlib.Path(__file__).resolve().parent.parent
    over = []
    for path in sorted(root.glob("**/src/**/*.rs")):
        rel = path.relative_to(root)
        if rel.parts[0] == "target":
            continue
        for name, line, length in functions(path):
            if length > limit:
                over.append((length, f"{rel}:{line}", f"{rel}:{name}"))
    bad = 0
    for length, at, key in sorted(over, reverse=True):
        mark = "allowed" if key in allowed else "TOO LONG"
        bad += key not in allowed
        print(f"{length:5} {at} {key.split(':')[1]} ({mark})")
    sys.exit(1 if bad else 0)


main()
