//! The two nodes as processes talking only over DDS on loopback (each test on its own domain):
//! lockstep runs equal the in-process `simulate` bit for bit; parameters, remaps and bad
//! input. Every process is started here, bounded in time, and ended by PID.

use controller_node::dds;
use msgs::{ControllerState, Float64MultiArray, Header, TargetObservation, Time};
use robot::prelude::*;
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn artifact_path() -> String {
    root().join("params/robots/quick.yaml").display().to_string()
}

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A DDS domain of this test's own, free of every other multibrain run on the machine.
fn free_domain() -> dds::DomainLease {
    dds::DomainLease::acquire(None).unwrap()
}

/// A node process on loopback in `domain`.
fn node(bin: &str, domain: u16, args: &[&str]) -> Child {
    Command::new(bin)
        .args(args)
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("ROS_LOCALHOST_ONLY", "1")
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env("RUST_LOG", "off")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// `controller_node` on loopback in `domain` with the quick artifact and `params` (each
/// `NAME:=VALUE`).
fn controller(domain: u16, params: &[&str]) -> Child {
    let artifact = format!("artifact:={}", artifact_path());
    let mut args = vec!["--ros-args", "-p", &artifact];
    for p in params {
        args.extend(["-p", p]);
    }
    node(env!("CARGO_BIN_EXE_controller_node"), domain, &args)
}

/// The test's own DDS node `name` on loopback in `domain`, with its context (bind them in
/// this order, so that the node is dropped first).
fn peer(domain: u16, name: &str) -> (ros2_client::Context, ros2_client::Node) {
    let ctx = dds::context_in(domain).unwrap();
    let args = controller_node::ros_args::RosArgs::parse(name, &[]).unwrap();
    let n = dds::node(&ctx, &args).unwrap();
    (ctx, n)
}

/// Waits at most `limit` for `child`; kills it (by PID, via the handle) if it overstays.
fn finish(mut child: Child, limit: Duration) -> (bool, String) {
    let t0 = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let out = child.wait_with_output().unwrap();
            return (
                status.success(),
                String::from_utf8_lossy(&out.stderr).into_owned(),
            );
        }
        if t0.elapsed() > limit {
            child.kill().unwrap();
            let out = child.wait_with_output().unwrap();
            panic!(
                "process overstayed {limit:?}:\n{}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn interrupt(child: &Child) {
    signal(child.id(), "-INT"); // the child we started, by its PID
}

/// Runs both nodes in lockstep on `scenario` for `seconds`, the sim recording a bag into
/// `<scratch>/<name>/bag` and the controller into `<scratch>/<name>/controller_bag`; the sim's
/// recorded run.
fn lockstep_run(domain: u16, a: &str, scenario: &str, seconds: f64, name: &str, sim_args: &[&str]) -> Value {
    let dir = scratch(name);
    let traj = dir.join("run.json").display().to_string();
    let bag = dir.join("bag").display().to_string();
    let ctl_bag = dir.join("controller_bag").display().to_string();
    let d = seconds.to_string();
    let ctl = node(
        env!("CARGO_BIN_EXE_controller_node"),
        domain,
        &[
            "--ros-args",
            "-p",
            &format!("artifact:={a}"),
            "-p",
            "lockstep:=true",
            "-p",
            &format!("record:={ctl_bag}"),
        ],
    );
    let sim = node(
        env!("CARGO_BIN_EXE_sim_robot"),
        domain,
        &[
            "--ros-args",
            "-p",
            &format!("artifact:={a}"),
            "-p",
            &format!("scenario:={scenario}"),
            "-p",
            &format!("duration:={d}"),
            "-p",
            &format!("trajectory_out:={traj}"),
            "-p",
            &format!("record:={bag}"),
        ]
        .into_iter()
        .chain(sim_args.iter().copied())
        .collect::<Vec<_>>(),
    );
    let (ok, log) = finish(sim, Duration::from_secs(120));
    assert!(ok, "sim_robot failed:\n{log}");
    interrupt(&ctl);
    let (ok, log) = finish(ctl, Duration::from_secs(10));
    assert!(ok, "controller_node did not stop cleanly on SIGINT:\n{log}");
    assert!(log.contains("hinges set to neutral"), "{log}");
    serde_json::from_str(&std::fs::read_to_string(&traj).unwrap()).unwrap()
}

/// The physics the test artifact was trained with (and the node simulates it with).
fn artifact_physics() -> PhysicsConfig {
    Artifact::load(std::path::Path::new(&artifact_path()))
        .unwrap()
        .physics
}

fn compare_with_simulate(run: &Value, a: &str, scenario: &Scenario, seconds: f64, physics: &PhysicsConfig) {
    let a = Artifact::load(std::path::Path::new(a)).unwrap();
    let traj = simulate(&a.body, &a.controller, scenario, seconds, physics).unwrap();
    assert_eq!(traj.steps_per_control, physics.steps_per_control);
    assert!(traj.is_valid() && run["invalid"].is_null());
    let samples = run["samples"].as_array().unwrap();
    assert!(samples.len() > 100);
    for (i, s) in samples.iter().enumerate() {
        let t = &traj.samples[i];
        let pos: Vec<f64> = s["position"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert_eq!(pos, t.position, "position at step {i}");
        assert_eq!(
            s["yaw"].as_f64().unwrap().to_bits(),
            t.yaw.to_bits(),
            "yaw at step {i}"
        );
        assert_eq!(
            s["time"].as_f64().unwrap().to_bits(),
            t.time.to_bits(),
            "time at step {i}"
        );
        if i > 0 {
            assert_eq!(
                s["state"].as_str().unwrap(),
                traj.states[t.state as usize],
                "state at step {i}"
            );
        }
    }
    let reached: Vec<f64> = run["reached"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(reached, traj.reached[..reached.len()]);
}

#[test]
fn both_paper_scenarios_run_to_stop_over_dds_and_equal_simulate_bit_for_bit() {
    // The quick-preset robot (params/robots/quick.yaml) is slow but gets there: the target at
    // (0, 5) m in about 168 s, (0, 3) then (3, 0) m in about 245 s of simulated time.
    for (name, scenario) in [("one", Scenario::one_target()), ("two", Scenario::two_targets())] {
        let lease = free_domain();
        let run = lockstep_run(
            lease.domain(),
            &artifact_path(),
            name,
            400.0,
            &format!("paper_{name}"),
            &[],
        );
        let samples = run["samples"].as_array().unwrap();
        let last = samples.last().unwrap();
        assert_eq!(last["state"], "stop", "{name}: ended in {}", last["state"]);
        assert_eq!(run["reached"].as_array().unwrap().len(), scenario.targets.len());
        let states: std::collections::BTreeSet<&str> =
            samples.iter().map(|s| s["state"].as_str().unwrap()).collect();
        assert!(
            states.contains("rotate") && states.contains("follow"),
            "{name}: {states:?}"
        );
        let until = last["time"].as_f64().unwrap() + 0.5;
        compare_with_simulate(&run, &artifact_path(), &scenario, until, &artifact_physics());
        // The run's bag: every step's messages, readable by rosbags and mcap-ros2-support, and
        // its poses are the trajectory's.
        let bag = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("paper_{name}/bag"));
        let info = bags::BagInfo::read(&bag).unwrap();
        let messages = bags::read_messages(&bag).unwrap();
        // Per step: clock, joints, pose, tf, imu, target, state, commands; once: the URDF and
        // /tf_static; the markers at the start and whenever the current target changed.
        let markers = messages.iter().filter(|m| m.topic == "/target_markers").count();
        assert!(
            (1..=scenario.targets.len() + 1).contains(&markers),
            "{markers} marker messages"
        );
        assert_eq!(info.message_count as usize, 8 * (samples.len() - 1) + 2 + markers);
        let poses: Vec<msgs::PoseStamped> = messages
            .iter()
            .filter(|m| m.topic == "/pose")
            .map(|m| msgs::decode(&m.data).unwrap())
            .collect();
        for (p, s) in poses.iter().zip(samples) {
            assert_eq!(p.pose.position.x, s["position"][0].as_f64().unwrap());
        }
        let out = Command::new("python3")
            .arg(root().join("tools/check_bag.py"))
            .arg(&bag)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stdout));
        // The controller's own bag: the states it sent are those the simulator recorded
        // receiving, stamp for stamp (the simulator may have got a repeat; the first counts).
        let states = |dir: &str| {
            let mut v: Vec<(u64, Vec<f64>)> = bags::read_messages(
                &PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("paper_{name}/{dir}")),
            )
            .unwrap()
            .iter()
            .filter(|m| m.topic == "/controller_state")
            .map(|m| {
                let s: msgs::ControllerState = msgs::decode(&m.data).unwrap();
                (s.header.stamp.nanos(), s.commands)
            })
            .collect();
            v.dedup_by_key(|x| x.0);
            v
        };
        let (sent, received) = (states("controller_bag"), states("bag"));
        assert!(sent.len() >= received.len() && !received.is_empty());
        assert_eq!(sent[..received.len()], received[..], "{name}");
        eprintln!(
            "{name}: reached at {:?} s, {} steps identical to simulate",
            run["reached"],
            samples.len()
        );
    }
}

