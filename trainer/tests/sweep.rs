//! Seed sweeps as a user runs them: on this machine (killed midway and continued), as a Slurm
//! job array with one task cancelled and resubmitted (ignored unless asked for: it needs a cluster,
//! `.ci/slurm.sh start` then `cargo test --release --workspace --test sweep -- --ignored`, as
//! `.ci/run` does), and their errors.

mod common;

use common::{fails, last_generation, ok, scratch, trainer, wait_for};
use rusqlite::Connection;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

/// A few seconds per seed: long enough to be caught midway, short enough for CI.
const PARAMS: &str = "seed: 7
evaluation: { duration: 10.0, sample_period: 0.2, rotation: net }
evolve: { population: 6, offspring: 4, generations: 20, tournament: 2 }
learn: { population: 6, offspring: 4, generations: 6, tournament: 2 }
body: { max_modules: 8 }
";

/// The sweep command over `seeds` into `out`, with short searches and chases.
fn sweep_args(params: &Path, seeds: &str, out: &Path) -> Vec<String> {
    [
        "sweep",
        "--params",
        &params.display().to_string(),
        "--seeds",
        seeds,
        "--out",
        &out.display().to_string(),
        "--trials",
        "2",
        "--seconds-one",
        "20",
        "--seconds-two",
        "25",
    ]
    .map(String::from)
    .to_vec()
}

fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

/// The last stored generation of phase 1 in `run`, if its database is readable yet.
fn generations(run: &Path) -> Option<i64> {
    last_generation(run, "evolve")
}

/// `pruned` (a checkpoint of `full`, or its continuation) records every individual of `full`
/// alike, with its genomes or none.
fn same_records(full: &Path, pruned: &Path) {
    let (f, p) = (individuals(full), individuals(pruned));
    assert_eq!(f.len(), p.len(), "{}", pruned.display());
    for (x, y) in f.iter().zip(&p) {
        assert_eq!((x.0, &x.1, &x.3), (y.0, &y.1, &y.3));
        assert!(y.2.is_empty() || y.2 == x.2, "individual {}", x.0);
    }
}

/// Every individual of a run database, in id order.
fn individuals(run: &Path) -> Vec<(i64, String, String, String)> {
    let c = Connection::open(run.join("run.db")).unwrap();
    let mut s = c
        .prepare("SELECT id, phase, brain_genome, objectives FROM individuals ORDER BY id")
        .unwrap();
    s.query_map([], |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?, r.get(3)?)))
        .unwrap()
        .map(Result::unwrap)
        .collect()
}

/// Seeds `seeds` of sweeps `a` and `b` hold the same runs, artifacts (their provenance's
/// run directory aside) and searches and chases, bit for bit.
fn same_results(a: &Path, b: &Path, seeds: &[u64]) {
    for s in seeds {
        let (x, y) = (a.join(format!("seed-{s:02}")), b.join(format!("seed-{s:02}")));
        assert!(!individuals(&x).is_empty());
        assert_eq!(
            individuals(&x),
            individuals(&y),
            "seed {s}: the run databases differ"
        );
        same_outputs(&x, &y);
    }
}

