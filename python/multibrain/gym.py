"""A Gymnasium environment for search and chase on a given body.

``gymnasium.make("multibrain/SearchAndChase-v0", body=mb.Body.standard("gecko"))``. Each
episode is a trial of the protocol's search and chase (``trainer chase``): the start heading
and the sensor's noise are those of trial ``k`` of a chase with ``chase_seed``, ``k`` drawn
from the environment's seed; the physics is the given one (an artifact's own, say), so a policy
sees what the chase's controller sees.

- Observation (float32): the target's angle (rad, positive left; 0 when not in sight) and
  distance (m; 0 when not in sight), 1 when it is in sight else 0, the core's tilt (rad, 0
  upright, pi on its back), then the hinge angles (rad).
- Action (float32, each in [-1, 1]): the hinge targets as shares of the servo range (1 is
  the range's end, ``hinge_range`` rad).
- Reward: the progress towards the current target over the step (m, the true distance), plus 1
  for each target reached (closer than ``reach``, Fig. 3's 0.3 m).
- Terminated once every target is reached, or when the physics guard declares the run invalid
  (``info["invalid"]`` says why); truncated after ``seconds`` of simulated time.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from ._native import Body, Episode, Physics, Scenario

ENV_ID = "multibrain/SearchAndChase-v0"


class SearchAndChase(gymnasium.Env):
    """Search for the targets of ``targets`` ("one" or "two") and reach them, one control
    period (1/60 s by default) per step."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        body: Body | None = None,
        targets: str = "one",
        seconds: float | None = None,
        physics: Physics | None = None,
        chase_seed: int = 1,
        reach: float = 0.3,
    ) -> None:
        self.body = body if body is not None else Body.standard("gecko")
        self.targets = targets
        self.seconds = seconds if seconds is not None else (400.0 if targets == "two" else 300.0)
        self.physics = physics if physics is not None else Physics.named("default")
        self.chase_seed = chase_seed
        self.reach = reach
        n = self.body.hinge_count
        probe = Episode(self.body, Scenario.one_target(), self.physics)
        self.hinge_range = probe.hinge_range
        r = np.float32(self.hinge_range)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(n,), dtype=np.float32)
        low = np.array([-math.pi, 0.0, 0.0, 0.0] + [-r] * n, dtype=np.float32)
        high = np.array([math.pi, 1000.0, 1.0, math.pi] + [r] * n, dtype=np.float32)
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self._episode: Episode | None = None
        self._distance = 0.0

    def _true_distance(self) -> float:
        ep = self._episode
        if ep.target >= len(ep.targets):
            return 0.0
        (x, y, _), _ = ep.pose
        tx, ty = ep.targets[ep.target]
        return math.hypot(tx - x, ty - y)

    def _observe(self) -> np.ndarray:
        o = self._episode.observe()
        angle, distance = o["target"] if o["target"] is not None else (0.0, 0.0)
        seen = 0.0 if o["target"] is None else 1.0
        r = self.hinge_range
        joints = np.clip(self._episode.joints, -r, r)
        head = np.clip([angle, distance, seen, o["tilt"]], self.observation_space.low[:4], self.observation_space.high[:4])
        return np.concatenate([head, joints]).astype(np.float32)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        trial = int(self.np_random.integers(0, 2**31))
        scenario = Scenario.chase_trial(self.targets, trial, self.chase_seed)
        self._episode = Episode(self.body, scenario, self.physics)
        self._distance = self._true_distance()
        return self._observe(), {"trial": trial}

    def step(self, action):
        ep = self._episode
        share = np.clip(np.asarray(action, dtype=np.float64).reshape(self.body.hinge_count), -1.0, 1.0)
        commands = share * self.hinge_range
        invalid = ep.advance(commands)
        distance = self._true_distance()
        reward = self._distance - distance
        if distance < self.reach and ep.reached() is not None:
            reward += 1.0
            distance = self._true_distance()
        self._distance = distance
        done = ep.target >= len(ep.targets)
        info: dict[str, Any] = {"time": ep.time, "target": ep.target}
        if invalid is not None:
            info["invalid"] = invalid
        observation = self._observe()
        truncated = not done and invalid is None and ep.time >= self.seconds - 1e-9
        return observation, float(reward), bool(done or invalid is not None), bool(truncated), info


gymnasium.register(id=ENV_ID, entry_point="multibrain.gym:SearchAndChase")
