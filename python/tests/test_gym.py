"""The Gymnasium environment: registered, valid by Gymnasium's checker, the chase's trials."""

import math

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

import multibrain as mb  # noqa: E402
import multibrain.gym  # noqa: E402, F401  (registers the environment)
from conftest import ROOT  # noqa: E402


def test_the_environment_passes_gymnasium_s_checker():
    env = gymnasium.make(mb.gym.ENV_ID, body=mb.Body.standard("spider"), seconds=2.0)
    check_env(env.unwrapped, skip_render_check=True)
    gecko = gymnasium.make(mb.gym.ENV_ID)
    assert gecko.action_space.shape == (6,) and gecko.observation_space.shape == (4 + 6,)


def test_an_episode_is_the_same_from_the_same_seed_and_ends_on_time():
    def run(seed):
        env = gymnasium.make(mb.gym.ENV_ID, seconds=1.0)
        obs, info = env.reset(seed=seed)
        rng = np.random.default_rng(0)
        out, steps, truncated = [obs], 0, False
        while not truncated:
            action = rng.uniform(-1.0, 1.0, size=6).astype(np.float32)
            obs, reward, terminated, truncated, info = env.step(action)
            out.append(np.append(obs, reward))
            steps += 1
            assert not terminated
        return steps, np.concatenate(out)

    (steps_a, a), (steps_b, b) = run(3), run(3)
    assert steps_a == steps_b == 60 and np.array_equal(a, b)
    assert not np.array_equal(a, run(4)[1])


def test_an_episode_starts_as_the_chase_s_trial():
    robot = mb.Artifact.load(ROOT / "params/robots/quick.yaml")
    chase = robot.chase("one", trials=4, seconds=1.0, threads=1)
    env = mb.gym.SearchAndChase(robot.body, physics=robot.physics)
    _, info = env.reset(seed=11)
    k = info["trial"]
    scenario = mb.Scenario.chase_trial("one", k)
    assert scenario.targets == [[0.0, 5.0]]
    for trial in chase["trials"]:
        s = mb.Scenario.chase_trial("one", trial["trial"])
        assert f"heading: {trial['heading']}" in s.to_yaml()
    # The episode's start: the core faces the trial's heading.
    heading = float(scenario.to_yaml().split("heading: ")[1].split()[0])
    (_, _, _), (x, y, z, w) = env._episode.pose
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    assert abs(math.remainder(yaw - heading, 2 * math.pi)) < 1e-6