/// Seed directories `x` and `y` hold the same artifact (its provenance's run directory
/// aside), the same searches and chases and the same report plots, bit for bit.
fn same_outputs(x: &Path, y: &Path) {
    let robot = |d: &Path| {
        let text = std::fs::read_to_string(d.join("robot.yaml")).unwrap();
        text.lines()
            .filter(|l| !l.trim_start().starts_with("run: "))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(robot(x), robot(y), "{}: the artifacts differ", y.display());
    for f in ["chase_one.json", "chase_two.json"] {
        let read = |d: &Path| std::fs::read(d.join(f)).unwrap();
        assert!(read(x) == read(y), "{}: {f} differs", y.display());
    }
    // The protocol's last step: the seed's own report, its plots the same byte for byte.
    for f in common::REPORT_PLOTS.iter().chain(&["chase.md"]) {
        let read = |d: &Path| std::fs::read(d.join("report").join(f)).unwrap();
        if *f == "chase.md" {
            assert!(
                !read(x).is_empty() && !read(y).is_empty(),
                "{}: no chase table",
                y.display()
            );
        } else {
            assert!(read(x) == read(y), "{}: report/{f} differs", y.display());
        }
    }
}

#[test]
fn a_local_sweep_killed_midway_ends_as_one_that_ran_through() {
    let d = scratch("sweep_local");
    let params = d.join("params.yaml");
    std::fs::write(&params, PARAMS).unwrap();
    let (whole, killed) = (d.join("whole"), d.join("killed"));

    let mut args = sweep_args(&params, "1-2", &whole);
    args.extend(["--jobs", "2"].map(String::from));
    let out = ok(&strs(&args));
    assert!(
        out.contains("2 seeds to run (1-2), 2 at a time, 1 threads each"),
        "{out}"
    );
    assert!(out.contains("seed   1  done in"), "{out}");

    // One at a time, SIGKILLed once seed 1 has stored a generation of phase 1.
    let mut args = sweep_args(&params, "1-2", &killed);
    args.extend(["--jobs", "1", "--quiet"].map(String::from));
    let mut child = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args(&args)
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let seed1 = killed.join("seed-01");
    wait_for(Duration::from_secs(120), "seed 1's first generations", || {
        generations(&seed1).is_some_and(|g| g >= 2)
    });
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        !seed1.join("chase_two.json").exists(),
        "the kill came before the end"
    );
    let status = ok(&["sweep", "status", &killed.display().to_string()]);
    assert!(status.contains("seed   1  phase 1, generation "), "{status}");
    // No seed done to go by: seed 2 has no ETA, and so the sweep has none.
    assert!(status.contains("seed   2  not started\n"), "{status}");
    assert!(status.contains("0 of 2 seeds done\n"), "{status}");
    let none = d.join("none").display().to_string();
    let e = fails(&["archive", &killed.display().to_string(), "--out", &none]);
    assert!(e.contains("no seed of this sweep is done yet"), "{e}");

    // The same command again continues; then there is nothing left to do.
    ok(&strs(&args));
    same_results(&whole, &killed, &[1, 2]);
    let status = ok(&["sweep", "status", &killed.display().to_string()]);
    assert!(
        status.contains("seed   1  done") && status.contains("2 of 2 seeds done"),
        "{status}"
    );
    let again = ok(&strs(&sweep_args(&params, "1-2", &killed)));
    assert!(again.contains("every seed of"), "{again}");

    // Each seed is an ordinary run directory; the report pools the sweep.
    let front = ok(&["front", &whole.join("seed-02").display().to_string()]);
    assert!(front.contains("rank"), "{front}");
    let report = ok(&["report", &whole.display().to_string()]);
    assert!(report.contains("| mean ± std of 2 runs |"), "{report}");
    assert!(report.contains("| the paper (mean of 30 runs) |"), "{report}");
    assert!(report.contains("| all 2 runs pooled | "), "{report}");
    // Two runs of as many trials: the median run's MAE is the pooled one.
    let mae = |row: &str| {
        let line = report.lines().find(|l| l.starts_with(row)).unwrap();
        line.split('|')
            .nth(3)
            .unwrap()
            .split('±')
            .next()
            .unwrap()
            .trim()
            .to_string()
    };
    let median = mae("| the median run (each column apart) |");
    assert_eq!(median, mae("| all 2 runs pooled |"), "{report}");
    // Table 2's "the pick" column is the picked body's phase-1 rotation, as its artifact says.
    let robot = std::fs::read_to_string(whole.join("seed-01/robot.yaml")).unwrap();
    let robot: serde_yaml::Value = serde_yaml::from_str(&robot).unwrap();
    let own = &robot["provenance"]["body_phase1_objectives"]["rotation"];
    let row = report.lines().find(|l| l.contains("seed-01 (body")).unwrap();
    let pick = row.split('|').nth(4).unwrap().trim();
    assert_eq!(pick, format!("{:.3}", own.as_f64().unwrap()), "{report}");
    assert!(whole.join("report/chase.md").is_file());
    assert!(whole.join("report/final_population.svg").is_file());

    // Archived (summary and chases, no database), the seeds give the same report: the same
    // tables but for the directories named, the same plots byte for byte.
    let arch = d.join("archive");
    let out = ok(&[
        "archive",
        &whole.display().to_string(),
        "--out",
        &arch.display().to_string(),
    ]);
    assert!(
        out.contains(&format!("archived {}", arch.join("seed-02").display())),
        "{out}"
    );
    for s in ["seed-01", "seed-02"] {
        assert!(!arch.join(s).join("run.db").exists());
        assert!(arch.join(s).join("chase_two.json").is_file());
    }
    let seeds = [arch.join("seed-01"), arch.join("seed-02")].map(|p| p.display().to_string());
    let archived = ok(&[
        &["report"],
        &strs(&seeds)[..],
        &["--out", &arch.join("report").display().to_string()],
    ]
    .concat());
    assert_eq!(
        archived,
        report.replace(&whole.display().to_string(), &arch.display().to_string())
    );
    for f in common::REPORT_PLOTS {
        let read = |d: &Path| std::fs::read(d.join("report").join(f)).unwrap();
        assert!(read(&whole) == read(&arch), "{f}");
    }
    // Archiving again replaces it; a run of other parameters may not.
    let again = [
        "archive",
        &whole.display().to_string(),
        "--out",
        &arch.display().to_string(),
    ]
    .map(String::from);
    ok(&strs(&again));
    // Into the sweep itself or into one of its runs (issue 45, defect 10): refused, nothing
    // written.
    for out in [whole.clone(), whole.join("seed-01/archive")] {
        let e = fails(&[
            "archive",
            &whole.display().to_string(),
            "--out",
            &out.display().to_string(),
        ]);
        assert!(
            e.contains("which it reads; archive into another directory"),
            "{e}"
        );
    }
    assert!(!whole.join("seed-01/summary.json").exists() && !whole.join("seed-01/archive").exists());
    let file = arch.join("seed-01/summary.json");
    let mut summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    summary["params"] = "seed: 9".into();
    std::fs::write(&file, summary.to_string()).unwrap();
    let e = fails(&strs(&again));
    assert!(
        e.contains("seed-01 already archives a run of other parameters than"),
        "{e}"
    );
    archive_leaves_out_unfinished_seeds(&whole, &d.join("half"));
    archive_refuses_chases_that_do_not_read(&whole, &d.join("corrupt"));
}

