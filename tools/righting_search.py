"""Why a robot does not right itself: its body, or the brain it learned? Searches that are not
phase 2's, on the same body, physics and poses.

A committed righting brain is a CPG whose weights a HyperNEAT CPPN gives (`trainer extend`).
When it does not right a body, either the body cannot get up (its hinges, their range and
torque against its weight) or the learner did not find the motion. Three searches, each with
CMA-ES (`pip install cma`), tell them apart:

- `plan` (the default): the hinge targets themselves, an open-loop plan of `--knots` values
  per hinge (one every `--every` s, linear between them, the last held; each a share of the
  servo's range through tanh; from 0 at the start, as a CPG starts), from the robot's first righting pose (its archive's
  `righting.json`, trial 0's roll, pitch and heading), scored by the righting measure
  (`fitness::righting`: (u_T + mean u) / 2, u the core's up axis's world z). It stops as
  soon as a plan is upright by the tree's rule (tilted under 0.6 rad for 1 s, `Righting`'s
  defaults): can this body get up at all, from one pose?
- `--feedback`: the plan plus a linear map of the world's down direction in the core's frame
  (2 values per hinge), so it knows which way it leans; searched over `--train-poses` poses
  of its own (`Scenario.lying`, seeds 1000...), their mean measure, the whole budget.
- `--cpg`: the CPG vector itself (`Brain.to_vector`'s layout, 5 weights per hinge and 2 per
  neighbouring pair) instead of the CPPN that gives it, scored by phase 2's own objective
  (`multibrain.evaluate(..., "right", params, beside=...)`: the artifact's parameters, poses
  and tree); `--no-bias` holds the biases at 0, as the CPPN does.

Each result is then judged from the archive's 30 poses (`trainer righting`'s): the plan played
open loop, the CPG brain in the robot's whole controller from the tree's start, as `trainer
righting` runs it.

    python tools/righting_search.py ARTIFACT... --righting ARCHIVE [--cpg] [--evaluations N]

Each artifact `.../seed-NN.yaml` is paired with `ARCHIVE/seed-NN/righting.json`. Deterministic
from `--seed`.
"""

import argparse
import json
import math
import time
from pathlib import Path

import cma
import numpy as np
import yaml

import multibrain as mb

LEVEL, SETTLE = 0.6, 1.0
RIGHT = "right"  # the righting brain's name


def scenario(pose):
    roll, pitch, heading = pose
    return mb.Scenario.from_yaml(
        f"targets: []\nstart: {{ x: 0.0, y: 0.0, heading: {heading!r}, roll: {roll!r}, pitch: {pitch!r} }}\n"
    )


def upright_at(ups, period):
    """When the core has been within LEVEL of upright for SETTLE s (the tree's rule), or None;
    `ups[i]` is the up axis's world z after control step i + 1."""
    min_up, since = math.cos(LEVEL), None
    for i, u in enumerate(ups):
        t = (i + 1) * period
        if u > min_up:
            since = t if since is None else since
            if t - since >= SETTLE - 1e-9:
                return t
        else:
            since = None
    return None


def righting(ups):
    return -1.0 if ups is None else (ups[-1] + ups.mean()) / 2.0


def tilt(up):
    return math.acos(max(-1.0, min(1.0, float(up))))


