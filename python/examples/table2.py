"""Load the archived paper seeds into pandas and draw Table 2's columns with matplotlib.

    python python/examples/table2.py [ARCHIVE] [--out table2.png]

Default: the archived paper seeds (results/paper-chase-alone-w3/seed-*). Prints the table
(one row per seed, then the mean and standard deviation, as `trainer report`'s table2.md) and
draws the rotation and follow objectives of phase 1 alone against phase 1 + 2 per seed, with
the paper's means. Needs `pip install pandas matplotlib` (the package's `examples` extra).
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import multibrain as mb  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
PAPER = {"rotation": (66.38, 82.0), "follow": (2.02, 0.72)}  # Table 2, mean of 30 runs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("archive", nargs="?", default=ROOT / "results/paper-chase-alone-w3")
    ap.add_argument("--out", default="table2.png")
    args = ap.parse_args()

    seeds = sorted(Path(args.archive).glob("seed-*"))
    df = pd.DataFrame(mb.tables.table2(seeds)).set_index("run")
    cols = ["phase1_rotation", "learned_rotate", "phase1_follow", "learned_follow"]
    print(df[cols + ["evaluations_phase1", "evaluations_phase2"]].to_string(float_format="%.3f"))
    print(df[cols].agg(["mean", lambda c: c.std(ddof=0)]).rename(index={"<lambda>": "std"}).to_string(float_format="%.3f"))

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, (name, phase1, learned, unit) in zip(
        axes,
        [("rotation", "phase1_rotation", "learned_rotate", "rad"), ("follow", "phase1_follow", "learned_follow", "m")],
    ):
        x = range(len(df))
        ax.bar([i - 0.2 for i in x], df[phase1], 0.4, label="phase 1")
        ax.bar([i + 0.2 for i in x], df[learned], 0.4, label="phase 1 + 2")
        for value, style, label in zip(PAPER[name], ("--", ":"), ("paper, phase 1", "paper, phase 1 + 2")):
            ax.axhline(value, color="k", linestyle=style, linewidth=1, label=label)
        ax.set_xticks(list(x), [r.removeprefix("seed-") for r in df.index])
        ax.set_xlabel("seed")
        ax.set_ylabel(f"{name} ({unit})")
        ax.set_title(f"Table 2: {name}")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
