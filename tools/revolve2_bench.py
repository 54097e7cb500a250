"""Revolve2 1.2.4's standard MuJoCo set-up beside `trainer bench`, on the gecko, in one run.

Revolve2: `standards.modular_robots_v1.gecko_v1()` with a random CPG
(`BrainCpgNetworkNeighborRandom`, seed 42), the standard flat terrain and batch parameters
(1 ms RK4 steps, 20 Hz control), one 50 s simulation in this process (`num_simulators=1`),
CPU seconds of this process. multibrain: `trainer bench params/bodies/gecko.yaml` for the
same 50 s, CPU seconds of the simulating thread. Both median of `--repeat` runs.

    python3 -m venv /tmp/r2 && /tmp/r2/bin/pip install revolve2-modular-robot-simulation==1.2.4 \\
        revolve2-mujoco-simulator==1.2.4 revolve2-standards==1.2.4
    cargo build --release -p trainer
    /tmp/r2/bin/python tools/revolve2_bench.py [--repeat 3] [--trainer target/release/trainer]
"""

import argparse
import json
import statistics
import subprocess
import time


def revolve2_gecko(seconds: float) -> float:
    from revolve2.modular_robot import ModularRobot
    from revolve2.modular_robot.brain.cpg import BrainCpgNetworkNeighborRandom
    from revolve2.modular_robot_simulation import ModularRobotScene, simulate_scenes
    from revolve2.simulators.mujoco_simulator import LocalSimulator
    from revolve2.standards import terrains
    from revolve2.standards.modular_robots_v1 import gecko_v1
    from revolve2.standards.simulation_parameters import make_standard_batch_parameters
    import numpy as np

    body = gecko_v1()
    brain = BrainCpgNetworkNeighborRandom(body=body, rng=np.random.default_rng(42))
    scene = ModularRobotScene(terrain=terrains.flat())
    scene.add_robot(ModularRobot(body, brain))
    simulator = LocalSimulator(headless=True, num_simulators=1)
    params = make_standard_batch_parameters(simulation_time=int(seconds))
    t0 = time.process_time()
    simulate_scenes(simulator=simulator, batch_parameters=params, scenes=scene)
    return time.process_time() - t0


def multibrain_gecko(trainer: str, seconds: float, physics: str) -> float:
    out = subprocess.run(
        [trainer, "bench", "params/bodies/gecko.yaml", "--seconds", str(seconds), "--physics", physics, "--json"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    return json.loads(out)["rows"][0]["runs"][0]["cpu_seconds"]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=50.0)
    ap.add_argument("--trainer", default="target/release/trainer")
    a = ap.parse_args()
    r2, ours, legacy = [], [], []
    for _ in range(a.repeat):  # interleaved, so machine load hits all three alike
        r2.append(revolve2_gecko(a.seconds))
        ours.append(multibrain_gecko(a.trainer, a.seconds, "default"))
        legacy.append(multibrain_gecko(a.trainer, a.seconds, "legacy"))
    m = {k: statistics.median(v) for k, v in {"revolve2": r2, "default": ours, "legacy": legacy}.items()}
    print(json.dumps({"seconds": a.seconds, "repeat": a.repeat, "cpu_s": m, "runs": {"revolve2": r2, "default": ours, "legacy": legacy}}))
    print(
        f"gecko, {a.seconds:.0f} s: Revolve2 {m['revolve2']:.3f} CPU-s, multibrain {m['default']:.3f} "
        f"({m['revolve2'] / m['default']:.1f}x), legacy physics {m['legacy']:.3f} ({m['revolve2'] / m['legacy']:.1f}x)"
    )


if __name__ == "__main__":
    main()
