"""The Python package's batch evaluation beside `trainer bench` and Revolve2, in one run.

Three measurements of the gecko, 50 s each, interleaved `--repeat` times so machine load hits
them alike (the medians are printed, and every run in the JSON line):

- batch: `multibrain.evaluate` of `--count` brain vectors on the rotate task (blind, no target:
  `trainer bench`'s simulation of a body file), default physics, `--threads` threads and 1
  thread; CPU seconds of this process (all threads) per evaluation. Twice: `--count` copies of
  `trainer bench`'s own brain (Revolve2's random CPG, seed 42: the same simulation as the next
  line, so the two CPU figures compare like for like) and `--count` random brains (seeds 0 to
  count - 1).
- trainer bench: `trainer bench params/bodies/gecko.yaml --seconds 50 --repeat COUNT --json`:
  its own figure, CPU seconds of the simulating thread (the median of its COUNT runs), and the
  whole process's CPU seconds over the call / COUNT (the batch's kind of figure, like for like).
- Revolve2 1.2.4's standard MuJoCo set-up (`tools/revolve2_bench.py`), with
  `--revolve2-python` (a venv holding it; skipped without).

    python -m pip install ./python
    python tools/python_bench.py [--repeat 3] [--count 100] [--threads 2] [--revolve2-python /tmp/r2/bin/python]
"""

import argparse
import json
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import multibrain as mb

ROOT = Path(__file__).resolve().parent.parent


def batch(gecko, weights, params, threads):
    t0 = time.process_time()
    values = mb.evaluate(gecko, weights, "rotate", params, seconds=50.0, threads=threads)
    assert np.all(np.isfinite(values))
    return (time.process_time() - t0) / len(weights)


def trainer_bench(trainer, repeat):
    """`trainer bench`'s own figure (the median thread CPU-s of `repeat` runs) and the mean CPU-s
    per run of its whole process (this process's children's CPU time over the call / `repeat`),
    the batch's kind of figure."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = subprocess.run(
        [trainer, "bench", "params/bodies/gecko.yaml", "--seconds", "50", "--repeat", str(repeat), "--json"],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    process = (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime) / repeat
    return json.loads(out)["rows"][0]["runs"][0]["cpu_seconds"], process


def revolve2(python):
    code = "import sys; sys.path.insert(0, 'tools'); import revolve2_bench as b; print(b.revolve2_gecko(50.0))"
    out = subprocess.run([python, "-c", code], cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return float(out.split()[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--count", type=int, default=100)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--trainer", default=str(ROOT / "target/release/trainer"))
    ap.add_argument("--revolve2-python", default=None)
    a = ap.parse_args()
    gecko = mb.Body.standard("gecko")
    params = mb.Params.preset("paper")  # its physics is the default, as trainer bench's
    same = np.stack([mb.Brain.random(gecko, seed=42).to_vector(gecko)] * a.count)
    random = np.stack([mb.Brain.random(gecko, seed=k).to_vector(gecko) for k in range(a.count)])
    names = ["batch_bench_brain", "batch_bench_brain_1_thread", "batch_random", "trainer_bench", "trainer_bench_process"]
    runs = {k: [] for k in names + ["revolve2"]}
    for _ in range(a.repeat):
        runs["batch_bench_brain"].append(batch(gecko, same, params, a.threads))
        runs["batch_bench_brain_1_thread"].append(batch(gecko, same, params, 1))
        runs["batch_random"].append(batch(gecko, random, params, a.threads))
        median, process = trainer_bench(a.trainer, a.count)
        runs["trainer_bench"].append(median)
        runs["trainer_bench_process"].append(process)
        if a.revolve2_python:
            runs["revolve2"].append(revolve2(a.revolve2_python))
    m = {k: statistics.median(v) for k, v in runs.items() if v}
    print(json.dumps({"count": a.count, "threads": a.threads, "repeat": a.repeat, "cpu_s": m, "runs": runs}))
    same_ratio = m["batch_bench_brain"] / m["trainer_bench"]
    print(
        f"gecko, 50 s, CPU-s per evaluation: batch of {a.count} ({a.threads} threads) {m['batch_bench_brain']:.4f} "
        f"against trainer bench {m['trainer_bench']:.4f} ({100 * (same_ratio - 1):+.1f} %; on 1 thread "
        f"{m['batch_bench_brain_1_thread']:.4f}, {100 * (m['batch_bench_brain_1_thread'] / m['trainer_bench'] - 1):+.1f} %); "
        f"{a.count} random brains {m['batch_random']:.4f}"
    )
    like = m["batch_bench_brain_1_thread"] / m["trainer_bench_process"]
    print(
        f"like for like (whole-process CPU-s per simulation, mean of {a.count}, 1 thread): batch "
        f"{m['batch_bench_brain_1_thread']:.4f} against trainer bench {m['trainer_bench_process']:.4f} "
        f"({100 * (like - 1):+.1f} %)"
    )
    if "revolve2" in m:
        print(
            f"Revolve2 {m['revolve2']:.3f} CPU-s: {m['revolve2'] / m['batch_bench_brain']:.1f}x the batch's "
            f"(same brain), {m['revolve2'] / m['batch_random']:.1f}x (random brains)"
        )
    sys.stdout.flush()


if __name__ == "__main__":
    main()
