#!/usr/bin/env python3
"""Fails on an import circle among the modules of any crate of the workspace, and names it.

A crate's modules are its source files (`src/a.rs`, `src/a/mod.rs`, `src/a/b.rs`; `lib.rs`
and `main.rs` are the roots of their crates; each `src/bin/NAME.rs` and `src/bin/NAME/main.rs` is a crate of its own).
Every path a file names through `crate::`, `super::` or `self::` (in `use` trees and in
expressions) is resolved to the deepest module of that crate it reaches. An edge then joins
the two siblings under the deepest module that holds both files: `crate::run::PhaseName`
named in `store.rs` is the edge store -> run; `super::genome` named in `neat/mutation.rs` is
the edge mutation -> genome inside `neat`. A module naming its own ancestors or descendants
is no edge (a parent re-exports its children). Comments and string literals are skipped.

Usage: tools/module_cycles.py [CRATE_DIR ...]  (default: every crate of the workspace)
Prints each crate's module count and edge count; exits 1 if any crate has a circle."""
import pathlib
import re
import sys

from rust_source import strip

IDENT = r"[A-Za-z_][A-Za-z0-9_]*"
ROOT = pathlib.Path(__file__).resolve().parent.parent


def use_paths(tree, prefix):
    """Expands a `use` tree body (after `crate::` etc.) into full paths."""
    tree = tree.strip()
    if not tree.startswith("{"):
        m = re.match(rf"({IDENT}(\s*::\s*{IDENT})*)(\s*::\s*\{{)?", tree)
        if not m:
            return [prefix]
        segs = [s.strip() for s in m.group(1).split("::")]
        if m.group(3):
            return use_paths(tree[m.end() - 1 :], prefix + segs)
        return [prefix + segs]
    depth, start, parts = 0, 1, []
    for k, ch in enumerate(tree):
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
            if depth == 0:
                parts.append(tree[start:k])
                break
        elif ch == "," and depth == 1:
            parts.append(tree[start:k])
            start = k + 1
    paths = []
    for p in parts:
        if p.strip():
            paths += use_paths(p, prefix)
    return paths


def references(text):
    """Yields (anchor, segments): anchor is 'crate', 'super' (repeated) or 'self'."""
    for m in re.finditer(r"\buse\s+((?:crate|self|super)(?:\s*::\s*super)*)\s*::\s*([^;]*);", text):
        anchor = [s.strip() for s in m.group(1).split("::")]
        for path in use_paths(m.group(2), []):
            yield anchor, path
    for m in re.finditer(rf"(?<![A-Za-z0-9_:])((?:crate|super|self)(?:::super)*)((?:::{IDENT})+)", text):
        yield m.group(1).split("::"), m.group(2).strip(":").split("::")


def modules_of(src, root_file):
    """Maps module path tuples to files for the crate rooted at root_file."""
    mods = {(): root_file}
    todo = [((), root_file)]
    while todo:
        path, f = todo.pop()
        base = f.parent if f.name in ("lib.rs", "main.rs", "mod.rs") else f.with_suffix("")
        body = strip(f.read_text())
        for m in re.finditer(rf"^\s*(?:pub(?:\([a-z]+\))?\s+)?mod\s+({IDENT})\s*;", body, re.M):
            name = m.group(1)
            for cand in (base / f"{name}.rs", base / name / "mod.rs"):
                if cand.exists():
                    mods[path + (name,)] = cand
                    todo.append((path + (name,), cand))
                    break
    return mods


def edges_of(mods):
    edges = {}
    for here, f in mods.items():
        for anchor, segs in references(strip(f.read_text())):
            if anchor[0] == "crate":
                target = []
            else:
                is_dir = f.name in ("mod.rs", "lib.rs", "main.rs")
                target = list(here)
                ups = anchor.count("super")
                if not is_dir and ups == 0 and anchor == ["self"]:
                    pass
                target = target[: len(target) - ups] if ups <= len(target) else []
            full = target + segs
            while tuple(full) not in mods and full:
                full.pop()
            there = tuple(full)
            k = 0
            while k < min(len(here), len(there)) and here[k] == there[k]:
                k += 1
            if k == len(here) or k == len(there):
                continue
            parent = here[:k]
            edges.setdefault(parent, {}).setdefault(here[k], set()).add(there[k])
    return edges


def cycles(graph):
    """Strongly connected components of more than one node (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(set(graph) | {w for ws in graph.values() for w in ws}):
        if v not in index:
            visit(v)
    return out


def one_cycle(graph, comp):
    """A shortest circle through the component's first node, for the message."""
    start = comp[0]
    prev, frontier = {start: None}, [start]
    while frontier:
        nxt = []
        for v in frontier:
            for w in sorted(graph.get(v, ())):
                if w == start:
                    path = [v]
                    while prev[path[-1]] is not None:
                        path.append(prev[path[-1]])
                    return list(reversed(path)) + [start]
                if w in comp and w not in prev:
                    prev[w] = v
                    nxt.append(w)
        frontier = nxt
    return comp


def crate_roots(crate):
    src = crate / "src"
    roots = [src / n for n in ("lib.rs", "main.rs") if (src / n).exists()]
    if (src / "bin").exists():
        roots += sorted((src / "bin").glob("*.rs")) + sorted((src / "bin").glob("*/main.rs"))
    return roots


def main():
    crates = [pathlib.Path(a).resolve() for a in sys.argv[1:]]
    if not crates:
        crates = sorted({p.parent.parent for p in ROOT.glob("*/src/lib.rs")} |
                        {p.parent.parent for p in ROOT.glob("*/src/main.rs")} | {ROOT})
    bad = 0
    for crate in crates:
        for root_file in crate_roots(crate):
            mods = modules_of(root_file.parent, root_file)
            edges = edges_of(mods)
            name = root_file.relative_to(ROOT)
            count = sum(len(ws) for g in edges.values() for ws in g.values())
            found = []
            for parent, graph in sorted(edges.items()):
                for comp in cycles(graph):
                    where = "::".join(parent) or "crate"
                    found.append(f"  in {where}: {' -> '.join(one_cycle(graph, comp))}"
                                 f" (all of {', '.join(comp)})")
            print(f"{name}: {len(mods)} modules, {count} edges, {len(found)} circles")
            for line in found:
                print(line)
            bad += len(found)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
