//! The quick preset really finds a robot whose phase-2 brains do their tasks, with the main
//! job's pick (the balanced body on the front of the population's non-snakes): the robot of
//! seed 1 is the committed `params/robots/quick/chase_alone/seed-01.yaml` (the sweep's, which
//! reaches the target in 30 of 30 trials), its rotate brain turns it at least one full turn
//! (net) in 50 s and its follow brain alone brings it at least 0.5 m closer along the line to
//! a target 5 m away. About 10 minutes on 2 cores, so not in the default test run:
//!
//! ```sh
//! cargo test --release -p trainer --test quick_preset -- --ignored --nocapture
//! ```

use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

fn trainer(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "trainer {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
#[ignore = "about 10 minutes on 2 cores; run with --ignored"]
fn quick_preset_finds_a_robot_that_turns_and_walks() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("quick");
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.display().to_string();
    let params = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../params/quick.yaml");
    let t0 = Instant::now();
    trainer(&[
        "run",
        "--params",
        &params.display().to_string(),
        "--out",
        &d,
        "--quiet",
    ]);
    let phase1 = t0.elapsed().as_secs_f64();
    println!("{}", trainer(&["front", &d]));
    trainer(&["learn", &d, "--pick", "non-snake", "--quiet"]);
    let total = t0.elapsed().as_secs_f64();
    let artifact = dir.join("robot.yaml").display().to_string();
    trainer(&["export", &d, "--out", &artifact, "--quiet"]);
    println!("{}", trainer(&["check", &artifact]));
    let check: serde_json::Value = serde_json::from_str(&trainer(&["check", &artifact, "--json"])).unwrap();
    println!("phase 1 {phase1:.0} s, phase 1 + 2 {total:.0} s");
    let (turn, towards) = (
        check["rotate_net"].as_f64().unwrap(),
        check["follow_e1"].as_f64().unwrap(),
    );
    assert!(
        turn >= std::f64::consts::TAU,
        "the rotate brain turns only {turn:.2} rad"
    );
    assert!(
        towards >= 0.5,
        "the follow brain covers only {towards:.2} m towards the target"
    );
    assert!(check["valid"].as_bool().unwrap());
    let body = |p: &std::path::Path| {
        let text = std::fs::read_to_string(p).unwrap();
        let kept: Vec<&str> = text
            .lines()
            .filter(|l| !l.trim_start().starts_with("run: "))
            .collect();
        kept.join("\n")
    };
    let committed =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../params/robots/quick/chase_alone/seed-01.yaml");
    assert_eq!(body(&dir.join("robot.yaml")), body(&committed));
}
