//! The trainer as a user runs it: the whole smoke pipeline, determinism across thread counts,
//! a real kill and resume, and bad input.

mod common;

use common::{fails, ok, root, scratch, trainer};
use robot::prelude::*;
use rusqlite::Connection;
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

fn smoke() -> String {
    root().join("params/smoke.yaml").display().to_string()
}

/// A stored individual: id, phase, generation, body genome, brain genome, objectives, valid.
type Row = (i64, String, i64, Option<String>, String, String, bool);

/// Every stored individual, by id.
fn individuals(dir: &Path) -> Vec<Row> {
    let c = Connection::open(dir.join("run.db")).unwrap();
    let mut s = c
        .prepare("SELECT id, phase, generation, body_genome, brain_genome, objectives, valid FROM individuals ORDER BY id")
        .unwrap();
    s.query_map([], |r| {
        Ok((
            r.get(0)?,
            r.get(1)?,
            r.get(2)?,
            r.get(3)?,
            r.get(4)?,
            r.get(5)?,
            r.get(6)?,
        ))
    })
    .unwrap()
    .collect::<rusqlite::Result<_>>()
    .unwrap()
}

/// The stored populations: (phase, generation, ids).
fn populations(dir: &Path) -> Vec<(String, i64, String)> {
    let c = Connection::open(dir.join("run.db")).unwrap();
    let mut s = c
        .prepare("SELECT phase, generation, population FROM generations ORDER BY phase, generation")
        .unwrap();
    s.query_map([], |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?)))
        .unwrap()
        .collect::<rusqlite::Result<_>>()
        .unwrap()
}

#[test]
fn a_third_task_in_learn_tasks_is_learned_after_the_paper_two_and_leaves_them_as_they_were() {
    let dir = scratch("three_tasks");
    let text = std::fs::read_to_string(smoke()).unwrap();
    let learn = "learn: { population: 6, offspring: 4, generations: 3, tournament: 2 }";
    let with_right = learn.replace(" }", ", tasks: [rotate, follow, right] }");
    let three = dir.join("three.yaml");
    std::fs::write(&three, text.replace(learn, &with_right)).unwrap();
    let robot = |params: &str, name: &str| {
        let run = dir.join(name).display().to_string();
        ok(&["run", "--params", params, "--out", &run, "--quiet"]);
        let front: serde_json::Value = serde_json::from_str(&ok(&["front", &run, "--json"])).unwrap();
        let hinged = front
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["descriptors"]["hinges"].as_u64() > Some(0));
        let id = hinged.expect("a front member with a hinge")["id"].to_string();
        let out = ok(&["learn", &run, "--pick", &id]);
        let artifact = dir.join(format!("{name}.yaml")).display().to_string();
        ok(&["export", &run, "--out", &artifact]);
        (out, Artifact::load(Path::new(&artifact)).unwrap())
    };
    let (_, two) = robot(&smoke(), "two");
    let (out, three) = robot(three.to_str().unwrap(), "three");
    assert!(out.contains("/right gen   3"), "{out}");
    // The paper's two brains are the two-task run's; the third joins by the righting edges.
    let right = three.controller.brains["right"].clone();
    assert_eq!(
        three.controller,
        two.controller
            .with_righting(right, robot::controller::Righting::default())
    );
    assert_eq!((three.format, two.format), (robot::artifact::TREE_FORMAT, 3));
    assert!(three.provenance["brains"]["right"]["fitness"].as_f64().is_some());
}

