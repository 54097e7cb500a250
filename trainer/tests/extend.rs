//! `trainer extend`: a righting brain learned on a committed robot's body, deterministic
//! whatever the threads and after a kill, and the robot it writes.

mod common;

use common::{fails, last_generation, ok, root, scratch, wait_for};
use robot::artifact::Artifact;
use robot::controller::{RIGHT, Righting};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;
use trainer::evaluate::{Job, evaluate};
use trainer::params::ExperimentParams;
use trainer::phase::Task;

/// A short righting search: 6 + 4 x 30 evaluations of one 10-s pose.
const PARAMS: &str = "seed: 3
evaluation: { righting: { duration: 10.0, poses: 1 } }
learn: { population: 6, offspring: 4, generations: 30, tournament: 2 }
";

fn robot_path() -> String {
    root().join("params/robots/quick.yaml").display().to_string()
}

fn extend_args<'a>(params: &'a str, out: &'a str, threads: &'a str) -> Vec<&'a str> {
    let robot: &'static str = Box::leak(robot_path().into_boxed_str());
    vec![
        "--quiet",
        "extend",
        robot,
        "--params",
        params,
        "--out",
        out,
        "--threads",
        threads,
    ]
}

/// The robots `trainer extend` writes under `params` on 1 thread, on 2, and killed once
/// `reached` holds of its run directory (checked by `killed` there) and then continued on 2;
/// also the directories and the parameter file's path.
fn three_ways(
    name: &str,
    params: &str,
    reached: impl Fn(&Path) -> bool,
    killed_check: impl Fn(&Path),
) -> ([Artifact; 3], [PathBuf; 3], PathBuf) {
    let dir = scratch(name);
    let file = dir.join("params.yaml");
    std::fs::write(&file, params).unwrap();
    let p = file.to_str().unwrap();
    let dirs = [dir.join("one"), dir.join("two"), dir.join("killed")];
    let path = |d: &Path| d.display().to_string();
    ok(&extend_args(p, &path(&dirs[0]), "1"));
    ok(&extend_args(p, &path(&dirs[1]), "2"));
    let mut child = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args(extend_args(p, &path(&dirs[2]), "1"))
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    wait_for(Duration::from_secs(120), "the generation to kill at", || {
        reached(&dirs[2])
    });
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!dirs[2].join("robot.yaml").exists(), "killed before the end");
    killed_check(&dirs[2]);
    ok(&extend_args(p, &path(&dirs[2]), "2"));
    let robots = dirs
        .clone()
        .map(|d| Artifact::load(&d.join("robot.yaml")).unwrap());
    (robots, dirs, file)
}

/// `right`'s objectives under `params` on `base`'s body and physics, as `extend` evaluates it.
fn righting_score(params: &str, base: &Artifact, right: &robot::controller::Brain) -> Vec<f64> {
    let mut xp = ExperimentParams::from_yaml(params).unwrap();
    xp.evaluation.physics = base.physics.clone();
    let spec = xp.task(&Task::right()).unwrap();
    let job = Job {
        task: &Task::right(),
        spec: &spec,
        tree: None,
    };
    evaluate(&base.body, right.weights.clone(), Some(&job), &xp.evaluation).objectives
}

