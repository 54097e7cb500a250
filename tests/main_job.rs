//! The main job end to end on the smoke preset (seconds): the protocol (phase 1, the pick,
//! phase 2, the artifact, the one- and two-target chases), search and chase through two ROS 2
//! node processes on loopback (a free domain), the bags, plots, report and summary; then the same command again resumes the
//! finished run and gives the same artifact.

use std::path::PathBuf;
use std::process::Command;

fn job(out: &PathBuf) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_multibrain"))
        .args([
            "--params",
            concat!(env!("CARGO_MANIFEST_DIR"), "/params/smoke.yaml"),
        ])
        .arg("--out")
        .arg(out)
        .args([
            "--trials",
            "3",
            "--seconds",
            "20",
            "--seconds-two",
            "30",
            "--quiet",
        ])
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("ROS_LOCALHOST_ONLY", "1")
        .env("RUST_LOG", "off")
        .output()
        .unwrap()
}

#[test]
fn the_main_job_leaves_artifact_bags_plots_and_summary() {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("main_job");
    let _ = std::fs::remove_dir_all(&out);
    let r = job(&out);
    let log = format!(
        "{}\n{}",
        String::from_utf8_lossy(&r.stdout),
        String::from_utf8_lossy(&r.stderr)
    );
    assert!(r.status.success(), "{log}");
    for step in ["1/3", "2/3", "3/3"] {
        assert!(log.contains(&format!("== {step}")), "step {step} missing:\n{log}");
    }
    // The artifact loads and is the picked body with both brains.
    let a = robot::artifact::Artifact::load(&out.join("robot.yaml")).unwrap();
    assert_eq!(
        a.controller.brains.keys().map(String::as_str).collect::<Vec<_>>(),
        ["follow", "rotate"]
    );
    // The ROS run: 20 s at 60 Hz in lockstep, every step in the bag (8 messages a step on 11
    // topics, `imu` among them; once: the URDF, /tf_static and the markers, as no target is
    // reached in 20 s), and the bag reads with rosbags and mcap-ros2-support.
    let bag = out.join("bag");
    let info = bags::BagInfo::read(&bag).unwrap();
    assert_eq!(info.topics_with_message_count.len(), 11);
    assert_eq!(info.message_count, 8 * 1200 + 3, "{log}");
    assert!(
        bags::BagInfo::read(&out.join("controller_bag"))
            .unwrap()
            .message_count
            >= 3 * 1200
    );
    let check = Command::new("python3")
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/tools/check_bag.py"))
        .arg(&bag)
        .output()
        .unwrap();
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stdout)
    );
    // The protocol's two chases (as a sweep's seed has them), plots, report and summary.
    for name in ["chase_one.json", "chase_two.json"] {
        let chase: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join(name)).unwrap()).unwrap();
        assert_eq!(chase["trials"].as_array().unwrap().len(), 3, "{name}");
    }
    let chase_md = std::fs::read_to_string(out.join("report/chase.md")).unwrap();
    assert!(
        chase_md.contains("One target at (0, 5) m") && chase_md.contains("Two targets"),
        "{chase_md}"
    );
    for f in [
        "chase/one/trajectories.svg",
        "chase/one/mae.svg",
        "chase/two/length.svg",
        "report/evolve_rotation.svg",
    ] {
        let text = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(text.contains("<svg") && text.len() > 1000, "{f}");
    }
    let summary = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(
        summary.contains("Search and chase through ROS 2") && summary.contains("of 3"),
        "{summary}"
    );

    // Again: the finished run is resumed, not redone, and gives the same robot.
    let first = std::fs::read_to_string(out.join("robot.yaml")).unwrap();
    let r = job(&out);
    let log = String::from_utf8_lossy(&r.stdout);
    assert!(r.status.success() && log.contains("resuming"), "{log}");
    assert_eq!(std::fs::read_to_string(out.join("robot.yaml")).unwrap(), first);

    // Other parameters, a bad domain or bad trials for that directory: refused at once.
    let refused = |args: &[&str], want: &str| {
        let r = Command::new(env!("CARGO_BIN_EXE_multibrain"))
            .arg("--out")
            .arg(&out)
            .args(args)
            .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success() && err.contains(want), "{args:?}: {err}");
        assert!(
            !String::from_utf8_lossy(&r.stdout).contains("== 1/3"),
            "{args:?} started work"
        );
    };
    let quick = concat!(env!("CARGO_MANIFEST_DIR"), "/params/quick.yaml");
    refused(&["--params", quick], "holds a run of other parameters");
    refused(&["--domain", "300"], "300 is not a domain id in 0..=232");
    refused(&["--trials", "0"], "--trials must be 1 to 100,000");
    assert_eq!(std::fs::read_to_string(out.join("robot.yaml")).unwrap(), first);
}
