//! Bags written here read back here, and with two third-party readers (rosbags, and mcap with
//! mcap-ros2-support; .ci/run installs them) through tools/check_bag.py.

use bags::{BagInfo, BagWriter, read_messages};
use msgs::*;
use std::path::PathBuf;
use std::process::Command;

fn header(ns: u64, frame: &str) -> Header {
    Header {
        stamp: Time::from_nanos(ns),
        frame_id: frame.into(),
    }
}

#[test]
fn a_bag_of_every_wire_type_reads_back_here_and_in_rosbags_and_mcap() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bag_types");
    let _ = std::fs::remove_dir_all(&dir);
    let mut w = BagWriter::create(&dir).unwrap();
    let joints = w.add_topic("/joint_states", &JOINT_STATE).unwrap();
    let commands = w.add_topic("/joint_commands", &FLOAT64_MULTI_ARRAY).unwrap();
    let target = w.add_topic("/target", &TARGET_OBSERVATION).unwrap();
    let state = w.add_topic("/controller_state", &CONTROLLER_STATE).unwrap();
    let clock = w.add_topic("/clock", &CLOCK).unwrap();
    let pose = w.add_topic("/pose", &POSE_STAMPED).unwrap();
    let n = 500u64;
    for k in 0..n {
        let t = 1_000_000_000 + k * 16_666_667;
        let x = k as f64 * 0.01;
        w.write(
            joints,
            t,
            t,
            &JointState {
                header: header(t, ""),
                name: vec!["hinge_0".into(), "hinge_1".into()],
                position: vec![x.sin(), x.cos()],
                velocity: vec![0.0, 1.0],
                effort: vec![],
            },
        )
        .unwrap();
        w.write(
            commands,
            t,
            t,
            &Float64MultiArray {
                data: vec![x, -x],
                ..Default::default()
            },
        )
        .unwrap();
        w.write(
            target,
            t,
            t,
            &TargetObservation {
                header: header(t, "core"),
                visible: k % 3 != 0,
                angle: 0.1,
                distance: 5.0 - x,
                all_reached: false,
            },
        )
        .unwrap();
        w.write(
            state,
            t,
            t,
            &ControllerState {
                header: header(t, ""),
                state: if k < 100 { "rotate" } else { "follow" }.into(),
                targets_reached: 0,
                ignored_inputs: 0,
                commands: vec![x, -x],
            },
        )
        .unwrap();
        w.write(
            clock,
            t,
            t,
            &Clock {
                clock: Time::from_nanos(t),
            },
        )
        .unwrap();
        w.write(
            pose,
            t,
            t,
            &PoseStamped {
                header: header(t, "world"),
                pose: Pose::default(),
            },
        )
        .unwrap();
    }
    let info = w.finish().unwrap();
    assert_eq!(info.message_count, 6 * n);
    assert_eq!(BagInfo::read(&dir).unwrap(), info);
    assert_eq!(info.duration_ns(), (n - 1) * 16_666_667);

    // Here: every message decodes as its type.
    let all = read_messages(&dir).unwrap();
    assert_eq!(all.len() as u64, 6 * n);
    for m in &all {
        let ok = match m.ty.as_str() {
            "sensor_msgs/msg/JointState" => decode::<JointState>(&m.data).is_ok(),
            "std_msgs/msg/Float64MultiArray" => decode::<Float64MultiArray>(&m.data).is_ok(),
            "multibrain_msgs/msg/TargetObservation" => decode::<TargetObservation>(&m.data).is_ok(),
            "multibrain_msgs/msg/ControllerState" => decode::<ControllerState>(&m.data).is_ok(),
            "rosgraph_msgs/msg/Clock" => decode::<Clock>(&m.data).is_ok(),
            "geometry_msgs/msg/PoseStamped" => decode::<PoseStamped>(&m.data).is_ok(),
            other => panic!("unexpected type {other}"),
        };
        assert!(ok, "{} on {}", m.ty, m.topic);
    }

    // Third-party readers.
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tools/check_bag.py");
    let out = Command::new("python3").arg(script).arg(&dir).output().unwrap();
    assert!(
        out.status.success(),
        "{}\n{}\n(needs `pip install rosbags mcap mcap-ros2-support`)",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["rosbags"]["/controller_state"], n);
    assert_eq!(report["mcap_ros2"]["/joint_states"], n);
}

#[test]
fn an_existing_directory_is_never_overwritten() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bag_exists");
    std::fs::create_dir_all(&dir).unwrap();
    let e = BagWriter::create(&dir).err().unwrap().to_string();
    assert!(e.contains("already exists"), "{e}");
    let e = BagInfo::read(&dir.join("nothing")).unwrap_err().to_string();
    assert!(e.contains("metadata.yaml"), "{e}");
}