class Plan:
    """Open-loop hinge targets, with `feedback` offset by how the core leans."""

    def __init__(self, robot, args):
        self.robot, self.args = robot, args
        self.n = robot.body.hinge_count
        self.dims = self.n * args.knots + (2 * self.n if args.feedback else 0)

    def shares(self, plan, t):
        """The raw targets at t: 0 at t = 0 (the pose the robot is built in), knot k at
        (k + 1) `--every` s, linear between, the last held."""
        k = t / self.args.every
        i = int(k)
        if i >= plan.shape[1]:
            return plan[:, -1]
        w = k - i
        before = plan[:, i - 1] if i > 0 else np.zeros(plan.shape[0])
        return (1.0 - w) * before + w * plan[:, i]

    def play(self, start, x, trace=None):
        """The up axis's world z after each control step, or None if the physics guard stopped
        it; with `trace` (a list), each step's time, core position, up z and hinge angles."""
        args, n = self.args, self.n
        plan = x[: n * args.knots].reshape(n, args.knots)
        gain = x[n * args.knots :].reshape(n, 2) if args.feedback else None
        sc = start if isinstance(start, mb.Scenario) else scenario(start)
        ep = mb.Episode(self.robot.body, sc, self.robot.physics)
        ups, q = [], ep.pose[1]
        while ep.time < args.seconds - 1e-9:
            raw = self.shares(plan, ep.time)
            if gain is not None:
                qx, qy, qz, qw = q  # the world's down direction in the core's frame (x, y)
                raw = raw + gain @ np.array([-2 * (qx * qz - qw * qy), -2 * (qy * qz + qw * qx)])
            invalid = ep.advance(np.tanh(raw) * ep.hinge_range)
            p, q = ep.pose
            ups.append(1.0 - 2.0 * (q[0] ** 2 + q[1] ** 2))
            if trace is not None:
                trace.append([ep.time, *p, ups[-1], *ep.joints])
            if invalid:
                return None
        return np.array(ups)

    def scores(self, xs, starts):
        return [float(np.mean([righting(self.play(s, np.asarray(x))) for s in starts])) for x in xs]

    def ups(self, pose, x):
        return self.play(pose, np.asarray(x))


class CpgBrain:
    """The righting brain's CPG vector, in the robot's whole controller."""

    def __init__(self, robot, args):
        self.robot, self.args = robot, args
        self.n = robot.body.hinge_count
        self.dims = robot.body.weight_count
        self.beside = {k: v for k, v in robot.brains.items() if k != RIGHT}
        self.tree = yaml.safe_load(robot.controller.to_yaml())

    def masked(self, x):
        x = np.array(x, dtype=float)
        if self.args.no_bias:
            for i in range(self.n):
                x[5 * i + 3] = x[5 * i + 4] = 0.0
        return x

    def scores(self, xs, _starts):
        rows = np.array([self.masked(x) for x in xs])
        r = self.robot
        return list(mb.evaluate(r.body, rows, "right", r.params, threads=self.args.threads, beside=self.beside))

    def ups(self, pose, x):
        body = self.robot.body
        self.tree["brains"][RIGHT] = yaml.safe_load(mb.Brain(body, self.masked(x)).to_yaml())
        ctl = mb.Controller.from_yaml(yaml.safe_dump(self.tree), body)
        traj = mb.simulate(body, ctl, self.args.seconds, scenario(pose), self.robot.physics)
        return np.array(traj.up_z[1:]) if traj.is_valid else None


def search(policy, starts, args, period):
    """CMA-ES from 0 with `--sigma`; a plan from a single start stops once it is upright."""
    es = cma.CMAEvolutionStrategy(
        np.zeros(policy.dims), args.sigma, {"seed": args.seed, "maxfevals": args.evaluations, "verbose": -9}
    )
    best, best_x, used, found = -math.inf, None, 0, None
    single = isinstance(policy, Plan) and len(starts) == 1
    while not es.stop() and used < args.evaluations and found is None:
        xs = es.ask()
        scores = policy.scores(xs, starts)
        for k, (x, s) in enumerate(zip(xs, scores)):
            if s > best:
                best, best_x = s, np.array(x)
            if single and found is None:
                ups = policy.ups(starts[0], x)
                if ups is not None and upright_at(ups, period) is not None:
                    found, best_x = used + k + 1, np.array(x)
        used += len(xs)
        es.tell(xs, [-s for s in scores])
    return best, best_x, used, found


def judge(policy, x, poses, period):
    """Upright within the trial from how many of `poses`, invalid in how many, and trial 0's run."""
    runs = [policy.ups(p, x) for p in poses]
    upright = sum(1 for u in runs if u is not None and upright_at(u, period) is not None)
    return upright, sum(1 for u in runs if u is None), runs[0]