#[test]
fn a_robot_on_its_back_switches_to_its_righting_brain_over_dds_as_in_simulate() {
    // Paper seed 2's robot with its righting brain (`trainer extend ... --generations 40`,
    // docs/RESULTS.md, "Three brains": upright in 30 of 30 poses, at 2.0 s). Laid on its back
    // (pose 0, one of the three its righting brain was learned on),
    // its tree goes from rotate to right at once, reading the tilt from `imu`, and back to
    // rotate once upright for 1 s; in lockstep the node waits for each step's orientation, so
    // the run equals `simulate` bit for bit.
    let robot = root()
        .join("params/robots/paper/chase_alone_w3_right/seed-02.yaml")
        .display()
        .to_string();
    let dir = scratch("on_its_back");
    let scenario = Scenario {
        targets: vec![[0.0, 5.0]],
        ..Scenario::on_its_back(0)
    };
    let file = dir.join("scenario.yaml");
    std::fs::write(&file, serde_yaml::to_string(&scenario).unwrap()).unwrap();
    // The physics step the in-process run needed, given to the simulator as the main job does.
    let a = Artifact::load(std::path::Path::new(&robot)).unwrap();
    let steps = simulate(&a.body, &a.controller, &scenario, 20.0, &a.physics)
        .unwrap()
        .steps_per_control;
    let lease = free_domain();
    let run = lockstep_run(
        lease.domain(),
        &robot,
        file.to_str().unwrap(),
        20.0,
        "on_its_back_run",
        &["-p", &format!("physics_substeps:={steps}")],
    );
    let physics = PhysicsConfig {
        steps_per_control: steps,
        ..a.physics.clone()
    };
    compare_with_simulate(&run, &robot, &scenario, 20.0, &physics);
    let states: Vec<&str> = run["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["state"].as_str().unwrap())
        .collect();
    let first = |state: &str| states.iter().position(|s| *s == state);
    let (right, back) = (
        first("right").unwrap(),
        states.iter().rposition(|s| *s == "right").unwrap(),
    );
    assert!(right <= 2, "righting from step {right}");
    assert!(states[back + 1..].contains(&"rotate"), "never back to the search");
}

#[test]
fn a_finer_physics_step_gives_simulates_finer_run() {
    // What the main job does when `simulate` needed a finer step than the default: the node
    // runs at that step and equals `simulate` at it, bit for bit.
    let lease = free_domain();
    let run = lockstep_run(
        lease.domain(),
        &artifact_path(),
        "one",
        20.0,
        "substeps",
        &["-p", "physics_substeps:=8"],
    );
    let physics = PhysicsConfig {
        steps_per_control: 8,
        ..artifact_physics()
    };
    compare_with_simulate(&run, &artifact_path(), &Scenario::one_target(), 20.0, &physics);
    let (ok, log) = finish(
        node(
            env!("CARGO_BIN_EXE_sim_robot"),
            lease.domain(),
            &[
                "--ros-args",
                "-p",
                &format!("artifact:={}", artifact_path()),
                "-p",
                "physics_substeps:=0",
            ],
        ),
        Duration::from_secs(20),
    );
    assert!(
        !ok && log.contains("parameter `physics_substeps`: 0 is outside 1 to 64"),
        "{log}"
    );
}

/// Publishes observations and listens to the controller, in this process, on `domain`.
struct Peer {
    _ctx: ros2_client::Context,
    target: ros2_client::Publisher<TargetObservation>,
    commands: ros2_client::Subscription<Float64MultiArray>,
    state: ros2_client::Subscription<ControllerState>,
}

#[test]
fn parameters_remaps_and_bad_input() {
    let lease = free_domain();
    // --help prints the declared parameters and exits 0, for both nodes.
    for bin in [
        env!("CARGO_BIN_EXE_controller_node"),
        env!("CARGO_BIN_EXE_sim_robot"),
    ] {
        let out = Command::new(bin).arg("--help").output().unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success() && text.contains("parameters:\n  artifact "),
            "{bin}: {text}"
        );
    }
    // Bad artifact and unknown parameter: clear errors, exit status 1.
    let dir = scratch("params");
    let bad = dir.join("bad.yaml");
    std::fs::write(&bad, "body: { core: { left: { type: wing } } }\n").unwrap();
    let (ok, log) = finish(
        node(
            env!("CARGO_BIN_EXE_controller_node"),
            lease.domain(),
            &["--ros-args", "-p", &format!("artifact:={}", bad.display())],
        ),
        Duration::from_secs(20),
    );
    assert!(
        !ok && log.contains("robot artifact") && log.contains("wing"),
        "{log}"
    );
    let file = dir.join("params.yaml");
    std::fs::write(
        &file,
        format!(
            "controller_node:\n  ros__parameters:\n    artifact: {}\n    control_rat: 30.0\n",
            artifact_path()
        ),
    )
    .unwrap();
    let (ok, log) = finish(
        node(
            env!("CARGO_BIN_EXE_controller_node"),
            lease.domain(),
            &["--ros-args", "--params-file", &file.display().to_string()],
        ),
        Duration::from_secs(20),
    );
    assert!(
        !ok && log.contains("`control_rat`") && log.contains("no such parameter"),
        "{log}"
    );
    // The tree's thresholds are parameters too, with their ranges; a name the tree lacks is not.
    for (arg, says) in [
        (
            "decision_tree.rotate_to_follow.angle_above:=0.5",
            "no such parameter",
        ),
        (
            "decision_tree.rotate_to_follow.angle_below:=4.0",
            "outside 0 to 3.14159",
        ),
    ] {
        let a = format!("artifact:={}", artifact_path());
        let ctl = node(
            env!("CARGO_BIN_EXE_controller_node"),
            lease.domain(),
            &["--ros-args", "-p", &a, "-p", arg],
        );
        let (ok, log) = finish(ctl, Duration::from_secs(20));
        let name = arg.split(":=").next().unwrap();
        assert!(!ok && log.contains(name) && log.contains(says), "{log}");
    }
    // An unwritable trajectory_out fails before the run starts, not after it.
    let (ok, log) = finish(
        node(
            env!("CARGO_BIN_EXE_sim_robot"),
            lease.domain(),
            &[
                "--ros-args",
                "-p",
                &format!("artifact:={}", artifact_path()),
                "-p",
                "trajectory_out:=/nonexistent-multibrain-dir/run.json",
            ],
        ),
        Duration::from_secs(20),
    );
    assert!(
        !ok && log.contains("trajectory_out /nonexistent-multibrain-dir/run.json")
            && !log.contains("hinges,"),
        "{log}"
    );

    // A params file, a -p override and a remap of the commands topic.
    std::fs::write(
        &file,
        format!(
            "controller_node:\n  ros__parameters:\n    artifact: {}\n    control_rate: 30.0\n    observation_timeout: 0.3\n",
            artifact_path()
        ),
    )
    .unwrap();
    // SAFETY of the network: this process's DDS is on loopback too.
    // (set_var is unsafe in edition 2024 and the crate forbids unsafe; dds::context reads the
    // range from the environment, which the test harness is run with; see .ci/run.)
    assert!(
        dds::loopback_only(),
        "run the tests with ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST (see .ci/run)"
    );
    let ctl = node(
        env!("CARGO_BIN_EXE_controller_node"),
        lease.domain(),
        &[
            "--ros-args",
            "--params-file",
            &file.display().to_string(),
            "-p",
            "control_rate:=50.0",
            "-r",
            "joint_commands:=/forward_position_controller/commands",
        ],
    );
    let (ctx, mut n) = peer(lease.domain(), "peer");
    let qos = dds::reliable(10);
    // Samples under the observation's type name that do not decode as one (1 byte of body).
    let garbage = dds::raw_writer(
        &ctx,
        "/target",
        msgs::TARGET_OBSERVATION.name,
        dds::EndpointQos::DEFAULT,
    )
    .unwrap();
    let peer = Peer {
        target: dds::publisher(&mut n, "/target", &qos).unwrap(),
        commands: dds::subscription(&mut n, "/forward_position_controller/commands", &qos).unwrap(),
        state: dds::subscription(&mut n, "/controller_state", &qos).unwrap(),
        _ctx: ctx,
    };
    let obs = |angle: f64| TargetObservation {
        header: Header {
            stamp: Time::default(),
            frame_id: "core".into(),
        },
        visible: true,
        angle,
        distance: 4.0,
        all_reached: false,
    };
    let t0 = Instant::now();
    let (mut commands, mut states, mut follow_seen, mut ignored) = (0usize, Vec::new(), false, 0u64);
    while t0.elapsed() < Duration::from_secs(20) && !(follow_seen && ignored >= 3 && commands > 50) {
        // Garbage, then a target straight ahead (which switches rotate -> follow); repeated,
        // since the first messages go out before discovery has matched the readers.
        let _ = peer.target.publish(obs(f64::NAN));
        let _ = garbage.write(dds::RawCdr(vec![0, 1, 0, 0, 7]), None);
        let _ = peer.target.publish(obs(0.05));
        std::thread::sleep(Duration::from_millis(30));
        while let Ok(Some((c, _))) = peer.commands.take() {
            assert_eq!(c.data.len(), 9);
            assert!(
                c.data
                    .iter()
                    .all(|v| v.abs() <= std::f64::consts::FRAC_PI_3 + 1e-12)
            );
            commands += 1;
        }
        while let Ok(Some((s, _))) = peer.state.take() {
            follow_seen |= s.state == "follow";
            ignored = ignored.max(s.ignored_inputs);
            states.push(s.state);
        }
    }
    interrupt(&ctl);
    let (ok, log) = finish(ctl, Duration::from_secs(10));
    assert!(ok, "{log}");
    assert!(
        commands > 50,
        "only {commands} commands on the remapped topic:\n{log}"
    );
    assert!(
        follow_seen,
        "a target straight ahead should switch to follow: {states:?}"
    );
    assert!(ignored >= 3, "NaN observations are counted: {ignored}");
    // The stop line breaks the count down: NaN observations, and the samples that did not decode
    // (which used to be dropped uncounted, and to end the node's reading until its next wake-up).
    let counts = log
        .split("observations ignored (")
        .nth(1)
        .and_then(|r| r.split(')').next())
        .unwrap_or_else(|| panic!("no count in the stop line:\n{log}"));
    let n = |what: &str| -> u64 {
        let part = counts.split(", ").find(|p| p.ends_with(what)).unwrap();
        part.split(' ').next().unwrap().parse().unwrap()
    };
    assert!(n("invalid") >= 3 && n("undecodable") >= 1, "{counts}");
    assert!(log.contains("at 50 Hz"), "-p beats the params file:\n{log}");
}

