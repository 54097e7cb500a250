//! `sim_robot`: the simulated robot as a ROS 2 node: the rapier robot of an artifact's body in
//! a scenario (targets, start pose, sensor noise).
//!
//! Publishes `target` (`multibrain_msgs/msg/TargetObservation`: the current target as the core's
//! camera sees it, with the scenario's sensor model), `imu` (`sensor_msgs/msg/Imu`: the core's
//! orientation, what the decision tree's tilt conditions read), `joint_states`
//! (`sensor_msgs/msg/JointState`), `pose` (`geometry_msgs/msg/PoseStamped`, the core in `world`)
//! and `/clock` (`rosgraph_msgs/msg/Clock`); for RViz and Foxglove ([`crate::viz`]):
//! `robot_description` (`std_msgs/msg/String`, the URDF, latched), `/tf`, `/tf_static`
//! (`tf2_msgs/msg/TFMessage`) and `target_markers` (`visualization_msgs/msg/MarkerArray`,
//! latched, sent when the current target changes).
//! Subscribes `joint_commands`
//! (`std_msgs/msg/Float64MultiArray`) and `controller_state` (for the reached count and, in
//! lockstep, the stamped commands).
//!
//! Parameters: [`PARAMS`] (also `sim_robot --help`). A live node cannot repeat a run whose
//! physics guard trips, as `robot::simulate` does with a finer step; run `simulate` first and
//! pass its `Trajectory::steps_per_control` as `physics_substeps` (the main job does) to get
//! its run.

use crate::dds;
use crate::log::Logger;
use crate::param_server::ParamServer;
use crate::ros_args::{ParamKind, ParamSpec, Params, RosArgs};
use crate::runtime::{self, Recorder, Started};
use crate::viz::{self, Frames};
use bags::{BagError, TopicId};
use msgs::dds::EndpointQos;
use msgs::{
    Clock, ControllerState, Float64MultiArray, Header, Imu, JointState, MarkerArray, Point, Pose,
    PoseStamped, Quaternion, StringMsg, TargetObservation, TfMessage, Time,
};
use robot::artifact::Artifact;
use robot::episode::Episode;
use robot::physics::{PhysicsConfig, RobotWorld};
use robot::scenario::Scenario;
use ros2_client::{Publisher, Subscription};
use rustdds::mio1::{Events, Interest, Poll, Token};
use serde::Serialize;
use std::sync::atomic::{AtomicBool, Ordering};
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

/// `sim_robot --help`.
pub fn help() -> String {
    crate::ros_args::usage("sim_robot", ABOUT, PARAMS)
}

/// Every parameter of `sim_robot`.
pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "artifact",
        kind: ParamKind::Str(None),
        required: true,
        settable: false,
        description: "the robot artifact file (its body and physics are used)",
    },
    ParamSpec {
        name: "scenario",
        kind: ParamKind::Str(Some("one")),
        required: false,
        settable: false,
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
        settable: false,
        description: "s of simulated time",
    },
    crate::ros_args::CONTROL_RATE,
    ParamSpec {
        name: "lockstep",
        kind: ParamKind::Bool(true),
        required: false,
        settable: false,
        description: "advance one control period per controller answer (deterministic whatever the load); false: real time, latest command",
    },
    ParamSpec {
        name: "stop_when_done",
        kind: ParamKind::Bool(true),
        required: false,
        settable: false,
        description: "end once every target is reached",
    },
    ParamSpec {
        name: "trajectory_out",
        kind: ParamKind::Str(None),
        required: false,
        settable: false,
        description: "a file: the run as JSON",
    },
    ParamSpec {
        name: "record",
        kind: ParamKind::Str(None),
        required: false,
        settable: false,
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
        settable: false,
        description: "physics steps per control period (default: the artifact's physics)",
    },
];

