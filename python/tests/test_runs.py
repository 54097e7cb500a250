"""Artifacts, chases and run directories, read as the trainer reads them."""

import json
import subprocess

import numpy as np
import pytest

import multibrain as mb
from conftest import ROOT

TRAINER = ROOT / "target/release/trainer"
ARCHIVE = ROOT / "results/paper-chase-alone-w3"


def test_an_archive_reads_as_trainer_report_reads_it(tmp_path):
    """Table 2's figures of the first ten archived paper seeds, and their mean and spread, are
    those `trainer report` prints (table2.md, 3 decimals). Seeds 11 on join the archive as
    issue 46 runs them; the test keeps to the first ten."""
    seeds = sorted(ARCHIVE.glob("seed-*"))[:10]
    assert [s.name for s in seeds] == [f"seed-{k:02}" for k in range(1, 11)]
    t = mb.tables.table2(seeds)
    assert t["run"] == [s.name for s in seeds] and set(t["generations"]) == {300}
    relative = [s.relative_to(ROOT) for s in seeds]
    subprocess.run([TRAINER, "report", *relative, "--out", tmp_path, "--quiet"], cwd=ROOT, check=True, capture_output=True)
    lines = (tmp_path / "table2.md").read_text().splitlines()
    rows = [[c.strip() for c in line.strip("|").split("|")] for line in lines if line.startswith("| results/")]
    assert len(rows) == 10
    for k, row in enumerate(rows):
        assert row[0].startswith(f"{relative[k]} ")
        assert row[2] == f"{t['phase1_rotation'][k]:.3f}" and row[4] == f"{t['learned_rotate'][k]:.3f}"
        assert row[5] == f"{t['phase1_follow'][k]:.3f}" and row[7] == f"{t['learned_follow'][k]:.3f}"
        assert row[8] == f"{t['evaluations_phase1'][k]} / {t['evaluations_phase2'][k]}"
    mean = next(line for line in lines if line.startswith("| mean"))
    rotate = np.array(t["learned_rotate"])
    assert f"{rotate.mean():.3f} ± {rotate.std():.3f}" in mean


def test_an_archived_chase_reads_as_archived():
    run = mb.Run(ARCHIVE / "seed-10")
    assert not run.has_database and run.params.tasks == ["rotate", "follow"]
    chase = run.chase("one")
    on_disk = json.loads((ARCHIVE / "seed-10/chase_one.json").read_text())
    assert chase["successes"] == on_disk["successes"] == 19
    trials = mb.tables.trials(chase)
    assert sum(trials["success"]) == 19 and len(trials["trial"]) == 30
    gens = mb.tables.generations(run)
    assert set(gens["phase"]) == {"evolve", "learn"} and max(gens["generation"]) == 300
    assert len(mb.tables.final_population(run)["class"]) > 0


def test_a_chase_is_trainer_chase_s_and_the_same_at_1_and_2_threads():
    path = ROOT / "params/robots/quick.yaml"
    robot = mb.Artifact.load(path)
    one = robot.chase("one", trials=3, seconds=20.0, threads=1)
    two = robot.chase("one", trials=3, seconds=20.0, threads=2)
    assert one == two
    cli = subprocess.run(
        [TRAINER, "chase", path, "--trials", "3", "--seconds", "20", "--json", "--quiet"],
        check=True,
        capture_output=True,
        text=True,
    )
    assert json.loads(cli.stdout) == one


def test_an_artifact_drives_simulate_with_its_own_physics():
    robot = mb.Artifact.load(ROOT / "params/robots/quick.yaml")
    traj = mb.simulate(robot.body, robot, 10.0)
    assert traj.states == ["rotate", "follow", "stop"][: len(traj.states)] or "rotate" in traj.states
    assert traj.steps_per_control >= robot.physics.steps_per_control


def test_run_errors_name_the_file(tmp_path):
    with pytest.raises(mb.RunError, match="neither a run"):
        mb.Run(tmp_path)
    with pytest.raises(mb.RunError, match="archive"):
        mb.Run(ARCHIVE / "seed-01").population()
    with pytest.raises(mb.RunError, match="cannot read"):
        mb.Artifact.load(tmp_path / "missing.yaml")
    (tmp_path / "summary.json").write_text("{}")
    with pytest.raises(mb.ParamsError, match="summary.json"):
        mb.Run(tmp_path).summary()
    with pytest.raises(mb.ArtifactError, match="format 99"):
        mb.Artifact.from_yaml("format: 99\n")


def test_a_run_with_its_database_reads_as_trainer_front_lists_it(tmp_path):
    """A smoke run's phase 1 (seconds): its population's front (rank 0) as `trainer front
    --json` lists it."""
    run_dir = tmp_path / "run"
    subprocess.run(
        [TRAINER, "run", "--params", ROOT / "params/smoke.yaml", "--out", run_dir, "--quiet"],
        check=True,
        capture_output=True,
    )
    run = mb.Run(run_dir)
    assert run.has_database and run.params.seed == 7 and run.artifact() is None
    front = json.loads(
        subprocess.run([TRAINER, "front", run_dir, "--json"], check=True, capture_output=True, text=True).stdout
    )
    entries = front if isinstance(front, list) else front["population"]
    cols = mb.tables.population(run)
    assert len(cols["id"]) == 6 and sorted(cols["rank"]) == cols["rank"]  # the smoke population, by rank
    on_front = [k for k, rank in enumerate(cols["rank"]) if rank == 0]
    assert [cols["id"][k] for k in on_front] == [e["id"] for e in entries]
    assert [cols["rotation"][k] for k in on_front] == [e["rotation"] for e in entries]
    assert [cols["class"][k] for k in on_front] == [e["class"] for e in entries] and "hinges" in cols
    gens = mb.tables.generations(run)
    assert max(gens["generation"]) == 3 and set(gens["phase"]) == {"evolve"}
    assert run.chase("one") is None


def test_an_artifact_s_tree_is_its_decision_tree():
    robot = mb.Artifact.load(ROOT / "params/robots/paper/chase_alone_w3_right_wide/seed-10.yaml")
    tree = robot.controller.tree()
    assert tree["initial"] == "rotate" and set(robot.brains) == {"rotate", "follow", "right"}
    states = {t["from"] for t in tree["transitions"]} | {t["to"] for t in tree["transitions"]}
    assert {"rotate", "follow", "right", "stop"} <= states