/// Runs `peer` against the running controller `ctl`, then stops `ctl`: the peer's JSON
/// report, once both ended well (`who` names the peer in a failure).
fn peer_report(mut peer: Command, ctl: Child, who: &str) -> Value {
    let out = peer.output().expect("the peer runs");
    interrupt(&ctl);
    let (ok, log) = finish(ctl, Duration::from_secs(10));
    let report = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{who} did not get what it expected: {report}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(ok, "{log}");
    serde_json::from_str(report.trim()).unwrap()
}

#[test]
fn a_cyclone_dds_peer_receives_commands_and_switches_the_state() {
    let lease = free_domain();
    // Python cyclonedds (PyPI; tools/test.sh installs it) on loopback, in tools/cyclone_interop.py.
    let ctl = controller(lease.domain(), &["duration:=30.0"]);
    let mut peer = Command::new("python3");
    peer.arg(root().join("tools/cyclone_interop.py"))
        .args([&lease.domain().to_string(), "9", "20"]);
    let r = peer_report(
        peer,
        ctl,
        "the Cyclone peer (needs `pip install cyclonedds==11.0.1`, which tools/test.sh provisions)",
    );
    assert!(r["commands"].as_u64().unwrap() >= 30);
    assert!(r["states"].as_array().unwrap().iter().any(|s| s == "follow"));
}