/// `sim_robot`'s parameters, read.
struct Settings {
    artifact: Artifact,
    /// The URDF's robot name: the artifact file's stem, as `trainer urdf` names it.
    robot_name: String,
    scenario: Scenario,
    physics: PhysicsConfig,
    duration: f64,
    lockstep: bool,
    stop_when_done: bool,
    /// `trajectory_out`, opened (created) before the run, so that a path that cannot be
    /// written fails at once rather than after the run.
    trajectory_out: Option<(String, std::fs::File)>,
    record: Option<String>,
}

/// The parameters of `args`, with the artifact and scenario they name loaded.
fn settings(args: &RosArgs) -> Result<Settings, Box<dyn std::error::Error>> {
    let p = Params::new(args, PARAMS);
    let artifact_path = p.string("artifact")?.expect("a required parameter");
    let scenario_name = p.string("scenario")?.expect("it has a default");
    let (duration, rate) = (p.f64("duration")?, p.f64("control_rate")?);
    let (lockstep, stop_when_done) = (p.bool("lockstep")?, p.bool("stop_when_done")?);
    let (trajectory_out, record) = (p.string("trajectory_out")?, p.string("record")?);
    let substeps = p.int("physics_substeps")?;
    p.finish()?;
    let artifact = Artifact::load(std::path::Path::new(&artifact_path))?;
    let trajectory_out = match trajectory_out {
        Some(path) => {
            // Written whole: into PATH.partial, renamed to PATH once complete.
            let file = std::fs::File::create(format!("{path}.partial"))
                .map_err(|e| format!("trajectory_out {path}: {e}"))?;
            Some((path, file))
        }
        None => None,
    };
    // The artifact's physics, at the node's control rate; a live node never refines. Unset
    // substeps: the artifact's own physics step; the range is PhysicsConfig's (1 to 64).
    let physics = PhysicsConfig {
        control_period: 1.0 / rate,
        steps_per_control: substeps.map_or(artifact.physics.steps_per_control, |n| n as u32),
        ..artifact.physics.clone()
    };
    let robot_name = std::path::Path::new(&artifact_path)
        .file_stem()
        .map_or("robot".into(), |s| s.to_string_lossy().into_owned());
    Ok(Settings {
        robot_name,
        scenario: Scenario::named(&scenario_name)?,
        artifact,
        physics,
        duration,
        lockstep,
        stop_when_done,
        trajectory_out,
        record,
    })
}

/// The bag's channels, by topic.
struct Channels {
    target: TopicId,
    imu: TopicId,
    joints: TopicId,
    pose: TopicId,
    clock: TopicId,
    state: TopicId,
    commands: TopicId,
    description: TopicId,
    tf: TopicId,
    tf_static: TopicId,
    markers: TopicId,
}

/// The node's DDS endpoints, the wait on its readers, and its bag.
struct Io {
    target: Publisher<TargetObservation>,
    imu: Publisher<Imu>,
    /// The last orientation sent (lockstep repeats it with the observation).
    sent_imu: Imu,
    joints: Publisher<JointState>,
    pose: Publisher<PoseStamped>,
    clock: Publisher<Clock>,
    tf: Publisher<TfMessage>,
    markers: Publisher<MarkerArray>,
    /// The other latched topics: kept, or a late subscriber would get nothing.
    _latched: (Publisher<StringMsg>, Publisher<TfMessage>),
    frames: Frames,
    /// The current target when the markers were last sent.
    shown_target: Option<usize>,
    commands: Subscription<Float64MultiArray>,
    state: Subscription<ControllerState>,
    poll: Poll,
    events: Events,
    bag: Recorder<Channels>,
    /// Samples on `joint_commands` and `controller_state` that did not decode as their type.
    undecodable: u64,
    log: Logger,
    /// The parameter services (every parameter of `sim_robot` is read-only).
    params: ParamServer,
}