/// `whole`'s seed 1 copied into `dir` with its one-target chase truncated, then empty, then a
/// directory: archiving it fails, naming the file, and writes nothing (issue 45, defect 3:
/// the truncated and empty files were archived as they were, the directory left out).
fn archive_refuses_chases_that_do_not_read(whole: &Path, dir: &Path) {
    let run = dir.join("seed-01");
    std::fs::create_dir_all(&run).unwrap();
    for f in ["run.db", "robot.yaml", "chase_one.json", "chase_two.json"] {
        std::fs::copy(whole.join("seed-01").join(f), run.join(f)).unwrap();
    }
    let chase = run.join("chase_one.json");
    let text = std::fs::read_to_string(&chase).unwrap();
    let arch = dir.join("archive");
    let archive = || {
        fails(&[
            "archive",
            &run.display().to_string(),
            "--out",
            &arch.display().to_string(),
        ])
    };
    for broken in [&text[..text.len() / 2], ""] {
        std::fs::write(&chase, broken).unwrap();
        let e = archive();
        assert!(
            e.contains(&format!("{}: not a search and chase", chase.display())),
            "{e}"
        );
        assert!(!arch.exists(), "nothing is written");
    }
    std::fs::remove_file(&chase).unwrap();
    std::fs::create_dir(&chase).unwrap();
    let e = archive();
    assert!(e.contains(&format!("cannot read {}", chase.display())), "{e}");
    assert!(!arch.exists(), "nothing is written");
}

/// `whole`, a done sweep of seeds 1 and 2, copied into `half` with seed 2 unfinished (its
/// database but no chases): archiving `half` takes seed 1 and says it left seed 2 out.
fn archive_leaves_out_unfinished_seeds(whole: &Path, half: &Path) {
    let files = [
        "params.yaml",
        "sweep.yaml",
        "seed-01/run.db",
        "seed-01/robot.yaml",
        "seed-01/chase_one.json",
        "seed-01/chase_two.json",
        "seed-01/report/chase.md",
        "seed-02/run.db",
    ];
    for f in files {
        std::fs::create_dir_all(half.join(f).parent().unwrap()).unwrap();
        std::fs::copy(whole.join(f), half.join(f)).unwrap();
    }
    let arch = half.join("archive");
    let out = trainer(&[
        "archive",
        &half.display().to_string(),
        "--out",
        &arch.display().to_string(),
    ]);
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert!(out.status.success(), "{stdout}\n{stderr}");
    assert!(
        stdout.contains("archived") && stdout.contains("seed-01"),
        "{stdout}"
    );
    let note = format!(
        "note: {} is not done yet: left out",
        half.join("seed-02").display()
    );
    assert!(stderr.contains(&note), "{stderr}");
    assert!(arch.join("seed-01/chase_two.json").is_file());
    assert!(!arch.join("seed-02").exists());
}