#[test]
fn a_fast_dds_peer_receives_commands_switches_the_state_and_lists_parameters() {
    // ROS 2's default DDS: a C++ peer on Debian's libfastrtps-dev 2.9 (tools/test.sh installs it),
    // built here from tools/fastdds_peer.cpp. Without RMW_IMPLEMENTATION the node serves its
    // parameters with rmw_fastrtps's request/reply mapping, which the peer's list_parameters
    // call needs: the reply must come back on the request's sample identity.
    let peer = scratch("fastdds_peer").join("fastdds_peer");
    let build = Command::new("g++")
        .args(["-std=c++17", "-O1"])
        .arg(root().join("tools/fastdds_peer.cpp"))
        .args(["-lfastrtps", "-lfastcdr", "-o"])
        .arg(&peer)
        .output()
        .expect("g++ runs");
    assert!(
        build.status.success(),
        "the Fast DDS peer did not build (needs `apt-get install libfastrtps-dev g++`, which tools/test.sh provisions):\n{}",
        String::from_utf8_lossy(&build.stderr)
    );
    let lease = free_domain();
    let ctl = controller(lease.domain(), &["duration:=60.0"]);
    // The peer joins a running node, as a ROS 2 tool would: where both
    // started at once (3 of about 35 tries, with other DDS tests running) the peer matched the
    // node's writers but got no sample in 10-40 s.
    std::thread::sleep(Duration::from_secs(1));
    let mut peer = Command::new(&peer);
    peer.args([&lease.domain().to_string(), "9", "40", "controller_node"]);
    let r = peer_report(peer, ctl, "the Fast DDS peer");
    assert!(r["commands"].as_u64().unwrap() >= 30);
    assert_eq!(r["sizes"], serde_json::json!([9]));
    assert!(r["states"].as_array().unwrap().iter().any(|s| s == "follow"));
    assert_eq!(r["parameters"], serde_json::json!(controller_parameters()));
}

/// The controller's parameters with the quick robot: `PARAMS`, then its decision tree's four
/// thresholds (Fig. 3 with hysteresis).
fn controller_parameters() -> Vec<String> {
    let tree = [
        "rotate_to_follow.angle_below",
        "follow_to_stop.distance_below",
        "follow_to_rotate.angle_above",
        "follow_to_rotate.lost_for",
    ];
    let params = controller_node::controller::PARAMS
        .iter()
        .map(|p| p.name.to_string());
    params.chain(tree.map(|t| format!("decision_tree.{t}"))).collect()
}