/// The bag of a run recorded into `record`, with the node's topics.
fn open_bag(record: Option<&str>, args: &RosArgs) -> Result<Recorder<Channels>, BagError> {
    let (default, latched) = (EndpointQos::DEFAULT, EndpointQos::LATCHED);
    Recorder::open(
        record,
        args,
        &[
            ("target", &msgs::TARGET_OBSERVATION, default),
            ("imu", &msgs::IMU, default),
            ("joint_states", &msgs::JOINT_STATE, default),
            ("pose", &msgs::POSE_STAMPED, default),
            ("/clock", &msgs::CLOCK, default),
            ("controller_state", &msgs::CONTROLLER_STATE, default),
            ("joint_commands", &msgs::FLOAT64_MULTI_ARRAY, default),
            ("robot_description", &msgs::STRING, latched),
            ("/tf", &msgs::TF_MESSAGE, TF),
            ("/tf_static", &msgs::TF_MESSAGE, latched),
            ("target_markers", &msgs::MARKER_ARRAY, latched),
        ],
        |[
            target,
            imu,
            joints,
            pose,
            clock,
            state,
            commands,
            description,
            tf,
            tf_static,
            markers,
        ]| Channels {
            target,
            imu,
            joints,
            pose,
            clock,
            state,
            commands,
            description,
            tf,
            tf_static,
            markers,
        },
    )
}

/// The core's orientation as an IMU reports it, on `imu`: the orientation exact (covariance
/// 0), angular velocity and linear acceleration marked as not measured (element 0 of their
/// covariance -1, `sensor_msgs/msg/Imu`'s convention).
fn imu(header: Header, orientation: Quaternion) -> Imu {
    let mut unmeasured = [0.0; 9];
    unmeasured[0] = -1.0;
    Imu {
        header,
        orientation,
        orientation_covariance: [0.0; 9],
        angular_velocity: Default::default(),
        angular_velocity_covariance: unmeasured,
        linear_acceleration: Default::default(),
        linear_acceleration_covariance: unmeasured,
    }
}

/// `/tf`'s QoS, as tf2's broadcaster offers it: reliable, volatile, keep last 100.
const TF: EndpointQos = EndpointQos {
    depth: 100,
    ..EndpointQos::DEFAULT
};

impl Io {
    /// Answers the parameter services when a request woke the node; no parameter of
    /// `sim_robot` can change while it runs.
    fn serve_params(&mut self) {
        self.params.serve(&self.events, &mut |name, _| {
            Err(format!("`{name}` cannot change while sim_robot runs"))
        });
        for line in self.params.take_refusals() {
            self.log.warn(&format!("sim_robot: {line}"));
        }
    }

    /// The node's endpoints on `node` for the robot of `set`; `robot_description` and
    /// `/tf_static` are sent (and recorded) at once.
    fn new(
        node: &mut ros2_client::Node,
        args: &RosArgs,
        set: &Settings,
    ) -> Result<Self, Box<dyn std::error::Error>> {
        let qos = dds::reliable(10);
        let mut commands = dds::subscription(node, &args.resolve("joint_commands"), &qos)?;
        let mut state = dds::subscription(node, &args.resolve("controller_state"), &qos)?;
        let (body, mut bag) = (&set.artifact.body, open_bag(set.record.as_deref(), args)?);
        let poll = Poll::new()?;
        poll.registry()
            .register(&mut commands, Token(1), Interest::READABLE)?;
        poll.registry()
            .register(&mut state, Token(2), Interest::READABLE)?;
        let mut params = ParamServer::new(node, args, PARAMS)?;
        params.register(&poll, 3)?;
        let latched = EndpointQos::LATCHED.profile();
        let (description, tf_static) = (
            viz::description(body, &set.robot_name),
            Frames::static_transforms(),
        );
        bag.log(|c| c.description, 0, &description)?;
        bag.log(|c| c.tf_static, 0, &tf_static)?;
        let description_pub = dds::publisher(node, &args.resolve("robot_description"), &latched)?;
        let tf_static_pub = dds::publisher(node, &args.resolve("/tf_static"), &latched)?;
        let _ = description_pub.publish(description);
        let _ = tf_static_pub.publish(tf_static);
        Ok(Io {
            target: dds::publisher(node, &args.resolve("target"), &qos)?,
            imu: dds::publisher(node, &args.resolve("imu"), &qos)?,
            sent_imu: Imu::default(),
            joints: dds::publisher(node, &args.resolve("joint_states"), &qos)?,
            pose: dds::publisher(node, &args.resolve("pose"), &qos)?,
            clock: dds::publisher(node, &args.resolve("/clock"), &qos)?,
            tf: dds::publisher(node, &args.resolve("/tf"), &TF.profile())?,
            markers: dds::publisher(node, &args.resolve("target_markers"), &latched)?,
            _latched: (description_pub, tf_static_pub),
            frames: Frames::new(body),
            shown_target: None,
            commands,
            state,
            poll,
            events: Events::with_capacity(16),
            bag,
            undecodable: 0,
            log: Logger::new(node, args)?,
            params,
        })
    }