#[test]
fn a_checkpoint_of_a_seed_killed_in_phase_2_carried_elsewhere_ends_as_the_seed_that_ran_through() {
    let d = scratch("sweep_checkpoint");
    let params = d.join("params.yaml");
    // Phase 2's follow task runs beside the rotate task's best ever brain, so it reads that.
    let text = PARAMS.replace("rotation: net }", "rotation: net, chase_target: [-2.0, 0.0] }");
    assert_ne!(text, PARAMS);
    std::fs::write(&params, text).unwrap();
    let path = |p: &Path| p.display().to_string();
    let (whole, killed, moved) = (d.join("whole"), d.join("killed"), d.join("moved"));
    ok(&strs(&sweep_args(&params, "1", &whole)));

    // SIGKILLed while phase 2 learns the rotate brain.
    let mut args = sweep_args(&params, "1", &killed);
    args.push("--quiet".into());
    let mut child = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args(&args)
        .spawn()
        .unwrap();
    let seed1 = killed.join("seed-01");
    wait_for(Duration::from_secs(180), "phase 2's rotate generations", || {
        last_generation(&seed1, "learn/%/rotate").is_some_and(|g| g >= 2)
    });
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        !seed1.join("robot.yaml").exists(),
        "the kill came before phase 2's end"
    );

    // The checkpoint: every record, fewer genomes, a smaller file.
    let ckpt = d.join("checkpoints/seed-01");
    let out = ok(&["checkpoint", &path(&seed1), "--out", &path(&ckpt)]);
    assert!(
        out.contains("checkpoint of") && out.contains("trainer resume"),
        "{out}"
    );
    let size = |p: &Path| std::fs::metadata(p.join("run.db")).unwrap().len();
    assert!(size(&ckpt) < size(&seed1), "{} >= {}", size(&ckpt), size(&seed1));
    same_records(&seed1, &ckpt);
    let rows = individuals(&ckpt);
    let dropped = rows.iter().find(|r| r.2.is_empty() && r.1 == "evolve");
    let id = dropped.expect("some phase-1 genomes are dropped").0.to_string();
    let svg = path(&d.join("x.svg"));
    let e = fails(&["render", &path(&ckpt), "--id", &id, "--out", &svg]);
    assert!(e.contains("genomes are not in this checkpoint"), "{e}");
    // Made again, it replaces the checkpoint; it replaces nothing else.
    ok(&["checkpoint", &path(&seed1), "--out", &path(&ckpt), "--quiet"]);
    let e = fails(&[
        "checkpoint",
        &path(&seed1),
        "--out",
        &path(&whole.join("seed-01")),
    ]);
    assert!(e.contains("not an earlier checkpoint of"), "{e}");
    // Into the run itself, into a directory inside it, or into one that holds it (issue 45,
    // defect 10: the sweep root got a run.db): refused before anything is written.
    for out in [seed1.clone(), seed1.join("sub"), killed.clone()] {
        let e = fails(&["checkpoint", &path(&seed1), "--out", &path(&out)]);
        assert!(e.contains("is the run itself, inside it or holds it"), "{e}");
    }
    assert!(!seed1.join("sub").exists() && !killed.join("run.db").exists());

    // Carried into a new sweep as its seed 1, it continues to the uninterrupted seed's result.
    let db = |s: &str, into: &Path| {
        std::fs::create_dir_all(into.join(s)).unwrap();
        std::fs::copy(ckpt.join("run.db"), into.join(s).join("run.db")).unwrap();
    };
    db("seed-01", &moved);
    ok(&strs(&sweep_args(&params, "1", &moved)));
    same_outputs(&whole.join("seed-01"), &moved.join("seed-01"));
    same_records(&whole.join("seed-01"), &moved.join("seed-01"));
    // ...and its report's summary is the uninterrupted seed's.
    let summary = |s: &Path, name: &str| {
        let out = d.join(name);
        ok(&["archive", &path(s), "--out", &path(&out), "--quiet"]);
        std::fs::read(out.join("seed-01/summary.json")).unwrap()
    };
    let same = summary(&whole.join("seed-01"), "a") == summary(&moved.join("seed-01"), "b");
    assert!(same, "the summaries differ");

    // Carried in as another seed, it is refused.
    let wrong = d.join("wrong");
    db("seed-02", &wrong);
    let out = trainer(&strs(&sweep_args(&params, "2", &wrong)));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("it holds a run of other parameters than the sweep's for seed 2"),
        "{err}"
    );
}

