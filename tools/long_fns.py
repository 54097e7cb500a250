#!/usr/bin/env python3
"""Lists functions longer than a limit (default 80 lines) in the workspace's library and binary
sources, outside `mod tests`, tests/, benches/ and examples/. A function's length is counted
from its `fn` line to its body's closing brace, found by counting braces outside comments and
literals (a one-line function is one line; a nested function is measured on its own too).

Usage: tools/long_fns.py [--limit N] [--allow FILE:FN ...]; exits 1 if any is over the limit
and not allowed."""
import pathlib
import re
import sys

from rust_source import strip

FN = re.compile(r"^([ \t]*)(pub(\([a-z]+\))? )?(const )?(async )?(unsafe )?(extern \"C\" )?fn ([A-Za-z0-9_]+)", re.M)
TESTS = re.compile(r"^[ \t]*mod tests\s*\{", re.M)


def closing(text, at):
    """Index of the brace that closes the one at `at`."""
    depth = 0
    for k in range(at, len(text)):
        if text[k] == "{":
            depth += 1
        elif text[k] == "}":
            depth -= 1
            if depth == 0:
                return k
    return len(text) - 1


def functions(path):
    """(name, first line, lines) of every function with a body, nested ones included, outside
    `mod tests`; a function runs from its `fn` line to the line of its body's closing brace."""
    text = strip(path.read_text())
    skip = []
    for t in TESTS.finditer(text):
        skip.append((t.start(), closing(text, t.end() - 1)))
    for m in FN.finditer(text):
        if any(a <= m.start() <= b for a, b in skip):
            continue
        # The body's brace: the first `{` outside the signature's parentheses and angle brackets
        # (a `;` first means a declaration without a body).
        k, depth = m.end(), 0
        while k < len(text):
            ch = text[k]
            if ch in "([":
                depth += 1
            elif ch in ")]":
                depth -= 1
            elif depth == 0 and ch in "{;":
                break
            k += 1
        if k >= len(text) or text[k] == ";":
            continue
        first = text.count("\n", 0, m.start()) + 1
        last = text.count("\n", 0, closing(text, k)) + 1
        yield m.group(8), first, last - first + 1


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
        if rel.parts[0] in ("target", "vendor"):  # vendor/: published crates, not ours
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