    /// Writes `msg` on the channel `ch` picks, stamped `t_ns`, when recording.
    fn log<T: msgs::RosMessage>(
        &mut self,
        ch: fn(&Channels) -> TopicId,
        t_ns: u64,
        msg: &T,
    ) -> Result<(), BagError> {
        self.bag.log(ch, t_ns, msg)
    }

    /// Publishes (and records) the world as it is at control step `stamp`; the observation.
    fn publish(
        &mut self,
        episode: &mut Episode,
        stamp: Time,
        names: &[String],
    ) -> Result<TargetObservation, BagError> {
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
        let joints = JointState {
            header: header(""),
            name: names.to_vec(),
            position: world.joint_angles().to_vec(),
            velocity: world.joint_velocities().to_vec(),
            effort: Vec::new(),
        };
        let [x, y, z] = position;
        let pose = PoseStamped {
            header: header("world"),
            pose: Pose {
                position: Point { x, y, z },
                orientation: Quaternion {
                    x: q[0],
                    y: q[1],
                    z: q[2],
                    w: q[3],
                },
            },
        };
        let imu = imu(header("core"), pose.pose.orientation);
        let (clock, t_ns) = (Clock { clock: stamp }, stamp.nanos());
        let tf = self.frames.transforms(world, stamp);
        self.log(|c| c.clock, t_ns, &clock)?;
        self.log(|c| c.joints, t_ns, &joints)?;
        self.log(|c| c.pose, t_ns, &pose)?;
        self.log(|c| c.tf, t_ns, &tf)?;
        self.log(|c| c.imu, t_ns, &imu)?;
        self.log(|c| c.target, t_ns, &msg)?;
        let _ = self.clock.publish(clock);
        let _ = self.joints.publish(joints);
        let _ = self.pose.publish(pose);
        let _ = self.tf.publish(tf);
        // Before the observation: in lockstep a controller whose tree reads the tilt waits
        // for this step's orientation as well.
        let _ = self.imu.publish(imu.clone());
        self.sent_imu = imu;
        let _ = self.target.publish(msg.clone());
        if self.shown_target != Some(episode.target()) {
            // The targets as they stand, when that changes (and at the start).
            let markers = viz::markers(episode.scenario(), episode.target(), stamp);
            self.log(|c| c.markers, t_ns, &markers)?;
            let _ = self.markers.publish(markers);
            self.shown_target = Some(episode.target());
        }
        Ok(msg)
    }

