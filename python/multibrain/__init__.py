"""multibrain from Python: the simulator, batch evaluation, artifacts, chases and runs.

Thin over the Rust engine (the native module ``multibrain._native``): every simulation is the
one the trainer and the ROS 2 nodes run, bit for bit. Errors are ``MultibrainError``
subclasses carrying the engine's messages.

>>> import numpy as np, multibrain as mb
>>> gecko = mb.Body.standard("gecko")
>>> brain = mb.Brain.random(gecko, seed=42)
>>> traj = mb.simulate(gecko, brain, 10.0, mb.Scenario.no_target())
>>> fitness = mb.evaluate(gecko, np.stack([brain.to_vector(gecko)] * 4), task="rotate")
"""

from __future__ import annotations

from . import tables
from ._native import (
    MAX_DURATION,
    Artifact,
    ArtifactError,
    Body,
    BodyError,
    Brain,
    BrainError,
    Controller,
    ControllerError,
    Episode,
    MultibrainError,
    Params,
    ParamsError,
    Physics,
    PhysicsError,
    Run,
    RunError,
    Scenario,
    ScenarioError,
    Trajectory,
    evaluate as _evaluate,
    simulate,
)

__all__ = [
    "MAX_DURATION",
    "Artifact",
    "ArtifactError",
    "Body",
    "BodyError",
    "Brain",
    "BrainError",
    "Controller",
    "ControllerError",
    "Episode",
    "MultibrainError",
    "Params",
    "ParamsError",
    "Physics",
    "PhysicsError",
    "Run",
    "RunError",
    "Scenario",
    "ScenarioError",
    "Trajectory",
    "evaluate",
    "simulate",
    "tables",
]

__version__ = "0.1.0"


def evaluate(body, weights, task="rotate", params=None, seconds=None, threads=None, beside=None):
    """The fitness of each brain vector in ``weights`` on ``task``: phase 2's objective.

    ``weights`` is one vector (``body.weight_count`` values) or a matrix with one vector per
    row; the result is a float or a vector of floats to match. Runs in parallel with the GIL
    released; the values do not depend on ``threads``. See ``multibrain._native.evaluate``.
    """
    import numpy as np

    w = np.ascontiguousarray(weights, dtype=np.float64)
    if w.ndim not in (1, 2):
        raise BrainError(f"weights must be a vector or a matrix of vectors, found {w.ndim} dimensions")
    values = _evaluate(body, np.atleast_2d(w), task, params, seconds, threads, beside)
    return float(values[0]) if w.ndim == 1 else values
