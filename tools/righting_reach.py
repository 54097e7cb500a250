"""What a robot lying on its back can reach: can any limb get past the core's back, into the
ground it lies on, to lever itself over?

A robot on its back rests on the core's top face, so the ground is the plane z = +h/2 of the
core's frame (h the core's height). A limb levers the core up only if some configuration of
the hinges puts a part of the limb beyond that plane. For each robot this samples hinge
configurations (every hinge at -range, 0 or +range in turn, then `--samples` uniform random
ones, seeded) and reports the farthest any non-core box corner gets past the core's back
(`reach`, m; 0 or less: no limb reaches the ground beside a core lying flat on its back),
which hinge moves it there, and the robot's righting result if its archive has one. The
kinematics are the URDF's (`Body.urdf()`, whose frames are the physics' rigid links), read
with the package.

    python tools/righting_reach.py ARTIFACT... [--samples 20000] [--righting ARCHIVE]

With `--righting`, each artifact `.../seed-NN.yaml` is set beside `ARCHIVE/seed-NN/righting.json`
(`trainer righting --json`).
"""

import argparse
import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

import multibrain as mb


def rot(rpy):
    r, p, y = rpy
    cx, sx, cy, sy, cz, sz = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def axis_angle(axis, q):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(q) * k + (1 - math.cos(q)) * k @ k


def floats(s):
    return [float(v) for v in s.split()]


def parse(urdf):
    root = ET.fromstring(urdf)
    boxes = {}
    for link in root.iter("link"):
        corners = []
        for c in link.iter("collision"):
            o = c.find("origin")
            size = np.array(floats(c.find("geometry/box").get("size")))
            r, t = rot(floats(o.get("rpy"))), np.array(floats(o.get("xyz")))
            for sx in (-1, 1):
                for sy in (-1, 1):
                    for sz in (-1, 1):
                        corners.append(r @ (size / 2 * np.array([sx, sy, sz])) + t)
        boxes[link.get("name")] = np.array(corners)
    joints = []
    for j in root.iter("joint"):
        o = j.find("origin")
        joints.append(
            dict(
                name=j.get("name"),
                parent=j.find("parent").get("link"),
                child=j.find("child").get("link"),
                r=rot(floats(o.get("rpy"))),
                t=np.array(floats(o.get("xyz"))),
                axis=floats(j.find("axis").get("xyz")),
                range=float(j.find("limit").get("upper")),
            )
        )
    return boxes, joints


def farthest(boxes, joints, q):
    """The largest z (core frame) of any non-core box corner at hinge angles `q`."""
    pose = {"core": (np.eye(3), np.zeros(3))}
    best = -np.inf
    for k, j in enumerate(joints):  # parents come before children in the URDF
        pr, pt = pose[j["parent"]]
        r = pr @ j["r"] @ axis_angle(j["axis"], q[k])
        t = pr @ j["t"] + pt
        pose[j["child"]] = (r, t)
        z = (boxes[j["child"]] @ r.T + t)[:, 2].max()
        best = max(best, z)
    return best


def reach(body, samples, seed=1):
    boxes, joints = parse(body.urdf())
    top = boxes["core"][:, 2].max()
    n = len(joints)
    configs = [np.zeros(n)]
    for k in range(n):
        for s in (-1, 1):
            q = np.zeros(n)
            q[k] = s * joints[k]["range"]
            configs.append(q)
    rng = np.random.default_rng(seed)
    ranges = np.array([j["range"] for j in joints])
    configs += list(rng.uniform(-1, 1, size=(samples, n)) * ranges)
    values = [farthest(boxes, joints, q) for q in configs]
    k = int(np.argmax(values))
    return values[k] - top, configs[k]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("artifacts", nargs="+")
    ap.add_argument("--samples", type=int, default=20000)
    ap.add_argument("--righting", default=None, help="an archive holding seed-NN/righting.json")
    a = ap.parse_args()
    print("| robot | hinges | reach past the core's back (m) | righting alone |")
    print("|---|---|---|---|")
    for path in a.artifacts:
        robot = mb.Artifact.load(path)
        r, _ = reach(robot.body, a.samples)
        result = "-"
        if a.righting:
            j = json.loads((Path(a.righting) / Path(path).stem / "righting.json").read_text())
            result = f"{j['upright']} of {len(j['trials'])}"
        print(f"| {path} | {robot.body.hinge_count} | {r:+.4f} | {result} |")


if __name__ == "__main__":
    main()