    /// Lockstep: the controller's answer to the observation `msg` of `stamp` (its state carries
    /// the stamp and the commands), repeating the observation until it comes; `None` when
    /// stopped. An error after 30 s without an answer.
    fn answer(
        &mut self,
        stop: &AtomicBool,
        msg: &TargetObservation,
    ) -> Result<Option<ControllerState>, Box<dyn std::error::Error>> {
        let stamp = msg.header.stamp;
        let (asked, mut last_sent) = (Instant::now(), Instant::now());
        while !stop.load(Ordering::Relaxed) {
            dds::wait(&mut self.poll, &mut self.events, Duration::from_millis(20))?;
            self.serve_params();
            while dds::take_next(&self.commands, &mut self.undecodable).is_some() {}
            let mut got = None;
            while let Some(s) = dds::take_next(&self.state, &mut self.undecodable) {
                if s.header.stamp == stamp {
                    got = Some(s);
                }
            }
            if let Some(state) = got {
                let t_ns = stamp.nanos();
                let cmd = Float64MultiArray {
                    data: state.commands.clone(),
                    ..Default::default()
                };
                self.log(|c| c.state, t_ns, &state)?;
                self.log(|c| c.commands, t_ns, &cmd)?;
                return Ok(Some(state));
            }
            if asked.elapsed() > Duration::from_secs(30) {
                let t = stamp.secs_f64();
                return Err(format!("no answer from the controller for 30 s at t = {t} s").into());
            }
            if last_sent.elapsed() > Duration::from_millis(100) {
                let _ = self.imu.publish(self.sent_imu.clone());
                let _ = self.target.publish(msg.clone());
                last_sent = Instant::now();
            }
        }
        Ok(None)
    }

    /// Real time: until `due` on the wall clock since `wall0`, takes the latest valid command
    /// into `commands`, and the controller's states (stamped `now_ns` in the bag) in the order
    /// they came.
    fn latest(
        &mut self,
        due: Duration,
        wall0: Instant,
        now_ns: u64,
        commands: &mut Vec<f64>,
    ) -> Result<Vec<ControllerState>, Box<dyn std::error::Error>> {
        let mut states = Vec::new();
        loop {
            let left = due.saturating_sub(wall0.elapsed());
            if left.is_zero() {
                return Ok(states);
            }
            dds::wait(&mut self.poll, &mut self.events, left)?;
            self.serve_params();
            while let Some(c) = dds::take_next(&self.commands, &mut self.undecodable) {
                self.log(|c| c.commands, now_ns, &c)?;
                if c.data.len() == commands.len() && c.data.iter().all(|v| v.is_finite()) {
                    *commands = c.data;
                }
            }
            while let Some(s) = dds::take_next(&self.state, &mut self.undecodable) {
                self.log(|c| c.state, now_ns, &s)?;
                states.push(s);
            }
        }
    }
}

/// Runs the node with command-line arguments `argv` (without the program name) until it
/// stops (SIGINT, SIGTERM, its duration, or the end of the scenario).
pub fn main(argv: &[String]) -> Result<(), Box<dyn std::error::Error>> {
    let Some(started) = runtime::start("sim_robot", &help(), argv, settings)? else {
        return Ok(());
    };
    let Started {
        args,
        settings: set,
        stop,
        mut node,
        ..
    } = started;
    let mut io = Io::new(&mut node, &args, &set)?;
    io.log.info(&format!(
        "sim_robot {}: {} hinges, {} target(s), {} for {} s; {}",
        args.fqn(),
        set.artifact.body.hinge_count(),
        set.scenario.targets.len(),
        if set.lockstep { "lockstep" } else { "real time" },
        set.duration,
        if dds::loopback_only() {
            "loopback only"
        } else {
            "all networks"
        },
    ));
    let wall0 = Instant::now();
    let out = run(&set, &mut io, &stop)?;
    let end = out.samples.last().expect("the first sample is always there");
    io.log.info(&format!(
        "sim_robot: ended at {:.2} s simulated ({:.1} s wall), core at ({:.3}, {:.3}) m, {} of {} targets reached; {} undecodable samples{}",
        end.time,
        wall0.elapsed().as_secs_f64(),
        end.position[0],
        end.position[1],
        out.reached.len(),
        set.scenario.targets.len(),
        io.undecodable,
        out.invalid
            .as_ref()
            .map(|w| format!("; INVALID: {w}"))
            .unwrap_or_default()
    ));
    io.bag.finish("sim_robot", &io.log)?;
    if let Some((path, file)) = &set.trajectory_out {
        use std::io::Write;
        let mut w = std::io::BufWriter::new(file);
        serde_json::to_writer(&mut w, &out)
            .map_err(std::io::Error::from)
            .and_then(|()| w.flush())
            .and_then(|()| std::fs::rename(format!("{path}.partial"), path))
            .map_err(|e| format!("trajectory_out {path}: {e}"))?;
    }
    Ok(())
}

