//! Bags written here read back here, and with two third-party readers (rosbags, and mcap with
//! mcap-ros2-support; tools/test.sh installs them) through tools/check_bag.py.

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
        "{}\n{}\n(needs `pip install rosbags mcap mcap-ros2-support`, which tools/test.sh provisions)",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["rosbags"]["/controller_state"], n);
    assert_eq!(report["mcap_ros2"]["/joint_states"], n);
}

#[test]
fn reindex_refuses_a_bag_still_being_recorded_and_repairs_it_after() {
    // Issue 45, defect 5: a reindex during a recording kept what was written so far, and the
    // recorder's metadata then counted messages the file no longer had.
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bag_being_recorded");
    let _ = std::fs::remove_dir_all(&dir);
    let mut w = BagWriter::create(&dir).unwrap();
    let clock = w.add_topic("/clock", &CLOCK).unwrap();
    let tick = |k: u64| Clock {
        clock: Time::from_nanos(k * 1_000_000),
    };
    for k in 0..100 {
        w.write(clock, k, k, &tick(k)).unwrap();
    }
    let e = bags::reindex(&dir).unwrap_err().to_string();
    assert!(e.contains("is being recorded"), "{e}");
    for k in 100..200 {
        w.write(clock, k, k, &tick(k)).unwrap();
    }
    assert_eq!(w.finish().unwrap().message_count, 200);
    let again = bags::reindex(&dir).unwrap();
    assert_eq!(again.info.message_count, 200);
    assert!(again.damage.is_none());
    assert_eq!(read_messages(&dir).unwrap().len(), 200);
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

#[test]
fn a_bag_written_by_rosbags_reads_here() {
    // rosbags' own rosbag2 writer (a real third-party writer), through Python.
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bag_by_rosbags");
    let _ = std::fs::remove_dir_all(&dir);
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tools/write_bag_rosbags.py");
    let out = Command::new("python3").arg(script).arg(&dir).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let info = BagInfo::read(&dir).unwrap();
    assert_eq!(info.message_count, 100);
    let all = read_messages(&dir).unwrap();
    let xs: Vec<f64> = all
        .iter()
        .filter(|m| m.topic == "/x")
        .map(|m| decode::<Float64Msg>(&m.data).unwrap().data)
        .collect();
    assert_eq!(xs, (0..50).map(|i| i as f64 * 0.5).collect::<Vec<_>>());
    let js: Vec<JointState> = all
        .iter()
        .filter(|m| m.topic == "/joint_states")
        .map(|m| decode(&m.data).unwrap())
        .collect();
    assert_eq!(js.len(), 50);
    assert_eq!((js[49].header.stamp.sec, js[49].position[0]), (49, 49.0));
}

#[test]
fn broken_bags_are_clear_errors() {
    let base = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bag_broken");
    let _ = std::fs::remove_dir_all(&base);
    let good = base.join("good");
    let mut w = BagWriter::create(&good).unwrap();
    let t = w.add_topic("/x", &FLOAT64).unwrap();
    for k in 0..2000u64 {
        w.write(t, k, k, &Float64Msg { data: k as f64 }).unwrap();
    }
    w.finish().unwrap();
    let file = good.join("good_0.mcap");
    let bytes = std::fs::read(&file).unwrap();
    let variant = |name: &str, data: &[u8]| {
        let d = base.join(name);
        std::fs::create_dir_all(&d).unwrap();
        let meta = std::fs::read_to_string(good.join("metadata.yaml"))
            .unwrap()
            .replace("good_0.mcap", "x.mcap");
        std::fs::write(d.join("metadata.yaml"), meta).unwrap();
        std::fs::write(d.join("x.mcap"), data).unwrap();
        read_messages(&d).unwrap_err().to_string()
    };
    for (name, data) in [
        ("truncated", &bytes[..bytes.len() / 2]),
        ("empty", &[][..]),
        (
            "not_mcap",
            b"this is not an MCAP file at all, just text".as_slice(),
        ),
    ] {
        let e = variant(name, data);
        assert!(e.contains("x.mcap"), "{name}: {e}");
    }
    // A truncated file still gives what it holds before the cut (here the cut takes the
    // summary section, the one chunk survives), and says where it broke.
    let (some, e) = bags::read_readable(&base.join("truncated")).unwrap();
    assert!(some.len() <= 2000 && e.is_some(), "{} messages", some.len());
    for (k, m) in some.iter().enumerate() {
        assert_eq!(decode::<Float64Msg>(&m.data).unwrap().data, k as f64);
    }
    let e = read_messages(&base.join("missing")).unwrap_err().to_string();
    assert!(e.contains("metadata.yaml"), "{e}");
}

#[test]
fn a_damaged_chunk_costs_that_chunk_only_and_reindex_keeps_the_rest_and_a_backup() {
    // The recipe: 64 zero bytes at offset 30,000 of a copy of the sample bag (inside its first
    // chunk; the second chunk, 1,765 messages, is intact).
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let sample = root.join("samples/chase_10s");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bag_damaged");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["metadata.yaml", "chase_10s_0.mcap"] {
        std::fs::copy(sample.join(f), dir.join(f)).unwrap();
    }
    let file = dir.join("chase_10s_0.mcap");
    let mut bytes = std::fs::read(&file).unwrap();
    bytes[30_000..30_064].fill(0);
    std::fs::write(&file, &bytes).unwrap();

    let all = read_messages(&sample).unwrap();
    let (got, damage) = bags::read_readable(&dir).unwrap();
    let damage = damage.expect("the damage is reported").to_string();
    assert!(damage.contains("1 damaged byte range(s) skipped"), "{damage}");
    assert_eq!(got.len(), 1765, "every message of the intact chunk");
    assert_eq!(
        got,
        all[all.len() - 1765..],
        "the intact chunk's messages, as they were"
    );

    let bag = env!("CARGO_BIN_EXE_bag");
    let out = Command::new(bag).arg("reindex").arg(&dir).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(BagInfo::read(&dir).unwrap().message_count, 1765);
    assert_eq!(read_messages(&dir).unwrap(), got, "the repaired bag reads whole");
    assert_eq!(
        std::fs::read(dir.join("chase_10s_0.mcap.bak")).unwrap(),
        bytes,
        "the damaged original is kept"
    );
    assert!(dir.join("metadata.yaml.bak").is_file());
    // A third-party reader agrees.
    let script = root.join("../tools/check_bag.py");
    let out = Command::new("python3").arg(script).arg(&dir).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["rosbags"]["/controller_state"], 294);

    // Nothing readable at all: refused, the file left exactly as it was.
    let junk = dir.join("junk");
    std::fs::create_dir_all(&junk).unwrap();
    let noise: Vec<u8> = (0..5000u32)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
        .collect();
    std::fs::write(junk.join("x.mcap"), &noise).unwrap();
    let out = Command::new(bag).arg("reindex").arg(&junk).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("left as it is"), "{err}");
    assert_eq!(std::fs::read(junk.join("x.mcap")).unwrap(), noise);
    assert_eq!(
        std::fs::read_dir(&junk).unwrap().count(),
        1,
        "nothing written beside it"
    );
}