#[test]
fn smoke_pipeline_run_front_render_learn_export_report() {
    let dir = scratch("pipeline");
    let run = dir.join("run");
    let r = run.display().to_string();
    let out = ok(&["run", "--params", &smoke(), "--out", &r, "--threads", "2"]);
    assert!(out.contains("evolve gen   3"), "{out}");

    let front: serde_json::Value = serde_json::from_str(&ok(&["front", &r, "--json"])).unwrap();
    let front = front.as_array().unwrap();
    assert!(!front.is_empty());
    for e in front {
        assert_eq!(e["rank"], 0);
        assert!(["snake", "beyblade", "other", "core_only"].contains(&e["class"].as_str().unwrap()));
    }
    let table = ok(&["front", &r, "--all"]);
    assert_eq!(
        table.lines().count(),
        1 + 6 + 2,
        "header, the population of 6, the two legends:\n{table}"
    );
    assert!(table.contains("the main job's non-snake pick is "), "{table}");
    assert_eq!(front.iter().filter(|e| e["balanced"] == true).count(), 1);

    // Learn on the front member with the most hinges.
    let pick = front
        .iter()
        .max_by_key(|e| {
            (
                e["descriptors"]["hinges"].as_u64().unwrap(),
                std::cmp::Reverse(e["id"].as_u64().unwrap()),
            )
        })
        .unwrap();
    assert!(
        pick["descriptors"]["hinges"].as_u64().unwrap() > 0,
        "no front member has a hinge: {front:?}"
    );
    let id = pick["id"].to_string();
    let svg = dir.join("body.svg");
    ok(&["render", &r, "--id", &id, "--out", &svg.display().to_string()]);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("top view") && text.contains("side view"));

    let out = ok(&["learn", &r, "--pick", &id]);
    assert!(
        out.contains(&format!("learn/{id}/rotate gen   3"))
            && out.contains(&format!("learn/{id}/follow gen   3"))
    );

    let artifact = dir.join("robot.yaml");
    ok(&["export", &r, "--out", &artifact.display().to_string()]);
    let a = Artifact::load(&artifact).unwrap();
    assert_eq!(
        a.body.hinge_count() as u64,
        pick["descriptors"]["hinges"].as_u64().unwrap()
    );
    assert_eq!(
        a.controller.brains.keys().collect::<Vec<_>>(),
        ["follow", "rotate"]
    );
    assert_eq!(
        a.provenance["body_individual"].as_u64(),
        Some(id.parse().unwrap())
    );
    // Each exported brain is the best its phase 2 ever evaluated (first objective; the
    // smallest id on a tie), whether or not it survived to the final population.
    let rows = individuals(&run);
    for task in ["rotate", "follow"] {
        let phase = format!("learn/{id}/{task}");
        let best = rows
            .iter()
            .filter(|r| r.1 == phase)
            .map(|r| (serde_json::from_str::<Vec<f64>>(&r.5).unwrap()[0], r.0))
            .fold(None, |b: Option<(f64, i64)>, (f, i)| match b {
                Some((bf, _)) if bf >= f => b,
                _ => Some((f, i)),
            })
            .unwrap();
        let learned = &a.provenance["brains"][task];
        assert_eq!(learned["individual"].as_i64(), Some(best.1), "{task}");
        assert_eq!(learned["fitness"].as_f64(), Some(best.0), "{task}");
    }
    let traj = simulate(&a.body, &a.controller, &Scenario::one_target(), 5.0, &a.physics).unwrap();
    // The artifact carries the physics its run was trained with (the smoke preset: legacy).
    assert_eq!((a.format, &a.physics), (3, &PhysicsConfig::legacy()));

    // The final population as a benchmark workload: one case per individual, its phase-1
    // brain steered towards the run's target, measured with two physics side by side.
    let pop = dir.join("population.yaml");
    ok(&["export", &r, "--population", "--out", &pop.display().to_string()]);
    let pop = pop.display().to_string();
    let bench_args = ["bench", &pop, "--seconds", "1", "--compare", "legacy"];
    let json = ok(&[&bench_args[..], &["--json"][..]].concat());
    let bench: serde_json::Value = serde_json::from_str(&json).unwrap();
    let cases = bench["rows"].as_array().unwrap();
    assert_eq!(cases.len(), 6, "the smoke preset's population");
    assert_eq!(
        bench["physics"][1][1],
        serde_json::to_value(PhysicsConfig::legacy()).unwrap()
    );
    assert!(
        cases
            .iter()
            .all(|c| c["name"].as_str().unwrap().contains(" individual "))
    );
    for c in cases {
        let runs = c["runs"].as_array().unwrap();
        assert_eq!(runs.len(), 2);
        assert!(runs.iter().all(|m| m["cpu_seconds"].as_f64().unwrap() > 0.0));
    }
    let text = ok(&bench_args);
    assert!(
        text.contains("all 6 cases") && text.contains("legacy is") && text.contains("x as fast as default"),
        "{text}"
    );
    assert!(traj.is_valid());
    assert_eq!(traj.states, ["rotate"], "starts in the rotate brain (Fig. 3)");

    let out = ok(&["report", &r]);
    assert!(out.contains("| rotation, phase 1 (rad) |"), "{out}");
    assert!(
        out.contains(&format!("(body {id}) |")),
        "the row names the learned body: {out}"
    );
    assert_eq!(ok(&["report", &r, "--pick", &id]), out);
    let e = fails(&["report", &r, "--pick", "999999"]);
    assert!(e.contains("has no phase 2 on body 999999"), "{e}");
    for f in common::REPORT_PLOTS.iter().chain(&["table2.md"]) {
        let p = run.join("report").join(f);
        assert!(
            std::fs::metadata(&p).map(|m| m.len() > 200).unwrap_or(false),
            "{} missing",
            p.display()
        );
    }
    // Several runs: bands. The same run twice is enough to exercise it.
    let both = dir.join("both");
    ok(&["report", &r, &r, "--out", &both.display().to_string()]);
    assert!(
        std::fs::read_to_string(both.join("evolve_rotation.svg"))
            .unwrap()
            .contains("mean of 2 runs")
    );

    // Nothing left to resume.
    assert!(ok(&["resume", &r]).contains("nothing to resume"));
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let dir = scratch("threads");
    let (a, b) = (dir.join("one"), dir.join("two"));
    ok(&[
        "run",
        "--params",
        &smoke(),
        "--out",
        &a.display().to_string(),
        "--threads",
        "1",
        "--quiet",
    ]);
    ok(&[
        "run",
        "--params",
        &smoke(),
        "--out",
        &b.display().to_string(),
        "--threads",
        "2",
        "--quiet",
    ]);
    let (ia, ib) = (individuals(&a), individuals(&b));
    assert_eq!(ia.len(), 6 + 3 * 4);
    assert_eq!(ia, ib);
    assert_eq!(populations(&a), populations(&b));
    // A different seed gives a different run (the comparison can fail).
    let c = dir.join("seed");
    ok(&[
        "run",
        "--params",
        &smoke(),
        "--out",
        &c.display().to_string(),
        "--seed",
        "8",
        "--quiet",
    ]);
    assert_ne!(individuals(&c), ia);
}

