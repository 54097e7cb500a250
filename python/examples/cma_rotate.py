"""Learn a rotate brain for a committed robot's body with CMA-ES, through the batch call, and
set it beside the brain the project's own phase 2 learned on that body with the same number of
evaluations.

    python python/examples/cma_rotate.py [ARTIFACT] [--seed N] [--threads N]

Default: quick seed 1's robot (params/robots/quick/chase_alone/seed-01.yaml), whose rotate
brain phase 2 learned in learn.population + learn.generations x learn.offspring evaluations of
its parameters (the quick preset: 30 + 40 x 15 = 630). CMA-ES gets those 630 evaluations of
the same task under the same parameters (`multibrain.evaluate`: Eq. 5 in the preset's
reading, the artifact's physics), on the full CPG vector (`Brain.to_vector`'s layout), from
x0 = 0 with sigma0 = 1. Needs `pip install cma` (the package's `examples` extra).
"""

import argparse
import time
from pathlib import Path

import cma
import numpy as np

import multibrain as mb

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("artifact", nargs="?", default=ROOT / "params/robots/quick/chase_alone/seed-01.yaml")
    ap.add_argument("--seed", type=int, default=1, help="CMA-ES's seed")
    ap.add_argument("--threads", type=int, default=None, help="evaluation threads (default: every core)")
    args = ap.parse_args()

    robot = mb.Artifact.load(args.artifact)
    params, body = robot.params, robot.body
    budget = params.learn_evaluations
    phase2 = robot.provenance["brains"]["rotate"]["fitness"]
    again = mb.evaluate(body, robot.brains["rotate"].to_vector(body), "rotate", params)
    assert again == phase2, "the recorded phase-2 fitness is what the batch call gives"

    popsize = 15
    es = cma.CMAEvolutionStrategy(
        np.zeros(body.weight_count),
        1.0,
        {"popsize": popsize, "seed": args.seed, "maxfevals": budget, "verbose": -9},
    )
    t0, used, best = time.perf_counter(), 0, -np.inf
    while not es.stop() and used + popsize <= budget:
        xs = es.ask()
        f = mb.evaluate(body, np.array(xs), "rotate", params, threads=args.threads)
        es.tell(xs, (-f).tolist())  # CMA-ES minimises
        used, best = used + len(xs), max(best, float(f.max()))
    wall = time.perf_counter() - t0

    print(f"robot: {args.artifact} ({body.hinge_count} hinges, {body.weight_count} weights)")
    print(f"rotate fitness (Eq. 5, rad), best of {budget} evaluations of its task:")
    print(f"  phase 2 (HyperNEAT, NEAT CPPN)  {phase2:8.3f}")
    print(f"  CMA-ES (seed {args.seed}, {used} evaluations) {best:8.3f}   ({wall:.1f} s wall)")
    print("CMA-ES wins" if best > phase2 else "phase 2 wins")


if __name__ == "__main__":
    main()