#[test]
fn two_sweeps_on_one_directory_leave_each_other_s_seeds_alone() {
    // Issue 45, defect 2: the second sweep wrote `failed.txt` into the seed the first was
    // running, and `sweep status` said FAILED for ever.
    let dir = scratch("two_sweeps");
    let params = dir.join("params.yaml");
    std::fs::write(&params, PARAMS).unwrap();
    let out = dir.join("sweep");
    let mut args = sweep_args(&params, "1-2", &out);
    args.extend(["--jobs", "1", "--threads", "1"].map(String::from));
    let spawn = || {
        Command::new(env!("CARGO_BIN_EXE_trainer"))
            .args(&args)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    let (a, b) = (spawn(), spawn());
    let (a, b) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
    let said = format!(
        "{}\n{}",
        String::from_utf8_lossy(&a.stderr),
        String::from_utf8_lossy(&b.stderr)
    );
    for seed in ["seed-01", "seed-02"] {
        assert!(!out.join(seed).join("failed.txt").exists(), "{seed}: {said}");
    }
    // A sweep that found a seed taken says so; once both are over, both seeds are done.
    if !(a.status.success() && b.status.success()) {
        assert!(said.contains("seed.lock"), "{said}");
    }
    let status = ok(&["sweep", "status", out.to_str().unwrap()]);
    assert!(
        status.contains("2 of 2 seeds done") && !status.contains("FAILED"),
        "{status}"
    );
    // A failure record that a done seed outlived (as builds before the lock left) is shown
    // until the sweep runs again, which clears it.
    std::fs::write(out.join("seed-01/failed.txt"), "an old attempt\n").unwrap();
    let status = ok(&["sweep", "status", out.to_str().unwrap()]);
    assert!(status.contains("FAILED: an old attempt"), "{status}");
    ok(&strs(&args));
    let status = ok(&["sweep", "status", out.to_str().unwrap()]);
    assert!(!status.contains("FAILED"), "{status}");
}

#[test]
fn sweep_errors_name_the_seed_the_file_and_the_way_out() {
    let d = scratch("sweep_errors");
    let params = d.join("params.yaml");
    std::fs::write(&params, PARAMS).unwrap();
    let sweep = d.join("s");
    // A seed whose directory holds something that is not a run: it fails, and says where.
    std::fs::create_dir_all(sweep.join("seed-03")).unwrap();
    std::fs::write(sweep.join("seed-03/run.db"), "not a database").unwrap();
    let out = trainer(&strs(&sweep_args(&params, "3", &sweep)));
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("seed   3  FAILED: run database"), "{err}");
    assert!(err.contains("1 of 1 seeds failed: 3"), "{err}");
    assert!(err.contains("seed-03/failed.txt"), "{err}");
    let status = ok(&["sweep", "status", &sweep.display().to_string()]);
    assert!(status.contains("seed   3  unreadable: run database"), "{status}");
    assert!(status.contains("FAILED: run database"), "{status}");

    // Other parameters or trials for an existing sweep.
    let other = d.join("other.yaml");
    std::fs::write(&other, PARAMS.replace("generations: 20", "generations: 21")).unwrap();
    let out = trainer(&strs(&sweep_args(&other, "3", &sweep)));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("it holds a sweep of other parameters"), "{err}");
    let mut args = sweep_args(&params, "3", &sweep);
    args[8] = "5".into(); // --trials
    let err = String::from_utf8_lossy(&trainer(&strs(&args)).stderr).to_string();
    assert!(err.contains("it holds a sweep of 2 trials"), "{err}");
    // A seed list that does not parse, and a new sweep without seeds.
    let err = String::from_utf8_lossy(&trainer(&["sweep", "--seeds", "3-1"]).stderr).to_string();
    assert!(err.contains("a range goes from low to high"), "{err}");
    let fresh = d.join("fresh").display().to_string();
    let err = String::from_utf8_lossy(&trainer(&["sweep", "--out", &fresh]).stderr).to_string();
    assert!(err.contains("a new sweep needs its seeds"), "{err}");

    // --slurm where Slurm is not installed.
    let empty = d.join("no-tools");
    std::fs::create_dir_all(&empty).unwrap();
    let mut args = sweep_args(&params, "4", &d.join("slurm"));
    args.push("--slurm".into());
    let out = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args(&args)
        .env("PATH", &empty)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("`sbatch` is not on PATH"), "{err}");
}