def write_trace(path, plan, pose, x):
    """The best plan's run from trial 0's pose, one row per control step."""
    rows = []
    plan.play(pose, np.asarray(x), rows)
    hinges = [f"hinge_{i}" for i in range(plan.n)]
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w") as f:
        f.write(",".join(["t", "x", "y", "z", "up_z", *hinges]) + "\n")
        for r in rows:
            f.write(",".join(f"{v:.6g}" for v in r) + "\n")


def one(path, args):
    robot = mb.Artifact.load(path)
    trials = json.loads((Path(args.righting) / Path(path).stem / "righting.json").read_text())
    poses = [t["pose"] for t in trials["trials"]]
    period = robot.physics.control_period
    policy = CpgBrain(robot, args) if args.cpg else Plan(robot, args)
    if args.train_poses:
        starts = [mb.Scenario.lying(1000 + k) for k in range(args.train_poses)]
    else:
        starts = poses[:1]
    t0 = time.process_time()
    best, x, used, found = search(policy, starts, args, period)
    upright, invalid, ups0 = judge(policy, x, poses, period)
    if args.trace and isinstance(policy, Plan):
        write_trace(Path(args.trace) / f"{Path(path).stem}.csv", policy, poses[0], x)
    kind = "cpg" + (" without biases" if args.no_bias else "") if args.cpg else "plan" + (
        " with feedback" if args.feedback else ""
    )
    return {
        "robot": path,
        "search": kind,
        "hinges": robot.body.hinge_count,
        "brain_upright_of_30": trials["upright"],
        "evaluations": used,
        "found_after": found,
        "best": best,
        "trial0_upright_at": None if ups0 is None else upright_at(ups0, period),
        "trial0_least_tilt": None if ups0 is None else tilt(ups0.max()),
        "trial0_end_tilt": None if ups0 is None else tilt(ups0[-1]),
        "upright_of_30": upright,
        "invalid_of_30": invalid,
        "cpu_s": time.process_time() - t0,
        "x": x.tolist(),
    }


def line(row):
    at = row["trial0_upright_at"]
    at = "-" if at is None else f"{at:.2f} s"
    tilts = (
        "invalid"
        if row["trial0_least_tilt"] is None
        else f"least tilt {row['trial0_least_tilt']:.2f} rad, end {row['trial0_end_tilt']:.2f} rad"
    )
    found = "" if row["found_after"] is None else f", upright after {row['found_after']}"
    return (
        f"{Path(row['robot']).parent.name}/{Path(row['robot']).stem}: {row['hinges']} hinges,"
        f" its brain {row['brain_upright_of_30']}/30; {row['search']}: best {row['best']:.3f} in"
        f" {row['evaluations']} evaluations{found}; trial 0 upright {at}, {tilts};"
        f" from the 30 poses {row['upright_of_30']}/30 ({row['invalid_of_30']} invalid); {row['cpu_s']:.0f} CPU-s"
    )


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("artifacts", nargs="+")
    ap.add_argument("--righting", required=True, help="archive holding seed-NN/righting.json")
    ap.add_argument("--evaluations", type=int, default=4000)
    ap.add_argument("--knots", type=int, default=19)
    ap.add_argument("--every", type=float, default=0.5, help="seconds between knots")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--sigma", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--feedback", action="store_true", help="offset the plan by the way the core leans")
    ap.add_argument("--train-poses", type=int, default=0, help="search over this many poses of its own")
    ap.add_argument("--cpg", action="store_true", help="search the CPG vector under phase 2's objective")
    ap.add_argument("--no-bias", action="store_true", help="with --cpg: biases held at 0")
    ap.add_argument("--threads", type=int, default=1, help="with --cpg: evaluation threads")
    ap.add_argument("--json", help="write every robot's figures here")
    ap.add_argument("--trace", help="a plan search writes its best plan's run from trial 0 here (CSV)")
    args = ap.parse_args()
    rows = []
    for path in args.artifacts:
        rows.append(one(path, args))
        print(line(rows[-1]), flush=True)
        if args.json:
            Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()