#[test]
fn a_cyclone_dds_peer_sees_the_robot_its_frames_markers_and_logs() {
    // What RViz, Foxglove and `ros2 topic echo /rosout` would read, read by Cyclone DDS
    // (tools/cyclone_tools.py), which joins after both nodes started: the latched topics and
    // /rosout's start-up lines must still reach it.
    let lease = free_domain();
    let a = format!("artifact:={}", artifact_path());
    let real_time = ["-p", "lockstep:=false"];
    let sim_args = ["--ros-args", "-p", &a, "-p", "duration:=8.0"];
    let sim = node(
        env!("CARGO_BIN_EXE_sim_robot"),
        lease.domain(),
        &[&sim_args[..], &real_time].concat(),
    );
    // The controller logs at warn and above only.
    let ctl_args = ["--ros-args", "-p", &a, "--log-level", "controller_node:=warn"];
    let ctl = node(
        env!("CARGO_BIN_EXE_controller_node"),
        lease.domain(),
        &[&ctl_args[..], &real_time].concat(),
    );
    std::thread::sleep(Duration::from_millis(500));
    let urdf = scratch("cyclone_tools").join("received.urdf");
    let out = Command::new("python3")
        .arg(root().join("tools/cyclone_tools.py"))
        .args([&lease.domain().to_string(), "5", &urdf.display().to_string()])
        .output()
        .expect("python3 runs");
    interrupt(&ctl);
    interrupt(&sim);
    let (ok, ctl_log) = finish(ctl, Duration::from_secs(10));
    assert!(ok, "{ctl_log}");
    let (ok, sim_log) = finish(sim, Duration::from_secs(10));
    assert!(ok, "{sim_log}");
    let report = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the Cyclone peer missed a topic: {report}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: Value = serde_json::from_str(report.trim()).unwrap();
    // The URDF it got is the artifact's (named after its file, as `trainer urdf` names it),
    // and urdfdom reads it.
    let artifact = robot::artifact::Artifact::load(std::path::Path::new(&artifact_path())).unwrap();
    let text = std::fs::read_to_string(&urdf).unwrap();
    assert_eq!(text, robot::urdf::urdf(&artifact.body, "quick"));
    let check = Command::new("check_urdf")
        .arg(&urdf)
        .output()
        .expect("check_urdf runs (apt-get install liburdfdom-tools, which tools/test.sh provisions)");
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stdout)
    );
    // Joint names and frames are the URDF's.
    let hinges = artifact.body.hinge_count();
    let names: Vec<String> = (0..hinges).map(robot::urdf::joint_name).collect();
    assert_eq!(r["joint_names"], serde_json::json!(names));
    for n in &names {
        assert!(
            text.contains(&format!("<joint name=\"{n}\" type=\"revolute\">")),
            "{n}"
        );
        assert!(text.contains(&format!("<link name=\"{n}\">")), "{n}");
    }
    let frames = r["tf_frames"].as_array().unwrap();
    assert_eq!(frames.len(), hinges + 1);
    assert_eq!(frames[0], serde_json::json!(["odom", "core"]));
    let children: Vec<&str> = frames[1..].iter().map(|f| f[1].as_str().unwrap()).collect();
    assert_eq!(children, names.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(r["tf_messages"].as_u64().unwrap() > 10, "{report}");
    assert_eq!(r["static"], serde_json::json!([["world", "odom"]]));
    assert_eq!(r["markers"], serde_json::json!([["targets", 0, 3, "world"]]));
    // /rosout: the sim's start-up line at info (it came before the peer did); the controller,
    // at warn, only its warnings: the peer's NaN observations.
    let logs = r["logs"].as_array().unwrap();
    let of = |name: &str| logs.iter().filter(|l| l["name"] == name).collect::<Vec<_>>();
    let (sim_logs, ctl_logs) = (of("sim_robot"), of("controller_node"));
    assert!(
        sim_logs
            .iter()
            .any(|l| l["level"] == 20 && l["msg"].as_str().unwrap().starts_with("sim_robot /sim_robot: ")),
        "{sim_logs:?}"
    );
    assert!(
        sim_logs
            .iter()
            .all(|l| l["file"].as_str().unwrap().ends_with(".rs") && l["line"].as_u64().unwrap() > 0)
    );
    assert!(
        !ctl_logs.is_empty() && ctl_logs.iter().all(|l| l["level"] == 30),
        "{ctl_logs:?}"
    );
    assert!(
        ctl_logs[0]["msg"]
            .as_str()
            .unwrap()
            .contains("1 inputs ignored so far (1 invalid"),
        "{ctl_logs:?}"
    );
    // The same filter on standard error.
    assert!(
        !ctl_log.contains("controller_node /controller_node:"),
        "{ctl_log}"
    );
    assert!(ctl_log.contains("inputs ignored so far"), "{ctl_log}");
    assert!(sim_log.contains("sim_robot /sim_robot:"), "{sim_log}");
}

/// What `tools/rclpy_params.py` (rclpy on rmw_fastrtps_cpp) got from the node `name`.
fn rclpy_params(domain: u16, name: &str) -> Value {
    let out = Command::new("python3")
        .arg(root().join("tools/rclpy_params.py"))
        .args([&domain.to_string(), name])
        .output()
        .expect("python3 runs");
    let report = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !stderr.contains("No module named 'rclpy'"),
        "the rclpy peer is not installed: tools/test.sh installs it (ros-jazzy-rclpy)"
    );
    serde_json::from_str(report.trim()).unwrap_or_else(|e| panic!("{e}: {report}\n{stderr}"))
}