/// Runs `program args`, returning its standard output.
fn run(program: &str, args: &[&str]) -> String {
    let out = Command::new(program).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{program} {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The job id in `trainer sweep --slurm`'s answer.
fn job_id(answer: &str) -> String {
    answer
        .split_whitespace()
        .skip_while(|w| *w != "job")
        .nth(1)
        .unwrap_or_else(|| panic!("no job id in {answer:?}"))
        .trim_end_matches(':')
        .to_string()
}

/// Waits (at most `limit`) until Slurm has no task of `job` pending or running.
fn wait_for_job(job: &str, limit: Duration) {
    wait_for(limit, &format!("Slurm job {job}"), || {
        run("squeue", &["-h", "-j", job, "-o", "%i"]).trim().is_empty()
    });
}

#[test]
#[ignore = "needs a Slurm cluster: .ci/slurm.sh start, then -- --ignored (as .ci/run does)"]
fn a_slurm_sweep_with_a_cancelled_task_resubmitted_ends_as_a_local_one() {
    let d = scratch("sweep_slurm");
    let params = d.join("params.yaml");
    std::fs::write(&params, PARAMS).unwrap();
    let (local, slurm) = (d.join("local"), d.join("slurm"));
    let mut args = sweep_args(&params, "1-3", &local);
    args.extend(["--jobs", "2", "--quiet"].map(String::from));
    ok(&strs(&args));

    let mut args = sweep_args(&params, "1-3", &slurm);
    args.extend(["--slurm", "--cpus-per-task", "1"].map(String::from));
    let job = job_id(&ok(&strs(&args)));
    let script = std::fs::read_to_string(slurm.join("sweep.sbatch")).unwrap();
    assert!(script.contains("#SBATCH --array=1-3\n"), "{script}");
    // Cancel seed 2's task once it is under way.
    let seed2 = slurm.join("seed-02");
    wait_for(
        Duration::from_secs(180),
        "seed 2's task to store generations",
        || generations(&seed2).is_some_and(|g| g >= 2),
    );
    run("scancel", &[&format!("{job}_2")]);
    wait_for_job(&job, Duration::from_secs(300));
    assert!(
        !seed2.join("chase_two.json").exists(),
        "seed 2 was cancelled before its end"
    );
    for s in ["seed-01", "seed-03"] {
        assert!(slurm.join(s).join("chase_two.json").is_file(), "{s} finished");
    }
    assert!(slurm.join("logs/seed-02.log").is_file());
    let status = ok(&["sweep", "status", &slurm.display().to_string()]);
    assert!(
        status.contains("seed   2  phase") && status.contains("2 of 3 seeds done"),
        "{status}"
    );
    // Seeds 1 and 3 done give the rates of the phases seed 2 has not begun.
    assert!(
        status.contains(", ETA ") && status.contains("; the rest need about "),
        "{status}"
    );

    // The same command again submits what is left: seed 2, which resumes.
    let again = job_id(&ok(&strs(&args)));
    assert_ne!(again, job);
    let script = std::fs::read_to_string(slurm.join("sweep.sbatch")).unwrap();
    assert!(script.contains("#SBATCH --array=2\n"), "{script}");
    wait_for_job(&again, Duration::from_secs(300));
    same_results(&local, &slurm, &[1, 2, 3]);
    let status = ok(&["sweep", "status", &slurm.display().to_string()]);
    assert!(status.contains("3 of 3 seeds done"), "{status}");
    let report = ok(&["report", &slurm.display().to_string()]);
    assert!(report.contains("| all 3 runs pooled | "), "{report}");
    let nothing = ok(&strs(&args));
    assert!(nothing.contains("nothing to submit"), "{nothing}");

    // A submission Slurm refuses, and a task whose seed fails: each says which and where.
    let broken = d.join("broken");
    let mut args = sweep_args(&params, "4", &broken);
    args.push("--slurm".into());
    let mut refused = args.clone();
    refused.extend(["--partition", "no-such-partition"].map(String::from));
    let out = trainer(&strs(&refused));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("sbatch refused"), "{err}");
    std::fs::create_dir_all(broken.join("seed-04")).unwrap();
    std::fs::write(broken.join("seed-04/run.db"), "not a database").unwrap();
    let job = job_id(&ok(&strs(&args)));
    wait_for_job(&job, Duration::from_secs(120));
    let status = ok(&["sweep", "status", &broken.display().to_string()]);
    assert!(status.contains("seed   4  unreadable: run database"), "{status}");
    assert!(status.contains("FAILED: run database"), "{status}");
    assert!(status.contains("logs/seed-04.log)"), "{status}");
}
