//! `sim_robot`: the simulated robot as a ROS 2 node: the rapier robot of an artifact's body in
//! a scenario (targets, start pose, sensor noise).
//!
//! Publishes `target` (`multibrain_msgs/msg/TargetObservation`: the current target as the core's
//! camera sees it, with the scenario's sensor model), `joint_states`
//! (`sensor_msgs/msg/JointState`), `pose` (`geometry_msgs/msg/PoseStamped`, the core in `world`)
//! and `/clock` (`rosgraph_msgs/msg/Clock`). Subscribes `joint_commands`
//! (`std_msgs/msg/Float64MultiArray`) and `controller_state` (for the reached count and, in
//! lockstep, the stamped commands).
//!
//! Parameters: [`PARAMS`] (also `sim_robot --help`). A live node cannot repeat a run whose
//! physics guard trips, as `robot::simulate` does with a finer step; run `simulate` first and
//! pass its `Trajectory::steps_per_control` as `physics_substeps` (the main job does) to get
//! its run.

use crate::dds;
use crate::ros_args::{ParamKind, ParamSpec, Params, RosArgs};
use msgs::{
    Clock, ControllerState, Float64MultiArray, Header, JointState, Point, Pose, PoseStamped, Quaternion,
    TargetObservation, Time,
};
use robot::artifact::Artifact;
use robot::episode::Episode;
use robot::physics::{PhysicsConfig, RobotWorld};
use robot::scenario::Scenario;
use rustdds::mio1::{Events, Interest, Poll, Token};
use serde::Serialize;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// One recorded control step.
#[derive(Serialize)]
struct Sample {
    time: f64,
    position: [f64; 3],
    yaw: f64,
    state: String,
    target: usize,
}

/// The whole run, as written to `trajectory_out`.
#[derive(Serialize)]
struct Run {
    samples: Vec<Sample>,
    reached: Vec<f64>,
    invalid: Option<String>,
    lockstep: bool,
}

/// What `sim_robot` is, for `--help`.
pub const ABOUT: &str = "the simulated robot of an artifact's body in a scenario, as a ROS 2 node";

/// Every parameter of `sim_robot`.
pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "artifact",
        kind: ParamKind::Str(None),
        required: true,
        description: "the robot artifact file (its body and physics are used)",
    },
    ParamSpec {
        name: "scenario",
        kind: ParamKind::Str(Some("one")),
        required: false,
        description: "`one` (target at (0, 5) m), `two` ((0, 3) then (3, 0) m) or a scenario YAML file",
    },
    ParamSpec {
        name: "duration",
        kind: ParamKind::Float {
            default: 60.0,
            min: 0.0,
            max: 1e9,
        },
        required: false,
        description: "s of simulated time",
    },
    crate::ros_args::CONTROL_RATE,
    ParamSpec {
        name: "lockstep",
        kind: ParamKind::Bool(true),
        required: false,
        description: "advance one control period per controller answer (deterministic whatever the load); false: real time, latest command",
    },
    ParamSpec {
        name: "stop_when_done",
        kind: ParamKind::Bool(true),
        required: false,
        description: "end once every target is reached",
    },
    ParamSpec {
        name: "trajectory_out",
        kind: ParamKind::Str(None),
        required: false,
        description: "a file: the run as JSON",
    },
    ParamSpec {
        name: "record",
        kind: ParamKind::Str(None),
        required: false,
        description: "a new directory: a rosbag2 MCAP bag of every message sent and received, stamped with simulated time",
    },
    ParamSpec {
        name: "physics_substeps",
        kind: ParamKind::Int {
            default: None,
            min: 1,
            max: 64,
        },
        required: false,
        description: "physics steps per control period (default: the artifact's physics)",
    },
];