#[test]
fn a_run_being_written_is_locked_against_a_second_writer() {
    let dir = scratch("lock");
    let params = dir.join("long.yaml");
    let text = std::fs::read_to_string(smoke())
        .unwrap()
        .replace("generations: 3", "generations: 2000");
    std::fs::write(&params, text).unwrap();
    let run = dir.join("run");
    let mut child = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args([
            "run",
            "--params",
            &params.display().to_string(),
            "--out",
            &run.display().to_string(),
            "--quiet",
        ])
        .spawn()
        .unwrap();
    let started = Instant::now();
    let count = |sql: &str| -> i64 {
        Connection::open_with_flags(run.join("run.db"), rusqlite::OpenFlags::SQLITE_OPEN_READ_ONLY)
            .and_then(|c| c.query_row(sql, [], |r| r.get(0)))
            .unwrap_or(0)
    };
    while count("SELECT COUNT(*) FROM generations") < 2 {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "the run never got going"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    let r = run.display().to_string();
    for args in [vec!["resume", &r], vec!["learn", &r, "--pick", "0"]] {
        let err = fails(&args);
        assert!(
            err.contains("another command is writing this run"),
            "{args:?}: {err}"
        );
    }
    assert!(
        child.try_wait().unwrap().is_none(),
        "the run outlived the attempts"
    );
    assert_eq!(
        count("SELECT COUNT(*) FROM meta WHERE key = 'learn' AND value != '[]'"),
        0,
        "the failed learn recorded nothing"
    );
    child.kill().unwrap();
    child.wait().unwrap();
    // The operating system drops the lock with its holder.
    trainer::store::RunLock::acquire(&run).expect("the lock is free once its holder is gone");
}

#[test]
fn a_killed_run_resumes_to_exactly_the_uninterrupted_result() {
    let dir = scratch("kill");
    // The smoke preset, longer, so that there is time to kill it mid-way.
    let params = dir.join("long.yaml");
    let text = std::fs::read_to_string(smoke())
        .unwrap()
        .replace("generations: 3", "generations: 40");
    std::fs::write(&params, text).unwrap();
    let p = params.display().to_string();
    let (whole, killed) = (dir.join("whole"), dir.join("killed"));
    ok(&[
        "run",
        "--params",
        &p,
        "--out",
        &whole.display().to_string(),
        "--quiet",
    ]);

    let mut child = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args([
            "run",
            "--params",
            &p,
            "--out",
            &killed.display().to_string(),
            "--quiet",
        ])
        .spawn()
        .unwrap();
    let started = Instant::now();
    let stored = |d: &Path| -> i64 {
        Connection::open_with_flags(d.join("run.db"), rusqlite::OpenFlags::SQLITE_OPEN_READ_ONLY)
            .and_then(|c| c.query_row("SELECT COUNT(*) FROM generations", [], |r| r.get(0)))
            .unwrap_or(0)
    };
    while stored(&killed) < 5 {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "the run never got going"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run finished before it could be killed"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL: no chance to clean up
    child.wait().unwrap();
    let at_kill = stored(&killed);
    assert!(
        at_kill < 41,
        "killed after the end ({at_kill} generations stored)"
    );

    ok(&["resume", &killed.display().to_string(), "--quiet"]);
    assert_eq!(individuals(&killed), individuals(&whole));
    assert_eq!(populations(&killed), populations(&whole));
    let f = |d: &Path| ok(&["front", &d.display().to_string(), "--json"]);
    assert_eq!(f(&killed), f(&whole));
    eprintln!("killed with {at_kill} of 41 generations stored; resumed to the same 41");
}

#[test]
fn a_forked_run_learns_only_the_follow_brain_and_equals_a_fresh_run() {
    let dir = scratch("fork");
    let chase = dir.join("chase.yaml");
    let text = std::fs::read_to_string(smoke()).unwrap().replace(
        "  rotation: net\n",
        "  rotation: net\n  chase_target: [-2.0, 0.0]\n  follow_alone: true\n",
    );
    std::fs::write(&chase, text).unwrap();
    let (plain, forked, fresh) = (dir.join("plain"), dir.join("forked"), dir.join("fresh"));
    let [pl, fo, fr, ch] = [&plain, &forked, &fresh, &chase].map(|p| p.display().to_string());
    for (run, params) in [(&pl, smoke()), (&fr, ch.clone())] {
        ok(&["run", "--params", &params, "--out", run, "--quiet"]);
        ok(&["learn", run, "--pick", "non-snake", "--quiet"]);
    }
    let before = individuals(&plain);
    let out = ok(&["fork", &pl, "--params", &ch, "--out", &fo]);
    assert!(
        out.contains("without learn/") && out.contains("/follow;"),
        "{out}"
    );
    let follow = |rows: &[Row]| rows.iter().filter(|r| r.1.ends_with("/follow")).count();
    assert_eq!(follow(&individuals(&forked)), 0);
    assert!(follow(&before) > 0);
    ok(&["resume", &fo, "--quiet"]);
    // The fork resumed is the fresh run of the new parameters, and its source is untouched.
    assert_eq!(individuals(&forked), individuals(&fresh));
    assert_eq!(populations(&forked), populations(&fresh));
    assert_ne!(individuals(&fresh), before, "the chase target changed nothing");
    assert_eq!(individuals(&plain), before);
    // Parameters that phase 1 or the rotate task read cannot be forked, nor a run overwritten.
    let longer = dir.join("longer.yaml");
    let text = std::fs::read_to_string(&chase)
        .unwrap()
        .replace("duration: 5.0", "duration: 6.0");
    std::fs::write(&longer, text).unwrap();
    let e = fails(&[
        "fork",
        &pl,
        "--params",
        &longer.display().to_string(),
        "--out",
        &dir.join("x").display().to_string(),
    ]);
    assert!(
        e.contains("differ in more than") && e.contains("`duration: 6.0` where the run has `duration: 5.0`"),
        "{e}"
    );
    assert!(!dir.join("x/run.db").exists());
    let e = fails(&["fork", &pl, "--params", &ch, "--out", &fr]);
    assert!(e.contains("already holds a run"), "{e}");
}

#[test]
fn bad_input_gives_clear_errors_and_leaves_runs_alone() {
    let dir = scratch("bad");
    let d = |p: &str| dir.join(p).display().to_string();

    let e = fails(&["run", "--params", &d("missing.yaml"), "--out", &d("r")]);
    assert!(
        e.contains("cannot read parameter file") && e.contains("missing.yaml"),
        "{e}"
    );

    std::fs::write(dir.join("typo.yaml"), "evolve: { populaton: 10 }\n").unwrap();
    let e = fails(&["run", "--params", &d("typo.yaml"), "--out", &d("r")]);
    assert!(
        e.contains("unknown field `populaton`") && e.contains("line 1"),
        "{e}"
    );

    std::fs::write(dir.join("range.yaml"), "evolve: { population: 1 }\n").unwrap();
    let e = fails(&["run", "--params", &d("range.yaml"), "--out", &d("r")]);
    assert!(
        e.contains("`evolve.population`") && e.contains("at least 2"),
        "{e}"
    );

    // Absurd sizes are refused before any work (they used to abort on allocation, or grow to
    // gigabytes), and leave no run directory behind.
    for (name, text, key) in [
        (
            "huge_pop",
            "evolve: { population: 100000000000 }\n",
            "`evolve.population`: must be at most 100000",
        ),
        (
            "huge_gens",
            "learn: { generations: 4000000000 }\n",
            "`learn.generations`: must be at most 100000",
        ),
        (
            "long",
            "evaluation: { duration: 1.0e308 }\n",
            "`evaluation.duration`: must be more than 0 and at most 3600",
        ),
        (
            "fine",
            "evaluation: { sample_period: 1.0e-300 }\n",
            "`evaluation.sample_period`: must be 0.001",
        ),
        (
            "upright",
            "evaluation: { upright: 2.0 }\n",
            "`evaluation.upright`: must be -1 to 1",
        ),
        (
            "sight",
            "evaluation: { sight: 4.0 }\n",
            "`evaluation.sight`: must be more than 0 and at most pi",
        ),
        (
            "chase",
            "evaluation: { chase_target: [0.0, 0.0] }\n",
            "`evaluation.chase_target`: must be a finite point away from the start",
        ),
        (
            "alone",
            "evaluation: { follow_alone: true }\n",
            "`evaluation.follow_alone`: needs evaluation.chase_target",
        ),
        (
            "modules",
            "body: { max_modules: 100000000 }\n",
            "`body.max_modules`: must be 1 (the core) to 1000",
        ),
        (
            "period",
            "evaluation: { physics: { control_period: 1.0e-300 } }\n",
            "control_period must be 1e-4 to 1 s",
        ),
        (
            "steps",
            "evaluation: { physics: { steps_per_control: 4000000000 } }\n",
            "steps_per_control must be 1 to 64",
        ),
    ] {
        std::fs::write(dir.join(format!("{name}.yaml")), text).unwrap();
        let e = fails(&["run", "--params", &d(&format!("{name}.yaml")), "--out", &d("r")]);
        assert!(e.contains(key), "{name}: {e}");
    }
    // 100,000 nested brackets, a params file and a body file: refused at once, where serde_yaml
    // alone took 40 s (its scanner is quadratic in flow depth); the body through `bench`.
    let deep = format!("seed: {}{}\n", "[".repeat(100_000), "]".repeat(100_000));
    std::fs::write(dir.join("deep.yaml"), &deep).unwrap();
    let e = fails(&["run", "--params", &d("deep.yaml"), "--out", &d("r")]);
    assert!(
        e.contains("nested deeper than 64 levels at line 1 column 71"),
        "{e}"
    );
    let e = fails(&["bench", &d("deep.yaml"), "--seconds", "1"]);
    assert!(e.contains("nested deeper than 64 levels"), "{e}");
    // Repetitions are bounded before anything is allocated (issue 45, defect 4: 2^64-1 was a
    // panic, 2^32 an abort allocating 32 GiB, 0 and 10^9 were taken).
    for n in ["18446744073709551615", "4294967296", "1000000000", "1001", "0"] {
        let out = trainer(&["bench", &d("deep.yaml"), "--repeat", n]);
        let e = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "--repeat {n}: {e}");
        assert!(
            e.contains("--repeat") && !e.contains("panicked"),
            "--repeat {n}: {e}"
        );
    }
    // An endless file is refused after 64 MiB, where it used to fill memory.
    let e = fails(&["run", "--params", "/dev/zero", "--out", &d("r")]);
    assert!(e.contains("/dev/zero") && e.contains("larger than 64 MiB"), "{e}");
    let e = fails(&[
        "run",
        "--params",
        &smoke(),
        "--out",
        &d("r"),
        "--threads",
        "100000",
    ]);
    assert!(e.contains("`--threads`: must be 0 (one per core) to 1024"), "{e}");
    assert!(!dir.join("r/run.db").exists(), "no run for refused parameters");
    let robot = root().join("params/robots/quick.yaml").display().to_string();
    for (args, want) in [
        (vec!["--trials", "0"], "`trials`: must be 1 to 100,000, found 0"),
        (vec!["--trials", "4000000000"], "`trials`: must be 1 to 100,000"),
        (
            vec!["--seconds", "1e9"],
            "`seconds`: must be more than 0 and at most 3600",
        ),
        (
            vec!["--seconds", "1e308"],
            "`seconds`: must be more than 0 and at most 3600",
        ),
    ] {
        let mut a = vec!["chase", robot.as_str()];
        a.extend(args);
        let e = fails(&a);
        assert!(e.contains(want), "{a:?}: {e}");
    }
    let e = fails(&["check", &robot, "--seconds", "1e308"]);
    assert!(e.contains("must be 0 to 3600 s"), "{e}");

    std::fs::write(dir.join("syntax.yaml"), "evolve: [\n").unwrap();
    let e = fails(&["run", "--params", &d("syntax.yaml"), "--out", &d("r")]);
    assert!(e.contains("bad parameters") && e.contains("syntax.yaml"), "{e}");
    assert!(!dir.join("r").exists(), "no run directory for bad parameters");

    // An existing run is never overwritten.
    let run = d("run");
    ok(&["run", "--params", &smoke(), "--out", &run, "--quiet"]);
    let before = std::fs::read(dir.join("run/run.db")).unwrap();
    let e = fails(&["run", "--params", &smoke(), "--out", &run]);
    assert!(e.contains("already holds a run"), "{e}");
    assert_eq!(std::fs::read(dir.join("run/run.db")).unwrap(), before);

    // A hand-edited database whose last generation has no population: an error, not a panic.
    std::fs::create_dir_all(dir.join("edited")).unwrap();
    std::fs::copy(dir.join("run/run.db"), dir.join("edited/run.db")).unwrap();
    Connection::open(dir.join("edited/run.db"))
        .unwrap()
        .execute_batch(
            "DELETE FROM generations WHERE phase = 'evolve' AND generation > 1;
             UPDATE generations SET population = '[]' WHERE phase = 'evolve' AND generation = 1;",
        )
        .unwrap();
    let e = fails(&["resume", &d("edited")]);
    assert!(
        e.contains("has an empty population (was the database edited?)") && !e.contains("panicked"),
        "{e}"
    );

    // An output directory that cannot be made (a file is in the way).
    std::fs::write(dir.join("file"), "x").unwrap();
    let e = fails(&["run", "--params", &smoke(), "--out", &d("file/run")]);
    assert!(e.contains("cannot create run directory"), "{e}");

    let e = fails(&["front", &d("nowhere")]);
    assert!(e.contains("no run here"), "{e}");
    let e = fails(&["learn", &run, "--pick", "9999"]);
    assert!(e.contains("not a phase-1 individual"), "{e}");
    let e = fails(&["export", &run, "--out", &d("robot.yaml")]);
    assert!(e.contains("phase 2 has not been run"), "{e}");
    assert!(!dir.join("robot.yaml").exists());
    assert_eq!(
        std::fs::read(dir.join("run/run.db")).unwrap(),
        before,
        "failed commands change nothing"
    );

    // An artifact whose brains were made for another body is refused, naming the brain.
    let gecko = robot::body::standard::gecko();
    let snake = robot::body::standard::snake(3);
    let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
    let controller = MultiBrain::fig3(
        CpgWeights::random(&gecko, &mut rng, 1.0),
        CpgWeights::random(&gecko, &mut rng, 1.0),
    );
    let mut a = Artifact {
        format: robot::artifact::ARTIFACT_FORMAT,
        body: snake,
        controller,
        physics: PhysicsConfig::default(),
        provenance: Default::default(),
    };
    let e = Artifact::from_yaml(&a.to_yaml()).unwrap_err().to_string();
    assert!(
        e.contains("`follow`") && e.contains("6 oscillators for a body with 3 hinges"),
        "{e}"
    );

    // The artifact's format: a newer one is refused as such; one without `format` is format 1,
    // trained with the legacy physics, and may not name a physics of its own.
    a.body = gecko.clone();
    let text = a.to_yaml();
    assert!(text.starts_with("format: 3\n"), "{text}");
    assert_eq!(
        Artifact::from_yaml(&text).unwrap().physics,
        PhysicsConfig::default()
    );
    // Format 4 (a tree that may see the tilt) reads a two-brain robot as format 3 does.
    let v4 = Artifact::from_yaml(&text.replacen("format: 3", "format: 4", 1)).unwrap();
    assert_eq!((v4.format, &v4.controller), (4, &a.controller));
    let e = Artifact::from_yaml(&text.replacen("format: 3", "format: 5", 1))
        .unwrap_err()
        .to_string();
    assert!(e.contains("format 5 is not one this build reads (1 to 4)"), "{e}");
    let v1 = text.replacen("format: 3\n", "", 1);
    let e = Artifact::from_yaml(&v1).unwrap_err().to_string();
    assert!(e.contains("a format-1 artifact has no `physics:`"), "{e}");
    // Format 2 (2026-12-15) has no `pgs_iterations` or `colliders`: it was made with one pass
    // and box colliders, whatever today's default.
    a.physics = PhysicsConfig::dec15();
    let v2: String = a
        .to_yaml()
        .replacen("format: 3", "format: 2", 1)
        .lines()
        .filter(|l| !l.starts_with("  pgs_iterations:") && !l.starts_with("  colliders:"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(
        !v2.contains("pgs_iterations") && !v2.contains("colliders:"),
        "{v2}"
    );
    assert_eq!(Artifact::from_yaml(&v2).unwrap().physics, PhysicsConfig::dec15());
    assert_ne!(PhysicsConfig::dec15(), PhysicsConfig::default());
    a.physics = PhysicsConfig::legacy();
    let v1 = a.to_yaml().replacen("format: 3\n", "", 1);
    assert_eq!(Artifact::from_yaml(&v1).unwrap().format, 1);
    let mut bad = a.clone();
    bad.physics.steps_per_control = 0;
    let e = Artifact::from_yaml(&bad.to_yaml()).unwrap_err().to_string();
    assert!(
        e.contains("physics: steps_per_control must be 1 to 64, found 0"),
        "{e}"
    );
    let e = Artifact::load(&dir.join("none.yaml")).unwrap_err().to_string();
    assert!(e.contains("cannot read") && e.contains("none.yaml"), "{e}");
}

#[test]
fn output_into_a_closed_pipe_ends_quietly() {
    use std::os::unix::process::ExitStatusExt;
    let robot = root().join("params/robots/quick.yaml");
    // A pipe whose reader is gone before the child starts: `| head -1` that has already ended.
    let (reader, closed) = std::io::pipe().unwrap();
    drop(reader);
    let child = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args(["check", &robot.display().to_string(), "--seconds", "2"])
        .stdout(closed)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(
        out.status.signal(),
        Some(13),
        "ended by SIGPIPE, as Unix tools are"
    );
}

#[test]
fn output_onto_a_full_disk_is_a_clear_error() {
    // `> /dev/full`: every write fails with ENOSPC.
    let robot = root().join("params/robots/quick.yaml");
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args(["check", &robot.display().to_string(), "--seconds", "2"])
        .stdout(full)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        err.contains("error: cannot write to standard output: No space left on device"),
        "{err}"
    );
    assert_eq!(out.status.code(), Some(1));
}
