"""Bodies, brains and simulate: the Rust results, bit for bit."""

import json

import numpy as np
import pytest

import multibrain as mb
from conftest import ROOT


def fixture():
    return json.loads((ROOT / "robot/tests/fixtures/gecko_random42.json").read_text())


def test_the_gecko_simulates_as_the_rust_build_bit_for_bit():
    f = fixture()
    gecko = mb.Body.standard("gecko")
    brain = mb.Brain.random(gecko, seed=f["seed"])
    # The same random brain, in the package's vector layout, as the Rust test wrote it.
    assert brain.to_vector(gecko).tolist() == f["weights"]
    traj = mb.simulate(gecko, mb.Brain(gecko, np.array(f["weights"])), f["seconds"], mb.Scenario.one_target())
    assert traj.time.tolist() == f["time"]
    assert traj.position.tolist() == f["position"]
    assert traj.yaw.tolist() == f["yaw"]
    assert traj.orientation[-1].tolist() == f["last_orientation"]
    assert traj.joints[-1].tolist() == f["last_joints"]
    assert traj.commands[-1].tolist() == f["last_commands"]
    assert traj.reached == f["reached"] and traj.is_valid == f["valid"]
    assert len(traj) == 301 and traj.states == ["gait"] and set(traj.state.tolist()) == {0}


def test_the_standard_robots_are_the_body_files():
    names = mb.Body.standard_names()
    assert len(names) == 22 and "gecko" in names and "spider" in names
    for name in names:
        assert mb.Body.standard(name) == mb.Body.load(ROOT / "params/bodies" / f"{name}.yaml")
    gecko = mb.Body.standard("gecko")
    # The gecko: core, 6 hinges, 6 bricks; 7 pairs of neighbouring hinges.
    assert (gecko.module_count, gecko.hinge_count, gecko.weight_count) == (13, 6, 6 * 5 + 2 * 7)
    assert mb.Body.standard("snake").morphology_class == "snake"
    assert gecko.descriptors()["hinges"] == 6
    assert mb.Body.from_yaml(gecko.to_yaml()) == gecko
    assert gecko.urdf().count("<joint ") >= 6


def test_a_brain_vector_round_trips_and_a_wrong_one_is_refused():
    gecko = mb.Body.standard("gecko")
    v = np.linspace(-1.0, 1.0, gecko.weight_count)
    brain = mb.Brain(gecko, v, steering=1.0)
    assert brain.to_vector(gecko).tolist() == v.tolist() and brain.steering == 1.0
    assert mb.Brain.from_yaml(brain.to_yaml()) == brain
    with pytest.raises(mb.BrainError, match="has 44 values .* found 43"):
        mb.Brain(gecko, v[:-1])
    bad = v.copy()
    bad[3] = np.nan
    with pytest.raises(mb.BrainError, match="finite"):
        mb.Brain(gecko, bad)
    # A brain of another body has no vector for this one.
    snake = mb.Body.standard("snake")
    with pytest.raises(mb.BrainError):
        mb.Brain.random(snake, seed=1).to_vector(gecko)


def test_the_fitness_functions_are_phase_2_s():
    """Eq. 5 and Eq. 6 on a trajectory equal the batch call's (phase 2's) value."""
    quick = mb.Params.preset("smoke")  # follow alone from rest, not in the tree
    gecko = mb.Body.standard("gecko")
    v = mb.Brain.random(gecko, seed=7).to_vector(gecko)
    blind = mb.simulate(gecko, mb.Brain(gecko, v), 5.0, mb.Scenario.no_target(), quick.physics)
    assert blind.rotation(quick) == mb.evaluate(gecko, v, "rotate", quick, seconds=5.0)
    target = mb.Scenario.one_target().with_targets([[5.0, 0.0]])
    steered = mb.simulate(gecko, mb.Brain(gecko, v, steering=1.0), 5.0, target, quick.physics)
    assert steered.follow([5.0, 0.0], quick) == mb.evaluate(gecko, v, "follow", quick, seconds=5.0)


def test_a_robot_on_its_back_reads_so():
    gecko = mb.Body.standard("gecko")
    traj = mb.simulate(gecko, mb.Brain.random(gecko, seed=1), 1.0, mb.Scenario.lying(seed=0, spread=0.0))
    assert traj.up_z[0] < -0.99
    assert traj.righting() < 0


def test_bad_input_raises_the_engine_s_errors(tmp_path):
    with pytest.raises(mb.BodyError, match="no standard robot `geco`"):
        mb.Body.standard("geco")
    with pytest.raises(mb.BodyError, match="unknown field `kind`"):
        mb.Body.from_yaml("core:\n  front: {kind: hinge}\n")
    # Two modules in one cell: the error names both module paths and the cell.
    overlap = "core:\n  front:\n    type: brick\n    left:\n      type: brick\n  left:\n    type: brick\n    right:\n      type: brick\n"
    with pytest.raises(mb.BodyError, match=r"core\.left\.right.*core\.front\.left.*\(1, 1, 0\)"):
        mb.Body.from_yaml(overlap)
    with pytest.raises(mb.ScenarioError, match="duration"):
        gecko = mb.Body.standard("gecko")
        mb.simulate(gecko, mb.Brain.random(gecko, seed=1), -1.0)
    with pytest.raises(mb.ScenarioError):
        mb.Scenario.from_yaml("targets: [[.nan, 0]]\n")
    with pytest.raises(mb.RunError, match="cannot read nope.yaml"):
        mb.Physics.named("nope.yaml")
    bad = tmp_path / "physics.yaml"
    bad.write_text("control_period: -1.0\n")
    with pytest.raises(mb.ParamsError, match="control_period"):
        mb.Physics.named(str(bad))
    with pytest.raises(mb.PhysicsError, match="control_period"):
        mb.Physics.from_yaml(mb.Physics.named("default").to_yaml().replace("control_period: 0.016", "control_period: -0.016"))
    with pytest.raises(mb.ControllerError):
        gecko = mb.Body.standard("gecko")
        mb.Controller.from_yaml("brains: {}\ntree: {initial: x, states: [], transitions: []}\n", gecko)
    assert issubclass(mb.BodyError, mb.MultibrainError)


def test_the_engine_s_objects_pickle_and_copy_as_their_yaml():
    import copy
    import pickle

    gecko = mb.Body.standard("gecko")
    brain = mb.Brain.random(gecko, seed=3, steering=1.0)
    robot = mb.Artifact.load(ROOT / "params/robots/quick.yaml")
    for obj in (gecko, brain, mb.Scenario.chase_trial("two", 5), mb.Physics.named("legacy"), mb.Params.preset("paper"), robot):
        again = pickle.loads(pickle.dumps(obj))
        assert type(again) is type(obj) and again.to_yaml() == obj.to_yaml()
        assert copy.deepcopy(obj).to_yaml() == obj.to_yaml()
    assert pickle.loads(pickle.dumps(brain)) == brain