/// Runs the node with command-line arguments `argv` (without the program name) until it
/// stops (SIGINT, SIGTERM, its duration, or the end of the scenario).
pub fn main(argv: &[String]) -> Result<(), Box<dyn std::error::Error>> {
    if crate::ros_args::wants_help(argv) {
        print!("{}", crate::ros_args::usage("sim_robot", ABOUT, PARAMS));
        return Ok(());
    }
    let args = RosArgs::parse("sim_robot", argv)?;
    let p = Params::new(&args, PARAMS);
    let artifact_path = p.string("artifact")?.expect("a required parameter");
    let scenario_name = p.string("scenario")?.expect("it has a default");
    let duration = p.f64("duration")?;
    let rate = p.f64("control_rate")?;
    let lockstep = p.bool("lockstep")?;
    let stop_when_done = p.bool("stop_when_done")?;
    let trajectory_out = p.string("trajectory_out")?;
    let record_dir = p.string("record")?;
    let substeps = p.int("physics_substeps")?;
    p.finish()?;
    let artifact = Artifact::load(std::path::Path::new(&artifact_path))?;
    // Unset: the artifact's own physics step; the range is PhysicsConfig's (1 to 64).
    let steps_per_control = substeps.map_or(artifact.physics.steps_per_control, |n| n as u32);
    let scenario = Scenario::named(&scenario_name)?;
    // The artifact's physics, at the node's control rate; a live node never refines.
    let physics = PhysicsConfig {
        control_period: 1.0 / rate,
        steps_per_control,
        ..artifact.physics.clone()
    };
    let dt = physics.control_period;
    let body = &artifact.body;

    let stop = crate::stop_flag()?;

    let ctx = dds::context()?;
    let mut node = dds::node(&ctx, &args)?;
    let qos = dds::reliable(10);
    let target_pub = dds::publisher::<TargetObservation>(&mut node, &args.resolve("target"), &qos)?;
    let joints_pub = dds::publisher::<JointState>(&mut node, &args.resolve("joint_states"), &qos)?;
    let pose_pub = dds::publisher::<PoseStamped>(&mut node, &args.resolve("pose"), &qos)?;
    let clock_pub = dds::publisher::<Clock>(&mut node, &args.resolve("/clock"), &qos)?;
    let mut cmd_sub =
        dds::subscription::<Float64MultiArray>(&mut node, &args.resolve("joint_commands"), &qos)?;
    let mut state_sub =
        dds::subscription::<ControllerState>(&mut node, &args.resolve("controller_state"), &qos)?;
    let mut bag = crate::open_bag(
        record_dir.as_deref(),
        &args,
        &[
            ("target", &msgs::TARGET_OBSERVATION),
            ("joint_states", &msgs::JOINT_STATE),
            ("pose", &msgs::POSE_STAMPED),
            ("/clock", &msgs::CLOCK),
            ("controller_state", &msgs::CONTROLLER_STATE),
            ("joint_commands", &msgs::FLOAT64_MULTI_ARRAY),
        ],
    )?;
    let mut poll = Poll::new()?;
    poll.registry()
        .register(&mut cmd_sub, Token(1), Interest::READABLE)?;
    poll.registry()
        .register(&mut state_sub, Token(2), Interest::READABLE)?;
    let mut events = Events::with_capacity(16);

    let mut episode = Episode::new(body, &scenario, &physics);
    let names: Vec<String> = (0..body.hinge_count()).map(robot::urdf::joint_name).collect();
    let mut reached_seen = 0u32;
    let mut commands = vec![0.0; body.hinge_count()];
    let mut state_name = String::from("-");
    let mut out = Run {
        samples: Vec::new(),
        reached: Vec::new(),
        invalid: None,
        lockstep,
    };
    let record = |world: &RobotWorld, state: &str, target: usize| {
        let (position, _) = world.core_pose();
        Sample {
            time: world.time(),
            position,
            yaw: world.forward_yaw(),
            state: state.to_string(),
            target,
        }
    };
    out.samples.push(record(episode.world(), &state_name, 0));
    eprintln!(
        "sim_robot {}: {} hinges, {} target(s), {} for {duration} s; {}",
        args.fqn(),
        body.hinge_count(),
        scenario.targets.len(),
        if lockstep { "lockstep" } else { "real time" },
        if dds::loopback_only() {
            "loopback only"
        } else {
            "all networks"
        },
    );
    let wall0 = Instant::now();
    let steps = (duration / dt).round() as u64;
    for k in 0..steps {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        let stamp = Time::from_nanos((k as f64 * dt * 1e9).round() as u64);
        let header = |frame: &str| Header {
            stamp,
            frame_id: frame.into(),
        };
        let obs = episode.observe();
        let world = episode.world();
        let msg = TargetObservation {
            header: header("core"),
            visible: obs.target.is_some(),
            angle: obs.target.map_or(0.0, |t| t.angle),
            distance: obs.target.map_or(0.0, |t| t.distance),
            all_reached: obs.all_reached,
        };
        let (position, q) = world.core_pose();
        let clock = Clock { clock: stamp };
        let joints = JointState {
            header: header(""),
            name: names.clone(),
            position: world.joint_angles().to_vec(),
            velocity: world.joint_velocities().to_vec(),
            effort: Vec::new(),
        };
        let pose = PoseStamped {
            header: header("world"),
            pose: Pose {
                position: Point {
                    x: position[0],
                    y: position[1],
                    z: position[2],
                },
                orientation: Quaternion {
                    x: q[0],
                    y: q[1],
                    z: q[2],
                    w: q[3],
                },
            },
        };
        let t_ns = stamp.nanos();
        if let Some((w, ids)) = &mut bag {
            w.write(ids[3], t_ns, t_ns, &clock)?;
            w.write(ids[1], t_ns, t_ns, &joints)?;
            w.write(ids[2], t_ns, t_ns, &pose)?;
            w.write(ids[0], t_ns, t_ns, &msg)?;
        }
        let _ = clock_pub.publish(clock);
        let _ = joints_pub.publish(joints);
        let _ = pose_pub.publish(pose);
        let _ = target_pub.publish(msg.clone());
        if lockstep {
            // Wait for the controller's answer to this very observation (its state carries the
            // stamp and the commands); repeat the observation until it comes.
            let asked = Instant::now();
            let mut last_sent = Instant::now();
            let answer = loop {
                if stop.load(Ordering::Relaxed) {
                    break None;
                }
                dds::wait(&mut poll, &mut events, Duration::from_millis(20))?;
                while cmd_sub.take().ok().flatten().is_some() {}
                let mut got = None;
                while let Ok(Some((s, _))) = state_sub.take() {
                    if s.header.stamp == stamp {
                        got = Some(s);
                    }
                }
                if got.is_some() {
                    break got;
                }
                if asked.elapsed() > Duration::from_secs(30) {
                    return Err(format!(
                        "no answer from the controller for 30 s at t = {} s",
                        stamp.secs_f64()
                    )
                    .into());
                }
                if last_sent.elapsed() > Duration::from_millis(100) {
                    let _ = target_pub.publish(msg.clone());
                    last_sent = Instant::now();
                }
            };
            let Some(state) = answer else { break };
            if let Some((w, ids)) = &mut bag {
                let cmd = Float64MultiArray {
                    data: state.commands.clone(),
                    ..Default::default()
                };
                w.write(ids[4], t_ns, t_ns, &state)?;
                w.write(ids[5], t_ns, t_ns, &cmd)?;
            }
            commands = state.commands.clone();
            state_name = state.state.clone();
            if state.targets_reached > reached_seen {
                out.reached.extend(episode.reached());
            }
            reached_seen = state.targets_reached;
        } else {
            // Real time: wait until this step's wall-clock time, taking the latest command.
            let due = Duration::from_secs_f64((k + 1) as f64 * dt);
            loop {
                let left = due.saturating_sub(wall0.elapsed());
                if left.is_zero() {
                    break;
                }
                dds::wait(&mut poll, &mut events, left)?;
                let now_ns = (episode.world().time() * 1e9).round() as u64;
                while let Ok(Some((c, _))) = cmd_sub.take() {
                    if let Some((w, ids)) = &mut bag {
                        w.write(ids[5], now_ns, now_ns, &c)?;
                    }
                    if c.data.len() == commands.len() && c.data.iter().all(|v| v.is_finite()) {
                        commands = c.data;
                    }
                }
                while let Ok(Some((s, _))) = state_sub.take() {
                    if let Some((w, ids)) = &mut bag {
                        w.write(ids[4], now_ns, now_ns, &s)?;
                    }
                    state_name = s.state.clone();
                    if s.targets_reached > reached_seen {
                        out.reached.extend(episode.reached());
                    }
                    reached_seen = reached_seen.max(s.targets_reached);
                }
            }
        }
        if let Some(why) = episode.advance(&commands) {
            out.invalid = Some(format!(
                "{why:?} at {:.3} s (a finer physics step may avoid it: -p physics_substeps:={})",
                episode.world().time(),
                2 * steps_per_control
            ));
            break;
        }
        out.samples
            .push(record(episode.world(), &state_name, episode.target()));
        if stop_when_done && episode.done() {
            break;
        }
    }
    let end = out.samples.last().expect("the first sample is always there");
    eprintln!(
        "sim_robot: ended at {:.2} s simulated ({:.1} s wall), core at ({:.3}, {:.3}) m, {} of {} targets reached{}",
        end.time,
        wall0.elapsed().as_secs_f64(),
        end.position[0],
        end.position[1],
        out.reached.len(),
        scenario.targets.len(),
        out.invalid
            .as_ref()
            .map(|w| format!("; INVALID: {w}"))
            .unwrap_or_default()
    );
    if let Some((w, _)) = bag {
        let info = w.finish()?;
        eprintln!(
            "sim_robot: recorded {} messages on {} topics into {}",
            info.message_count,
            info.topics_with_message_count.len(),
            record_dir.as_deref().unwrap_or_default()
        );
    }
    if let Some(path) = trajectory_out {
        std::fs::write(&path, serde_json::to_string(&out)?)
            .map_err(|e| format!("trajectory_out {path}: {e}"))?;
    }
    Ok(())
}
