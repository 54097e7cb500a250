#!/usr/bin/env python3
"""Writes the 22 Revolve2 v1 standard robots as multibrain body files.

Input: the fixtures measured from Revolve2 1.2.4 (robot/tests/fixtures/revolve2/v1_*.json).
Output: params/bodies/<name>.yaml. Only the tree (parent, slot, rotation) is taken; the tests
compare the geometry our builder computes with the fixture's MuJoCo geometry.

Usage: python3 tools/revolve2_bodies.py
"""
import json
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
KINDS = {"Core": "core", "Brick": "brick", "ActiveHinge": "hinge"}


def emit(node, children, modules, indent, out):
    pad = "  " * indent
    # canonical slot order of the body format
    order = ["front", "left", "back", "right", "attachment"]
    for slot in order:
        if slot not in children.get(node, {}):
            continue
        child = children[node][slot]
        m = modules[child]
        out.append(f"{pad}{slot}:")
        out.append(f"{pad}  type: {KINDS[m['type']]}")
        if m["rotation_quarter_turns"]:
            out.append(f"{pad}  rotation: {m['rotation_quarter_turns']}")
        emit(child, children, modules, indent + 1, out)


def main():
    for path in sorted((ROOT / "robot/tests/fixtures/revolve2").glob("v1_*.json")):
        data = json.loads(path.read_text())
        modules = {m["id"]: m for m in data["modules"]}
        children = {}
        for m in data["modules"]:
            if m["parent"] is not None:
                children.setdefault(m["parent"], {})[m["parent_slot_name"].lower()] = m["id"]
        name = path.stem[3:]
        out = [f"# Revolve2 v1 standard robot `{name}` ({data['source']}, revolve2 {data['revolve2']})", "core:"]
        emit(0, children, modules, 1, out)
        (ROOT / "params/bodies" / f"{name}.yaml").write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
