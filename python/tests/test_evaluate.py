"""Batch evaluation: the values phase 2 gives, whatever the threads."""

import numpy as np
import pytest

import multibrain as mb
from conftest import ROOT


def population(body, n, seed=1):
    return np.random.default_rng(seed).uniform(-2.0, 2.0, size=(n, body.weight_count))


def test_a_batch_equals_one_by_one_and_is_the_same_at_1_and_2_threads():
    gecko = mb.Body.standard("gecko")
    pop = population(gecko, 6)
    one = mb.evaluate(gecko, pop, "rotate", seconds=5.0, threads=1)
    two = mb.evaluate(gecko, pop, "rotate", seconds=5.0, threads=2)
    singly = [mb.evaluate(gecko, row, "rotate", seconds=5.0, threads=1) for row in pop]
    assert one.tolist() == two.tolist() == singly
    assert one.shape == (6,) and len(set(one.tolist())) == 6


def test_a_committed_robot_s_brains_score_their_recorded_fitness():
    """Quick seed 1's rotate and follow brains, re-evaluated under the parameters they were
    learned with (follow in the tree beside the rotate brain), score exactly what phase 2
    recorded in the artifact's provenance."""
    robot = mb.Artifact.load(ROOT / "params/robots/quick/chase_alone/seed-01.yaml")
    recorded = robot.provenance["brains"]
    beside = {"rotate": robot.brains["rotate"]}
    for task in ("rotate", "follow"):
        v = robot.brains[task].to_vector(robot.body)
        assert mb.evaluate(robot.body, v, task, robot.params, beside=beside) == recorded[task]["fitness"], task


def test_a_task_in_the_tree_needs_the_brains_learned_before_it():
    robot = mb.Artifact.load(ROOT / "params/robots/paper/chase_alone_w3/seed-02.yaml")
    params, body = robot.params, robot.body
    follow = robot.brains["follow"].to_vector(body)
    with pytest.raises(mb.ParamsError, match="beside .*missing `rotate`"):
        mb.evaluate(body, follow, "follow", params, seconds=5.0)
    beside = {"rotate": robot.brains["rotate"]}
    value = mb.evaluate(body, follow, "follow", params, seconds=5.0, beside=beside)
    assert np.isfinite(value)


def test_bad_arguments_are_refused_with_the_engine_s_messages():
    gecko = mb.Body.standard("gecko")
    pop = population(gecko, 2)
    with pytest.raises(mb.ParamsError, match="no task `swim`"):
        mb.evaluate(gecko, pop, "swim")
    with pytest.raises(mb.ParamsError):
        mb.evaluate(gecko, pop, "Not A Name")
    with pytest.raises(mb.BrainError, match="44 values"):
        mb.evaluate(gecko, pop[:, :40])
    with pytest.raises(mb.BrainError, match="3 dimensions"):
        mb.evaluate(gecko, pop[None])
    with pytest.raises(mb.ParamsError, match="seconds"):
        mb.evaluate(gecko, pop, seconds=0.0)
    with pytest.raises(mb.ParamsError, match="no preset `fast`"):
        mb.Params.preset("fast")
    with pytest.raises(mb.ParamsError, match=r"line \d+"):
        mb.Params.from_yaml("seed: 1\nlearn:\n  population: 1\n")