#[test]
fn extend_learns_a_righting_brain_the_same_whatever_the_threads_and_after_a_kill() {
    // Killed after its fifth generation, then continued.
    let ([a, b, c], [one, ..], params) = three_ways(
        "extend",
        PARAMS,
        |d| last_generation(d, "extend/right").is_some_and(|g| g >= 5),
        |d| assert!(last_generation(d, "extend/right").unwrap() < 30),
    );
    let dir = one.parent().unwrap().to_path_buf();
    let p = params.to_str().unwrap();
    let path = |d: &Path| d.display().to_string();
    let read = |d: &Path| Artifact::load(&d.join("robot.yaml")).unwrap();
    assert_eq!(a.controller, b.controller);
    assert_eq!(a.controller, c.controller);
    assert_eq!(
        a.provenance["extended"]["individual"],
        c.provenance["extended"]["individual"]
    );

    // The robot: the base with a third brain and the righting edges, format 4.
    let base = Artifact::load(std::path::Path::new(&robot_path())).unwrap();
    let right = a.controller.brains[RIGHT].clone();
    assert_eq!(a.format, robot::artifact::TREE_FORMAT);
    assert_eq!((&a.body, &a.physics), (&base.body, &base.physics));
    assert_eq!(
        a.controller,
        base.controller
            .clone()
            .with_righting(right.clone(), Righting::default())
    );
    assert_eq!(right.steering, None);
    // Its recorded fitness is what an evaluation of its weights gives (the known value), and
    // it beats lying still on its back (-1).
    let fitness = a.provenance["extended"]["fitness"].as_f64().unwrap();
    assert_eq!(righting_score(PARAMS, &base, &right), vec![fitness]);
    assert!(fitness > -1.0, "{fitness}");

    // Run again: nothing left to learn, the same robot.
    ok(&extend_args(p, &path(&one), "2"));
    assert_eq!(read(&one), a);
    // Another robot, other parameters or `trainer resume` in that directory are refused.
    let gecko = dir.join("other.yaml");
    let mut other = base.clone();
    other.provenance = serde_yaml::Value::Null;
    other.controller.tree.transitions.pop();
    std::fs::write(&gecko, other.to_yaml()).unwrap();
    let e = fails(&[
        "extend",
        gecko.to_str().unwrap(),
        "--params",
        p,
        "--out",
        &path(&one),
    ]);
    assert!(e.contains("holds a run with another robot"), "{e}");
    let e = fails(&[
        "extend",
        &robot_path(),
        "--params",
        p,
        "--seed",
        "4",
        "--out",
        &path(&one),
    ]);
    assert!(e.contains("holds a run with other parameters"), "{e}");
    let e = fails(&["resume", &path(&one)]);
    assert!(e.contains("extends a robot with one more brain"), "{e}");
    let e = fails(&[
        "extend",
        &robot_path(),
        "--task",
        "follow",
        "--params",
        p,
        "--out",
        &path(&dir.join("f")),
    ]);
    assert!(e.contains("`follow` has no tree edges"), "{e}");
    let e = fails(&[
        "extend",
        &robot_path(),
        "--task",
        "jump",
        "--out",
        &path(&dir.join("f")),
    ]);
    assert!(e.contains("`jump` is not a task of the parameters"), "{e}");
}

#[test]
fn extend_learns_a_task_declared_only_in_yaml_and_joins_it_by_its_edges() {
    // The worked example of docs/guide/tasks.md (params/quick_side.yaml) on a small budget,
    // on a robot that has its righting brain already.
    let dir = scratch("extend_side");
    let text = std::fs::read_to_string(root().join("params/quick_side.yaml")).unwrap();
    let small = text.replace(
        "learn: { population: 30, offspring: 15, generations: 40, tournament: 2 }",
        "learn: { population: 4, offspring: 2, generations: 2, tournament: 2 }",
    );
    assert_ne!(small, text, "the example's learn sizes");
    let params = dir.join("side.yaml");
    std::fs::write(&params, &small).unwrap();
    let robot = root().join("params/robots/quick/chase_alone_right/seed-01.yaml");
    let out = dir.join("side");
    let args = |out: &std::path::Path| {
        let strings = [
            "--quiet",
            "extend",
            robot.to_str().unwrap(),
            "--params",
            params.to_str().unwrap(),
            "--task",
            "side",
            "--out",
            out.to_str().unwrap(),
            "--threads",
            "2",
        ];
        strings.map(String::from)
    };
    let args = args(&out);
    ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let a = Artifact::load(&out.join("robot.yaml")).unwrap();
    let base = Artifact::load(&robot).unwrap();
    // Four brains; the tree is the base's with the side edges: the two into it last but one
    // ... after every other edge, in their order, and the righting edge still first.
    assert_eq!(
        a.controller.brains.keys().collect::<Vec<_>>(),
        ["follow", "right", "rotate", "side"]
    );
    let p = ExperimentParams::from_yaml(&small).unwrap();
    let side = p.task(&Task::new("side").unwrap()).unwrap();
    let n = base.controller.tree.transitions.len();
    assert_eq!(
        a.controller.tree.transitions[..n],
        base.controller.tree.transitions[..]
    );
    assert_eq!(a.controller.tree.transitions[n..], side.edges[..]);
    assert_eq!(a.controller.brains["side"].steering, None);
    assert_eq!(a.provenance["extended"]["task"].as_str(), Some("side"));
    assert_eq!(
        a.provenance["extended"]["declared"]["measure"].as_str(),
        Some("righting")
    );
    // Lying on its side for a second hands the robot to the side brain; over on its back, the
    // righting edge (first) takes it from there; level for a second, it searches again.
    let mut c = robot::controller::Controller::new(&a.body, &a.controller).unwrap();
    let mut steps = |tilt: f64, n: usize| {
        let obs = robot::controller::Observation {
            tilt,
            ..Default::default()
        };
        let states: Vec<String> = (0..n)
            .map(|_| c.step(&obs, 1.0 / 60.0).state.to_string())
            .collect();
        states
    };
    let on_side = steps(1.5, 70);
    assert!(
        on_side[..50].iter().all(|s| s == "rotate") && on_side[69] == "side",
        "{on_side:?}"
    );
    assert_eq!(steps(3.0, 1), ["right"]);
    assert_eq!(steps(1.5, 1), ["right"]);
    assert_eq!(steps(0.3, 70)[69], "rotate");
    // `trainer righting --roll` lays it on its side.
    let r: serde_json::Value = serde_json::from_str(&ok(&[
        "righting",
        out.join("robot.yaml").to_str().unwrap(),
        "--trials",
        "2",
        "--roll",
        "1.5708",
        "--json",
    ]))
    .unwrap();
    let roll = r["trials"][0]["pose"][0].as_f64().unwrap();
    assert!((roll - std::f64::consts::FRAC_PI_2).abs() <= 0.351, "{roll}");
}

