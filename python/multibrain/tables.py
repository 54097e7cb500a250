"""Run results as columns: each function returns ``{column: list}``, which
``pandas.DataFrame(...)`` takes directly (pandas is not needed to call them)."""

from __future__ import annotations

import os
from collections.abc import Iterable
from typing import Any

from ._native import Run

Columns = dict[str, list[Any]]


def _run(run: Run | str | os.PathLike[str]) -> Run:
    return run if isinstance(run, Run) else Run(run)


def _rows(rows: list[dict[str, Any]], names: list[str]) -> Columns:
    return {n: [r[n] for r in rows] for n in names}


def generations(run: Run | str | os.PathLike[str]) -> Columns:
    """Per generation and objective: ``phase`` (``evolve`` or ``learn``), ``objective``
    (``rotation``/``follow`` in phase 1, the task in phase 2), ``generation``, the population's
    ``mean`` and ``max``, as ``trainer report`` plots them (Fig. 5)."""
    s = _run(run).summary()
    rows = []
    for objective, stats in zip(("rotation", "follow"), s["evolve"]):
        rows += [dict(phase="evolve", objective=objective, generation=g, mean=m, max=x) for g, m, x in stats]
    for task, stats in s["learn"].items():
        rows += [dict(phase="learn", objective=task, generation=g, mean=m, max=x) for g, m, x in stats]
    return _rows(rows, ["phase", "objective", "generation", "mean", "max"])


def final_population(run: Run | str | os.PathLike[str]) -> Columns:
    """Phase 1's last population, as the archive keeps it: ``rotation``, ``follow``,
    ``class`` of each member with a body (Fig. 6)."""
    pop = _run(run).summary()["final_population"]
    return {"rotation": [p[0] for p in pop], "follow": [p[1] for p in pop], "class": [p[2] for p in pop]}


def population(run: Run | str | os.PathLike[str]) -> Columns:
    """Phase 1's final population with ids, ranks and descriptors (``trainer front``; a run
    with its database)."""
    entries = _run(run).population()
    names = ["id", "generation", "rotation", "follow", "rank", "valid", "class", "balanced"]
    cols = _rows(entries, names)
    for key in entries[0]["descriptors"] if entries else []:
        cols[key] = [e["descriptors"][key] for e in entries]
    return cols


TABLE2 = [
    "run",
    "generations",
    "phase1_rotation",
    "phase1_follow",
    "pick_rotation",
    "pick_follow",
    "learned_rotate",
    "learned_follow",
    "evaluations_phase1",
    "evaluations_phase2",
]


def table2(runs: Iterable[Run | str | os.PathLike[str]]) -> Columns:
    """Table 2, one row per run: the best rotation and follow of phase 1's final population
    (``phase1_*``), the picked body's own (``pick_*``), the best brains phase 2 learned
    (``learned_*``; ``None`` where phase 2 did not finish) and the evaluations of each phase:
    the figures ``trainer report`` prints."""
    rows = []
    for r in map(_run, runs):
        t = r.summary()["table2"]
        if t is None:
            continue
        pick = t.get("pick_phase1") or [None, None]
        rows.append(
            dict(
                run=os.path.basename(os.path.normpath(str(r.path))),
                generations=t["generations"],
                phase1_rotation=t["phase1"][0],
                phase1_follow=t["phase1"][1],
                pick_rotation=pick[0],
                pick_follow=pick[1],
                learned_rotate=t["learned"][0],
                learned_follow=t["learned"][1],
                evaluations_phase1=t["evaluations"][0],
                evaluations_phase2=t["evaluations"][1],
            )
        )
    return _rows(rows, TABLE2)


def trials(chase: dict[str, Any]) -> Columns:
    """A search and chase (``Artifact.chase``, ``Run.chase``), one row per trial: ``trial``,
    ``heading``, ``success``, ``reached`` (the time of the last target reached, ``None`` if
    none), ``targets_reached``, ``length``, ``mae``, ``upside_down``, ``switches``, ``valid``."""
    rows = [
        dict(
            trial=t["trial"],
            heading=t["heading"],
            success=t["success"],
            reached=t["reached"][-1] if t["reached"] else None,
            targets_reached=len(t["reached"]),
            length=t["length"],
            mae=t["mae"],
            upside_down=t["upside_down"],
            switches=t["switches"],
            valid=t["valid"],
        )
        for t in chase["trials"]
    ]
    names = ["trial", "heading", "success", "reached", "targets_reached", "length", "mae"]
    return _rows(rows, names + ["upside_down", "switches", "valid"])
