//! `trainer extend`: a righting brain learned on a committed robot's body, deterministic
//! whatever the threads and after a kill, and the robot it writes.

mod common;

use common::{fails, last_generation, ok, root, scratch, wait_for};
use robot::artifact::Artifact;
use robot::controller::{RIGHT, Righting};
use std::process::{Command, Stdio};
use std::time::Duration;
use trainer::evaluate::evaluate;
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

#[test]
fn extend_learns_a_righting_brain_the_same_whatever_the_threads_and_after_a_kill() {
    let dir = scratch("extend");
    let params = dir.join("params.yaml");
    std::fs::write(&params, PARAMS).unwrap();
    let p = params.to_str().unwrap();
    let (one, two, killed) = (dir.join("one"), dir.join("two"), dir.join("killed"));
    let path = |d: &std::path::Path| d.display().to_string();
    ok(&extend_args(p, &path(&one), "1"));
    ok(&extend_args(p, &path(&two), "2"));
    // Killed after its fifth generation, then continued.
    let mut child = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args(extend_args(p, &path(&killed), "1"))
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    wait_for(Duration::from_secs(120), "generation 5", || {
        last_generation(&killed, "extend/right").is_some_and(|g| g >= 5)
    });
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!killed.join("robot.yaml").exists(), "killed before the end");
    assert!(last_generation(&killed, "extend/right").unwrap() < 30);
    ok(&extend_args(p, &path(&killed), "2"));
    let read = |d: &std::path::Path| Artifact::load(&d.join("robot.yaml")).unwrap();
    let (a, b, c) = (read(&one), read(&two), read(&killed));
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
    let mut ev = ExperimentParams::from_yaml(PARAMS).unwrap().evaluation;
    ev.physics = base.physics.clone();
    let again = evaluate(&base.body, right.weights.clone(), Some(Task::Right), &ev, None);
    let fitness = a.provenance["extended"]["fitness"].as_f64().unwrap();
    assert_eq!(again.objectives, vec![fitness]);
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
    assert!(e.contains("`trainer extend` adds `right`"), "{e}");
    let e = fails(&[
        "extend",
        &robot_path(),
        "--task",
        "jump",
        "--out",
        &path(&dir.join("f")),
    ]);
    assert!(e.contains("unknown task `jump`"), "{e}");
}
