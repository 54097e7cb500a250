#!/usr/bin/env python3
"""Copies a run database without its phase-2 follow task, under another run's parameters that
differ only in what the follow task alone reads (`evaluation.chase_target`, `evaluation.sight`),
so that `trainer resume` (or a sweep over the directory) learns only the follow brain again.

Phase 1 and the rotate task do not read those keys, so they are what a fresh run of the new
parameters computes; the follow task then starts from the same next id and generation seeds.
Checked on the quick budget on 2026-12-17: runs/quick-camera/seed-01 forked with the params of
runs/quick-chase/seed-01 and resumed gives every individual and generation of the fresh run
bit for bit (docs/RESULTS.md, "chase").

usage: tools/fork_follow.py SRC_RUN_DB PARAMS_RUN_DB DST_RUN_DB
  SRC_RUN_DB     the run to copy (phase 1 and the rotate task finished)
  PARAMS_RUN_DB  a run database (even one just started) whose stored parameters to use
  DST_RUN_DB     the new database; must not exist
"""
import os
import shutil
import sqlite3
import sys

import yaml

FOLLOW_ONLY = ("chase_target", "sight")


def params_of(db):
    c = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    return c.execute("SELECT value FROM meta WHERE key = 'params'").fetchone()[0]


def without_follow_keys(text):
    p = yaml.safe_load(text)
    for k in FOLLOW_ONLY:
        p.get("evaluation", {}).pop(k, None)
    return p


def main(src, params_from, dst):
    if os.path.exists(dst):
        sys.exit(f"{dst} exists; give a new path")
    new = params_of(params_from)
    if without_follow_keys(params_of(src)) != without_follow_keys(new):
        sys.exit(f"the parameters differ in more than {', '.join(FOLLOW_ONLY)}")
    shutil.copyfile(src, dst)
    c = sqlite3.connect(dst)
    follow = [r[0] for r in c.execute("SELECT DISTINCT phase FROM generations WHERE phase LIKE 'learn/%/follow'")]
    rotate = {r[0] for r in c.execute("SELECT DISTINCT phase FROM generations WHERE phase LIKE 'learn/%/rotate'")}
    for phase in follow:
        if phase.replace("/follow", "/rotate") not in rotate:
            sys.exit(f"{src}: {phase} has no rotate task before it")
        c.execute("DELETE FROM individuals WHERE phase = ?", (phase,))
        c.execute("DELETE FROM generations WHERE phase = ?", (phase,))
    c.execute("UPDATE meta SET value = ? WHERE key = 'params'", (new,))
    c.commit()
    print(f"{dst}: removed {', '.join(follow) or 'nothing'}; resume it to learn the follow brain")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
