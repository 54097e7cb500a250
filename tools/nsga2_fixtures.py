#!/usr/bin/env python3
"""Writes NSGA-II reference values from pymoo for evo/tests/nsga2_pymoo.rs.

Random objective sets (2 and 3 objectives, with integer-valued columns so that ties and exact
duplicate points occur) and, from pymoo, each point's front rank (fast non-dominated sort) and
crowding distance within its front (pymoo's "cd", the RankAndCrowding default). Our objectives
are maximised; pymoo minimises, so it is given -F.

Usage: pip install pymoo==0.6.2 && python3 tools/nsga2_fixtures.py
"""
import json
import pathlib

import numpy as np
import pymoo
from pymoo.operators.survival.rank_and_crowding.metrics import get_crowding_function
from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting

OUT = pathlib.Path(__file__).resolve().parent.parent / "evo/tests/fixtures/nsga2_pymoo.json"


def case(rng, n, m, levels):
    F = rng.integers(0, levels, size=(n, m)).astype(float)
    if levels > 50:
        F = F + rng.random((n, m))  # mostly distinct values
    # force a few exact duplicates
    for _ in range(max(1, n // 10)):
        i, j = rng.integers(0, n, size=2)
        F[j] = F[i]
    fronts = NonDominatedSorting().do(-F)
    rank = np.zeros(n, dtype=int)
    crowd = np.zeros(n)
    cd = get_crowding_function("cd")
    for k, front in enumerate(fronts):
        front = np.sort(front)  # points in index order, so ties sort the same way as ours
        rank[front] = k
        crowd[front] = cd.do(-F[front])
    return {
        "objectives": F.tolist(),
        "rank": rank.tolist(),
        "crowding": [None if np.isinf(c) else float(c) for c in crowd],
    }


def main():
    rng = np.random.default_rng(20261213)
    cases = []
    for n, m, levels in [(12, 2, 5), (30, 2, 8), (50, 2, 1000), (20, 3, 4), (40, 3, 6), (60, 3, 1000), (150, 2, 20), (150, 3, 1000)]:
        cases.append({"n": n, "m": m, **case(rng, n, m, levels)})
    OUT.write_text(json.dumps({"pymoo": pymoo.__version__, "maximise": True, "infinite": "null", "cases": cases}, indent=None))
    print(f"wrote {len(cases)} cases to {OUT}")


if __name__ == "__main__":
    main()