/// The control loop: observe and publish, take the controller's commands (its answer in
/// lockstep, the latest in real time), step the physics, sample; until stopped, the duration
/// is over, the physics guard trips, or (with `stop_when_done`) every target is reached.
fn run(set: &Settings, io: &mut Io, stop: &AtomicBool) -> Result<Run, Box<dyn std::error::Error>> {
    let body = &set.artifact.body;
    let dt = set.physics.control_period;
    let mut episode = Episode::new(body, &set.scenario, &set.physics);
    let names: Vec<String> = (0..body.hinge_count()).map(robot::urdf::joint_name).collect();
    let (mut reached_seen, mut commands) = (0u32, vec![0.0; body.hinge_count()]);
    let mut undecodable = 0;
    let mut state_name = String::from("-");
    let mut out = Run {
        samples: vec![sample(episode.world(), &state_name, 0)],
        reached: Vec::new(),
        invalid: None,
        lockstep: set.lockstep,
    };
    let wall0 = Instant::now();
    for k in 0..(set.duration / dt).round() as u64 {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        let stamp = Time::from_nanos((k as f64 * dt * 1e9).round() as u64);
        let msg = io.publish(&mut episode, stamp, &names)?;
        let states = if set.lockstep {
            let Some(state) = io.answer(stop, &msg)? else {
                break;
            };
            commands.clone_from(&state.commands);
            vec![state]
        } else {
            let due = Duration::from_secs_f64((k + 1) as f64 * dt);
            let now_ns = (episode.world().time() * 1e9).round() as u64;
            io.latest(due, wall0, now_ns, &mut commands)?
        };
        for state in states {
            state_name = state.state;
            if state.targets_reached > reached_seen
                && let Some(t) = episode.reached()
            {
                out.reached.push(t);
                io.log.info(&format!(
                    "sim_robot: target {} reached at {t:.3} s",
                    out.reached.len()
                ));
            }
            reached_seen = reached_seen.max(state.targets_reached);
        }
        if let Some(why) = episode.advance(&commands) {
            let invalid = format!(
                "{why:?} at {:.3} s (a finer physics step may avoid it: -p physics_substeps:={})",
                episode.world().time(),
                2 * set.physics.steps_per_control
            );
            io.log.log(
                msgs::Log::ERROR,
                &format!("sim_robot: the physics guard tripped: {invalid}"),
            );
            out.invalid = Some(invalid);
            break;
        }
        out.samples
            .push(sample(episode.world(), &state_name, episode.target()));
        if (undecodable + 1..=io.undecodable).any(crate::log::worth_logging) {
            let n = io.undecodable;
            io.log.warn(&format!("sim_robot: {n} undecodable samples so far"));
        }
        undecodable = io.undecodable;
        if set.stop_when_done && episode.done() {
            break;
        }
    }
    Ok(out)
}

/// The world's sample after a control step.
fn sample(world: &RobotWorld, state: &str, target: usize) -> Sample {
    let (position, _) = world.core_pose();
    Sample {
        time: world.time(),
        position,
        yaw: world.forward_yaw(),
        state: state.to_string(),
        target,
    }
}