#[test]
fn a_fast_dds_client_gets_large_parameter_replies() {
    // ROS 2 Jazzy's own client, rclpy on rmw_fastrtps_cpp (tools/rclpy_params.py), on both
    // nodes: a describe and a get of every name (the controller's describe is 1.3 kB, past one
    // datagram: the reply goes in DATA_FRAGs with the related sample identity as inline QoS,
    // which RustDDS 0.15.1 wrote one byte too long until the patch in vendor/rustdds/PATCHES.md),
    // a get of 100 (`ros2 param dump`-sized) and a small describe after them.
    let lease = free_domain();
    let a = format!("artifact:={}", artifact_path());
    let node = |bin: &str, extra: &[&str]| {
        Command::new(bin)
            .args(["--ros-args", "-p", &a])
            .args(extra)
            .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
            .env("ROS_DOMAIN_ID", lease.domain().to_string())
            .env("RUST_LOG", "off")
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    let ctl = node(
        env!("CARGO_BIN_EXE_controller_node"),
        &["-p", "lockstep:=false", "-p", "duration:=60.0"],
    );
    let sim = node(env!("CARGO_BIN_EXE_sim_robot"), &["-p", "duration:=60.0"]);
    let reports = [
        (
            "/controller_node",
            rclpy_params(lease.domain(), "/controller_node"),
        ),
        ("/sim_robot", rclpy_params(lease.domain(), "/sim_robot")),
    ];
    for child in [&ctl, &sim] {
        interrupt(child);
    }
    for child in [ctl, sim] {
        let (ok, log) = finish(child, Duration::from_secs(10));
        assert!(ok, "{log}");
    }
    for (name, r) in reports {
        let n = r["names"].as_u64().unwrap_or(0);
        assert!(n >= 9, "{name}: {r}");
        for (key, want) in [
            ("describe_all", n),
            ("get_all", n),
            ("get_100", 100),
            ("describe_4_after", 4),
        ] {
            assert_eq!(r[key].as_u64(), Some(want), "{name} {key}: {r}");
        }
        println!("{name}: {r}");
    }
}

#[test]
fn a_cyclone_dds_peer_lists_gets_describes_and_sets_parameters() {
    // `ros2 param` as rmw_cyclonedds would do it (tools/cyclone_params.py).
    let lease = free_domain();
    let a = format!("artifact:={}", artifact_path());
    let ctl = Command::new(env!("CARGO_BIN_EXE_controller_node"))
        .args([
            "--ros-args",
            "-p",
            &a,
            "-p",
            "lockstep:=false",
            "-p",
            "duration:=40.0",
            "-p",
            "decision_tree.follow_to_rotate.lost_for:=1.5",
        ])
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("ROS_LOCALHOST_ONLY", "1")
        .env("ROS_DOMAIN_ID", lease.domain().to_string())
        .env("RMW_IMPLEMENTATION", "rmw_cyclonedds_cpp")
        .env("RUST_LOG", "off")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let out = Command::new("python3")
        .arg(root().join("tools/cyclone_params.py"))
        .args([&lease.domain().to_string(), "/controller_node"])
        .output()
        .expect("python3 runs");
    interrupt(&ctl);
    let (ok, log) = finish(ctl, Duration::from_secs(10));
    assert!(ok, "{log}");
    let report = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the Cyclone peer got no answer: {report}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: Value = serde_json::from_str(report.trim()).unwrap();
    assert_eq!(r["names"], serde_json::json!(controller_parameters()));
    // Types: 3 double, 4 string, 0 not set (an undeclared name).
    assert_eq!(r["get"][0], serde_json::json!([3, 0.5, ""]));
    assert_eq!(r["get"][1], serde_json::json!([3, 60.0, ""]));
    assert_eq!(r["get"][2], serde_json::json!([4, 0.0, artifact_path()]));
    assert_eq!(r["get"][3][0], 0);
    assert_eq!(r["get_10000"], 10000, "a fragmented reply of about 300 kB");
    // Over the bound of 10,000 names: answered with none, and said (issue 45).
    assert_eq!(r["get_10001"], 0);
    assert!(
        log.contains(
            "get_parameters: a request for 10001 names (80008 bytes) is over the bound of 10000 names"
        ),
        "{log}"
    );
    let d = &r["describe"];
    assert_eq!(
        (d[0]["read_only"].as_bool(), d[0]["type"].as_u64()),
        (Some(false), Some(3))
    );
    assert_eq!(d[0]["range"], serde_json::json!([[0.0, 3600.0]]));
    assert!(
        d[0]["description"]
            .as_str()
            .unwrap()
            .contains("older observation")
    );
    assert_eq!(d[1]["read_only"].as_bool(), Some(true));
    // The set of the timeout takes; the read-only artifact, a value out of range and one of
    // the wrong type are refused with their reasons.
    let set = r["set"].as_array().unwrap();
    assert_eq!(set[0], serde_json::json!([true, ""]));
    assert!(set[1][1].as_str().unwrap().contains("read-only"), "{set:?}");
    assert!(
        set[2][1].as_str().unwrap().contains("outside 0 to 3600"),
        "{set:?}"
    );
    assert!(set[3][1].as_str().unwrap().contains("takes a float"), "{set:?}");
    assert!(set[1..].iter().all(|s| s[0] == false));
    assert_eq!(
        r["events"],
        serde_json::json!([["/controller_node", "observation_timeout", 2.5]])
    );
    assert_eq!(r["get_after"], 2.5);
    // In the node's behaviour: one observation keeps it following for the timeout (and then
    // for the decision tree's own wait for a lost target): 2 s longer after the set.
    let (before, after) = (
        r["follow_before"].as_f64().unwrap(),
        r["follow_after"].as_f64().unwrap(),
    );
    assert!(before > 0.2, "it followed: {before} s");
    assert!(
        (after - before - 2.0).abs() < 0.5,
        "{before} s of follow, then {after} s"
    );
    assert!(log.contains("observation_timeout set to 2.5"), "{log}");
    // The tree's thresholds: the artifact's entry angle, -p's lost-target wait; settable, in
    // [0, pi] rad; set below the observation's angle, one observation no longer makes it follow.
    assert_eq!(r["get_tree"], serde_json::json!([0.2, 1.5]));
    let d = &r["describe_tree"];
    assert_eq!(d["read_only"], false);
    assert_eq!(d["range"], serde_json::json!([[0.0, std::f64::consts::PI]]));
    assert!(
        d["description"]
            .as_str()
            .unwrap()
            .contains("|angle| is below this")
    );
    assert_eq!(r["set_tree"], true);
    assert_eq!(r["follow_tree"], 0.0);
    assert!(
        log.contains("decision_tree.rotate_to_follow.angle_below set to 0.01"),
        "{log}"
    );
}

#[test]
fn with_use_sim_time_the_node_steps_on_clock_time() {
    use msgs::Clock;
    let lease = free_domain();
    assert!(dds::loopback_only());
    let ctl = controller(lease.domain(), &["use_sim_time:=true"]);
    let (_ctx, mut n) = peer(lease.domain(), "clock");
    let qos = dds::reliable(10);
    let clock = dds::publisher::<Clock>(&mut n, "/clock", &qos).unwrap();
    let state = dds::subscription::<ControllerState>(&mut n, "/controller_state", &qos).unwrap();
    // Wait for discovery with the clock standing still at 0: at most the one step of t = 0.
    let mut stamps = Vec::new();
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(3) {
        let _ = clock.publish(Clock {
            clock: Time::default(),
        });
        std::thread::sleep(Duration::from_millis(20));
        while let Ok(Some((s, _))) = state.take() {
            stamps.push(s.header.stamp);
        }
    }
    assert!(
        stamps.len() <= 1,
        "no time passes, so at most one step: {}",
        stamps.len()
    );
    // 2 s of simulated time, one control period per tick, about 3 times faster than real time:
    // 120 steps at 60 Hz. (Like a ROS timer, the node does not burst to catch up when the clock
    // jumps several periods at once; it steps once and skips.)
    for k in 1..=120u64 {
        let _ = clock.publish(Clock {
            clock: Time::from_nanos(k * 16_666_667),
        });
        std::thread::sleep(Duration::from_millis(5));
    }
    let settle = |stamps: &mut Vec<Time>| {
        let t1 = Instant::now();
        while t1.elapsed() < Duration::from_secs(2) {
            std::thread::sleep(Duration::from_millis(20));
            while let Ok(Some((s, _))) = state.take() {
                stamps.push(s.header.stamp);
            }
        }
    };
    settle(&mut stamps);
    let last = stamps.last().expect("steps happened").secs_f64();
    assert!(
        (last - 2.0).abs() < 1e-6,
        "the last step is stamped with clock time: {last}"
    );
    assert!(
        (100..=122).contains(&stamps.len()),
        "{} steps for 2 s of clock at 60 Hz",
        stamps.len()
    );
    // One clock message far ahead (2^31 - 1 s), then the clock back at 20 s: the node logs
    // both jumps and steps on from 20 s (issue 45, defect 9: it stopped for good).
    let before = stamps.len();
    let ticks = |from: u64, n: u64| {
        for k in 0..n {
            let _ = clock.publish(Clock {
                clock: Time::from_nanos(from + k * 16_666_667),
            });
            std::thread::sleep(Duration::from_millis(5));
        }
    };
    ticks((1u64 << 31) * 1_000_000_000 - 1_000_000_000, 1);
    ticks(20_000_000_000, 60);
    settle(&mut stamps);
    interrupt(&ctl);
    let (ok, log) = finish(ctl, Duration::from_secs(10));
    assert!(ok, "{log}");
    assert!(log.contains("sim time"), "{log}");
    assert!(
        log.contains("time jumped forward from 2.000 s to 2147483647.000 s"),
        "{log}"
    );
    assert!(
        log.contains("time jumped back from 2147483647.000 s to 20.000 s"),
        "{log}"
    );
    assert!(log.contains("; 2 time jumps;"), "{log}");
    let last = stamps.last().unwrap().secs_f64();
    assert!((last - (20.0 + 59.0 * 0.016666667)).abs() < 1e-6, "{last}");
    assert!(
        (50..=62).contains(&(stamps.len() - before)),
        "{} steps after the jumps for 1 s of clock at 60 Hz",
        stamps.len() - before
    );
}

/// Sends `signal` (e.g. `-STOP`) to the process `pid` we started.
fn signal(pid: u32, signal: &str) {
    let status = Command::new("kill")
        .args([signal, &pid.to_string()])
        .status()
        .unwrap();
    assert!(status.success());
}

#[test]
fn a_node_stopped_and_continued_publishes_on() {
    // A stop and continue (Ctrl-Z then `fg`, a debugger's attach) makes a sleeping epoll_wait
    // fail with EINTR; RustDDS's event loop took that as the end, and the node went on
    // stepping deaf and mute (project patch 3 of vendor/rustdds).
    let lease = free_domain();
    let ctl = controller(lease.domain(), &["duration:=20.0"]);
    let (_ctx, mut n) = peer(lease.domain(), "watch");
    let state =
        dds::subscription::<ControllerState>(&mut n, "/controller_state", &dds::reliable(10)).unwrap();
    let count = |seconds: f64, until: usize| {
        let (t0, mut k) = (Instant::now(), 0);
        while t0.elapsed().as_secs_f64() < seconds && k < until {
            while let Ok(Some(_)) = state.take() {
                k += 1;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        k
    };
    assert!(count(10.0, 30) >= 30, "no states before the stop");
    signal(ctl.id(), "-STOP");
    std::thread::sleep(Duration::from_millis(300));
    signal(ctl.id(), "-CONT");
    let _ = count(0.1, usize::MAX); // what was sent before the stop
    let after = count(1.5, usize::MAX);
    interrupt(&ctl);
    let (ok, log) = finish(ctl, Duration::from_secs(10));
    assert!(ok, "{log}");
    assert!(
        after >= 45,
        "{after} states in 1.5 s after the continue (60 Hz: 90); log:\n{log}"
    );
}

#[test]
fn in_lockstep_an_observation_stamped_far_ahead_does_not_stop_the_node() {
    // Issue 45, defect 9: after one observation stamped 2^31 - 1 s the node took every later
    // one for a repeat and never stepped again, silently.
    let lease = free_domain();
    let ctl = controller(lease.domain(), &["lockstep:=true"]);
    let (_ctx, mut n) = peer(lease.domain(), "peer");
    let qos = dds::reliable(10);
    let target = dds::publisher::<TargetObservation>(&mut n, "/target", &qos).unwrap();
    let state = dds::subscription::<ControllerState>(&mut n, "/controller_state", &qos).unwrap();
    let obs = |nanos: u64| TargetObservation {
        header: Header {
            stamp: Time::from_nanos(nanos),
            frame_id: "core".into(),
        },
        visible: false,
        angle: 0.0,
        distance: 0.0,
        all_reached: false,
    };
    // Each stamp until it is answered (the first go out before discovery has matched).
    let mut answered = Vec::new();
    let mut step = |nanos: u64| {
        let t0 = Instant::now();
        while t0.elapsed() < Duration::from_secs(10) && !answered.contains(&Time::from_nanos(nanos)) {
            let _ = target.publish(obs(nanos));
            std::thread::sleep(Duration::from_millis(10));
            while let Ok(Some((s, _))) = state.take() {
                answered.push(s.header.stamp);
            }
        }
        answered.contains(&Time::from_nanos(nanos))
    };
    let dt = 16_666_667u64;
    assert!((0..10).all(|k| step(k * dt)), "the first steps: {answered:?}");
    assert!(
        step((1u64 << 31) * 1_000_000_000 - 1_000_000_000),
        "the stamp far ahead"
    );
    assert!(
        (0..10).all(|k| step(20_000_000_000 + k * dt)),
        "steps after the jump back: {answered:?}"
    );
    interrupt(&ctl);
    let (ok, log) = finish(ctl, Duration::from_secs(10));
    assert!(ok, "{log}");
    assert!(
        log.contains("time jumped forward from 0.150 s to 2147483647.000 s"),
        "{log}"
    );
    assert!(
        log.contains("time jumped back from 2147483647.000 s to 20.000 s"),
        "{log}"
    );
    assert!(
        log.contains("stopped after 21 steps") && log.contains("; 2 time jumps;"),
        "{log}"
    );
}

#[test]
fn in_lockstep_a_tree_that_reads_the_tilt_says_when_the_imu_never_comes() {
    // A three-brain robot: observations arrive, their steps' orientations do not.
    let lease = free_domain();
    let artifact = root().join("params/robots/paper/chase_alone_w3_right/seed-02.yaml");
    let ctl = node(
        env!("CARGO_BIN_EXE_controller_node"),
        lease.domain(),
        &[
            "--ros-args",
            "-p",
            &format!("artifact:={}", artifact.display()),
            "-p",
            "lockstep:=true",
            "-p",
            "peer_timeout:=2.0",
        ],
    );
    let (_ctx, mut n) = peer(lease.domain(), "peer");
    let target = dds::publisher::<TargetObservation>(&mut n, "/target", &dds::reliable(10)).unwrap();
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(3) {
        let _ = target.publish(TargetObservation {
            header: Header {
                stamp: Time::default(),
                frame_id: "core".into(),
            },
            visible: false,
            angle: 0.0,
            distance: 0.0,
            all_reached: false,
        });
        std::thread::sleep(Duration::from_millis(50));
    }
    let (ok, log) = finish(ctl, Duration::from_secs(10));
    assert!(!ok, "{log}");
    assert!(
        log.contains("waited 2 s for its step's orientation on imu (after 0 steps)"),
        "{log}"
    );
}

/// The processes whose parent is `pid` (from /proc), without zombies.
fn children_of(pid: u32) -> Vec<u32> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(child) = entry.file_name().to_string_lossy().parse::<u32>() else {
            continue;
        };
        if let Some((state, ppid)) = stat(child)
            && ppid == pid
            && state != 'Z'
        {
            out.push(child);
        }
    }
    out
}

/// State and parent of process `pid`, while it exists.
fn stat(pid: u32) -> Option<(char, u32)> {
    let text = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    let rest = &text[text.rfind(')')? + 2..];
    let mut fields = rest.split_whitespace();
    let state = fields.next()?.chars().next()?;
    Some((state, fields.next()?.parse().ok()?))
}

/// Whether process `pid` has ended (gone, or a zombie nobody reaps).
fn ended(pid: u32) -> bool {
    stat(pid).is_none_or(|(state, _)| state == 'Z')
}

/// A `demo` process in lockstep on the two-target scenario, its trajectory in `dir`.
fn demo(dir: &std::path::Path, scenario: &str, tag: &str) -> Child {
    Command::new(env!("CARGO_BIN_EXE_demo"))
        .args(["--scenario", scenario, "--seconds", "400", "--trajectory"])
        .arg(dir.join(format!("{tag}.json")))
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("ROS_LOCALHOST_ONLY", "1")
        .env_remove("ROS_DOMAIN_ID")
        .env("RUST_LOG", "off")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Waits (bounded) until `demo` has both node processes running; their PIDs.
fn nodes_of(demo: &Child) -> Vec<u32> {
    let t0 = Instant::now();
    loop {
        let kids = children_of(demo.id());
        if kids.len() == 2 {
            return kids;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(30),
            "demo never started both nodes"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn the_nodes_die_with_demo_whatever_ends_it() {
    let dir = scratch("demo_kill");
    for signal in ["KILL", "TERM", "INT"] {
        let mut d = demo(&dir, "two", signal);
        let nodes = nodes_of(&d);
        std::thread::sleep(Duration::from_millis(1500)); // under way
        let status = Command::new("kill")
            .args([&format!("-{signal}"), &d.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        d.wait().unwrap();
        let t0 = Instant::now();
        while !nodes.iter().all(|&p| ended(p)) {
            assert!(
                t0.elapsed() < Duration::from_secs(10),
                "SIG{signal} of demo left its nodes {nodes:?} running"
            );
            std::thread::sleep(Duration::from_millis(20));
        }
        eprintln!("SIG{signal}: both nodes ended {:?} after demo", t0.elapsed());
    }
}

#[test]
fn a_demo_whose_controller_dies_stops_with_an_error_at_once() {
    let dir = scratch("demo_ctl_dies");
    let d = demo(&dir, "two", "run");
    let nodes = nodes_of(&d);
    let ctl = *nodes
        .iter()
        .find(|&&p| {
            std::fs::read_to_string(format!("/proc/{p}/cmdline")).is_ok_and(|c| c.contains("controller_node"))
        })
        .expect("one of the nodes is the controller");
    std::thread::sleep(Duration::from_millis(1000));
    assert!(
        Command::new("kill")
            .args(["-KILL", &ctl.to_string()])
            .status()
            .unwrap()
            .success()
    );
    let (ok, err) = finish(d, Duration::from_secs(20));
    assert!(!ok);
    assert!(err.contains("controller_node exited"), "{err}");
    assert!(!err.contains("build the nodes"), "no misleading hint: {err}");
    assert!(
        nodes.iter().all(|&p| ended(p)),
        "the simulated robot was stopped too"
    );
}

#[test]
fn a_lockstep_controller_without_a_simulator_gives_up_with_a_reason() {
    let lease = free_domain();
    let ctl = controller(lease.domain(), &["lockstep:=true", "peer_timeout:=1.0"]);
    let (ok, err) = finish(ctl, Duration::from_secs(20));
    assert!(!ok);
    assert!(
        err.contains("lockstep: no observation on /target for 1 s (after 0 steps)"),
        "{err}"
    );
}

#[test]
fn two_demos_at_once_each_give_their_solo_run_bit_for_bit() {
    let dir = scratch("demo_pair");
    let run = |children: Vec<Child>| {
        for c in children {
            let (ok, err) = finish(c, Duration::from_secs(120));
            assert!(ok, "{err}");
        }
    };
    run(vec![demo(&dir, "one", "solo_one")]);
    run(vec![demo(&dir, "two", "solo_two")]);
    run(vec![demo(&dir, "one", "pair_one"), demo(&dir, "two", "pair_two")]);
    for s in ["one", "two"] {
        let read = |tag: &str| std::fs::read(dir.join(format!("{tag}_{s}.json"))).unwrap();
        assert!(
            read("solo") == read("pair"),
            "scenario {s}: the run beside another differs from its solo run"
        );
    }
}