#[test]
fn bag_info_into_a_closed_pipe_ends_quietly() {
    use std::os::unix::process::ExitStatusExt;
    let sample = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("samples/chase_10s");
    // A pipe whose reader is gone before the child starts: `| head -1` that has already ended.
    let (reader, closed) = std::io::pipe().unwrap();
    drop(reader);
    let child = Command::new(env!("CARGO_BIN_EXE_bag"))
        .arg("info")
        .arg(&sample)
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
fn bag_info_onto_a_full_disk_is_a_clear_error() {
    let sample = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("samples/chase_10s");
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_bag"))
        .arg("info")
        .arg(&sample)
        .stdout(full)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        err.contains("cannot write to standard output: No space left on device"),
        "{err}"
    );
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn a_bag_error_keeps_the_error_behind_it() {
    use std::error::Error;
    let e = bags::BagInfo::read(std::path::Path::new("/nonexistent-multibrain-bag")).unwrap_err();
    let io = e
        .source()
        .and_then(|s| s.downcast_ref::<std::io::Error>())
        .expect("the file system's error as the source");
    assert_eq!(io.kind(), std::io::ErrorKind::NotFound);
    assert!(
        e.to_string()
            .starts_with("bag /nonexistent-multibrain-bag/metadata.yaml: "),
        "{e}"
    );
}
