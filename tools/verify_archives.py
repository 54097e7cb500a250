#!/usr/bin/env python3
"""Check that archived seeds' chases reproduce from their committed artifacts, bit for bit.

    python3 tools/verify_archives.py results/paper-chase-alone-w3/seed-11 [...] \
        [--robots params/robots/paper/chase_alone_w3] [--jobs 2]

For each archived seed directory `.../seed-NN` this runs `trainer chase` of the artifact
`ROBOTS/seed-NN.yaml` for one target (300 s, the default) and for two (`--scenario two
--seconds 400`), 30 trials each, as the sweep made the archive, and compares the JSON with the
archive's `chase_one.json` and `chase_two.json`: every field of every trial, floats equal as
parsed (the JSON keeps each float's shortest exact form, so equal means bit for bit). Prints a
line per chase with the counts and MAE, and where the two differ the first differing fields.
Exits 1 when any chase differs or fails. Needs `target/release/trainer`
(`cargo build --release -p trainer`). Issue 46: "every committed seed's chase reproduces its
archive bit for bit".
"""

import argparse
import json
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TRAINER = ROOT / "target/release/trainer"
CHASES = {
    "chase_one.json": [],
    "chase_two.json": ["--scenario", "two", "--seconds", "400"],
}


def differences(got, want, path="", out=None):
    """Paths (as `a.b[3].c`) where two parsed JSON values differ, the first 5."""
    out = [] if out is None else out
    if len(out) >= 5:
        return out
    if isinstance(want, dict) and isinstance(got, dict):
        for k in sorted(set(want) | set(got)):
            if k not in got or k not in want:
                out.append(f"{path}.{k} (only in {'the archive' if k in want else 'the rerun'})")
            else:
                differences(got[k], want[k], f"{path}.{k}", out)
    elif isinstance(want, list) and isinstance(got, list) and len(want) == len(got):
        for i, (g, w) in enumerate(zip(got, want)):
            differences(g, w, f"{path}[{i}]", out)
    elif got != want or type(got) is not type(want):
        out.append(f"{path}: archive {json.dumps(want)[:60]}, rerun {json.dumps(got)[:60]}")
    return out


def check(seed_dir: Path, robots: Path, name: str):
    """(ok, line) for one chase of one seed."""
    artifact = robots / f"{seed_dir.name}.yaml"
    want = json.loads((seed_dir / name).read_text())
    t0 = time.monotonic()
    run = subprocess.run(
        [TRAINER, "--quiet", "chase", artifact, "--json", *CHASES[name]],
        cwd=ROOT, capture_output=True, text=True,
    )
    wall = time.monotonic() - t0
    label = f"{seed_dir.name} {name}"
    if run.returncode != 0:
        return False, f"{label}: trainer chase failed ({run.returncode}): {run.stderr.strip()[-300:]}"
    got = json.loads(run.stdout)
    diff = differences(got, want)
    figures = f"{got['successes']} of {got['params']['trials']}, MAE {got['mae']['mean']:.6f} m ({wall:.0f} s)"
    if not diff:
        return True, f"{label}: same as the archive, {figures}"
    return False, f"{label}: DIFFERS, {figures}; " + "; ".join(diff)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("seeds", nargs="+", type=Path, help="archived seed directories (seed-NN)")
    ap.add_argument("--robots", type=Path, default=Path("params/robots/paper/chase_alone_w3"),
                    help="where the artifacts seed-NN.yaml are")
    ap.add_argument("--jobs", type=int, default=1, help="chases at once (each one thread)")
    a = ap.parse_args()
    a.robots = a.robots.resolve()
    if not TRAINER.exists():
        sys.exit(f"{TRAINER} not found: cargo build --release -p trainer")
    work = []
    for d in a.seeds:
        if not (a.robots / f"{d.name}.yaml").exists():
            sys.exit(f"{d}: no artifact {a.robots / (d.name + '.yaml')}")
        for name in CHASES:
            if not (d / name).exists():
                sys.exit(f"{d}: no {name}")
            work.append((d, name))
    ok = True
    with ThreadPoolExecutor(max(1, a.jobs)) as pool:
        for good, line in pool.map(lambda w: check(w[0], a.robots, w[1]), work):
            print(line, flush=True)
            ok &= good
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