/// The same search done directly: CMA-ES on the CPG vector for 6 + 4 x 30 = 126 evaluations
/// (the quick robot's 9 hinges: 69 numbers, 16 a generation, so 7 generations).
const CMA_PARAMS: &str = "seed: 3
evaluation: { righting: { duration: 10.0, poses: 1 } }
learn: { population: 6, offspring: 4, generations: 30, tournament: 2, search: cma }
";

/// The generations a direct search in `run` has stored.
fn cma_generation(run: &std::path::Path) -> Option<u64> {
    let text = std::fs::read_to_string(run.join("cma.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    v["state"]["generation"].as_u64()
}

#[test]
fn extend_with_learn_search_cma_searches_the_vector_the_same_whatever_the_threads_and_after_a_kill() {
    let ([a, b, c], [one, ..], params) = three_ways(
        "extend-cma",
        CMA_PARAMS,
        |d| cma_generation(d).is_some_and(|g| g >= 3),
        |_| {},
    );
    let dir = one.parent().unwrap().to_path_buf();
    let p = params.to_str().unwrap();
    let path = |d: &Path| d.display().to_string();
    let read = |d: &Path| Artifact::load(&d.join("robot.yaml")).unwrap();
    assert_eq!(a.controller, b.controller);
    assert_eq!(a.controller, c.controller);
    assert_eq!(cma_generation(&one), Some(7));
    let ext = &a.provenance["extended"];
    assert_eq!(ext["search"].as_str(), Some("cma"));
    assert_eq!(ext["evaluations"].as_u64(), Some(112));
    assert!(!one.join("run.db").exists());

    // The base with a righting brain of the vector's layout, scoring what was recorded.
    let base = Artifact::load(std::path::Path::new(&robot_path())).unwrap();
    let right = a.controller.brains[RIGHT].clone();
    assert_eq!(
        a.controller,
        base.controller
            .clone()
            .with_righting(right.clone(), Righting::default())
    );
    let fitness = ext["fitness"].as_f64().unwrap();
    assert_eq!(righting_score(CMA_PARAMS, &base, &right), vec![fitness]);
    assert!(fitness > -1.0, "{fitness}");

    // Nothing left: the same robot. Another search's directory, or the protocol with it, refused.
    ok(&extend_args(p, &path(&one), "2"));
    assert_eq!(read(&one), a);
    let cppn = dir.join("cppn.yaml");
    std::fs::write(&cppn, PARAMS).unwrap();
    let e = fails(&extend_args(cppn.to_str().unwrap(), &path(&one), "1"));
    assert!(e.contains("holds a direct search, not a run database"), "{e}");
    let protocol = path(&dir.join("protocol"));
    let e = fails(&["run", "--params", p, "--out", &protocol]);
    assert!(e.contains("learn.search"), "{e}");
    let small = dir.join("small.yaml");
    std::fs::write(&small, CMA_PARAMS.replace("generations: 30", "generations: 1")).unwrap();
    let e = fails(&extend_args(
        small.to_str().unwrap(),
        &path(&dir.join("small")),
        "1",
    ));
    assert!(
        e.contains("draws 16 a generation") && e.contains("allows 10"),
        "{e}"
    );
}
