//! `controller_node`: runs a robot artifact's multi-brain controller (paper Fig. 3) as a ROS 2
//! node.
//!
//! Subscribes `target` (`multibrain_msgs/msg/TargetObservation`) and, with `use_sim_time`,
//! `/clock` (`rosgraph_msgs/msg/Clock`); publishes `joint_commands`
//! (`std_msgs/msg/Float64MultiArray`, one position per hinge in the artifact's hinge order: the
//! ros2_control forward-command convention) and `controller_state`
//! (`multibrain_msgs/msg/ControllerState`) once per control step. All topics are remappable;
//! QoS reliable, volatile, keep last 10.
//!
//! Parameters: [`PARAMS`] (also `controller_node --help`).
//!
//! ```sh
//! controller_node --ros-args -p artifact:=robot.yaml -r joint_commands:=/forward_position_controller/commands
//! ```

use crate::dds;
use crate::log::Logger;
use crate::logic::{Logic, Step, TimeJumps};
use crate::param_server::ParamServer;
use crate::ros_args::{ParamKind, ParamSpec, Params, RosArgs};
use crate::runtime::{self, Recorder, Started};
use bags::{BagError, TopicId};
use msgs::dds::EndpointQos;
use msgs::{Clock, ControllerState, Float64MultiArray, Header, Imu, TargetObservation, Time};
use robot::artifact::Artifact;
use robot::controller::DecisionTree;
use ros2_client::{Publisher, Subscription};
use rustdds::mio1::{Events, Interest, Poll, Token};
use std::f64::consts::PI;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// What `controller_node` is, for `--help`.
pub const ABOUT: &str = "a robot artifact's multi-brain controller (paper Fig. 3) as a ROS 2 node";

/// Every parameter of `controller_node`.
pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "artifact",
        kind: ParamKind::Str(None),
        required: true,
        settable: false,
        description: "the robot artifact file",
    },
    crate::ros_args::CONTROL_RATE,
    ParamSpec {
        name: "use_sim_time",
        kind: ParamKind::Bool(false),
        required: false,
        settable: false,
        description: "step on /clock (rosgraph_msgs/msg/Clock) instead of the wall clock",
    },
    ParamSpec {
        name: "lockstep",
        kind: ParamKind::Bool(false),
        required: false,
        settable: false,
        description: "one step per observation with a new stamp, time from the stamp (deterministic runs against sim_robot)",
    },
    ParamSpec {
        name: "observation_timeout",
        kind: ParamKind::Float {
            default: 0.5,
            min: 0.0,
            max: 3600.0,
        },
        required: false,
        settable: true,
        description: "s; an older observation means no target, so the robot searches instead of chasing a stale one",
    },
    ParamSpec {
        name: "duration",
        kind: ParamKind::Float {
            default: 0.0,
            min: 0.0,
            max: 1e9,
        },
        required: false,
        settable: false,
        description: "s to run; 0 = until SIGINT",
    },
    ParamSpec {
        name: "peer_timeout",
        kind: ParamKind::Float {
            default: 60.0,
            min: 0.0,
            max: 86_400.0,
        },
        required: false,
        settable: false,
        description: "s; in lockstep, give up with an error after this long without an observation (0 = never)",
    },
    ParamSpec {
        name: "record",
        kind: ParamKind::Str(None),
        required: false,
        settable: false,
        description: "a new directory: a rosbag2 MCAP bag of every message received and sent, stamped with the node's time",
    },
];

/// `controller_node --help`: [`PARAMS`], then what the artifact's decision tree adds.
pub fn help() -> String {
    crate::ros_args::usage("controller_node", ABOUT, PARAMS)
        + "  decision_tree.EDGE.KIND  float, settable: each number of the artifact's decision tree, its default the artifact's value\n"
        + "                        (e.g. decision_tree.rotate_to_follow.angle_below; `ros2 param list` shows them all)\n"
}

/// The prefix of the parameters that are the artifact's decision-tree thresholds.
pub const TREE_PREFIX: &str = "decision_tree.";

/// [`PARAMS`] and a settable parameter `decision_tree.NAME` for each threshold of `tree`
/// ([`DecisionTree::thresholds`]), its default the tree's value. They are made once per run
/// and live as long as the process, so they are leaked to be `'static` like [`PARAMS`].
pub fn params_with_tree(tree: &DecisionTree) -> &'static [ParamSpec] {
    let mut specs = PARAMS.to_vec();
    for t in tree.thresholds() {
        let (unit, cap, when) = match t.kind {
            "angle_below" => ("rad", PI, "the target's |angle| is below this"),
            "angle_above" => ("rad", PI, "the target's |angle| is above this"),
            "distance_below" => ("m", 1000.0, "the target is closer than this"),
            "lost_for" => (
                "s",
                3600.0,
                "the target has been out of sight for longer than this",
            ),
            _ => ("s", 3600.0, "the state has lasted longer than this"),
        };
        let leak = |s: String| -> &'static str { Box::leak(s.into_boxed_str()) };
        specs.push(ParamSpec {
            name: leak(format!("{TREE_PREFIX}{}", t.name)),
            kind: ParamKind::Float {
                default: t.value,
                min: t.value.min(0.0),
                max: t.value.max(cap),
            },
            required: false,
            settable: true,
            description: leak(format!(
                "{unit}; the artifact's decision tree takes this edge when {when}"
            )),
        });
    }
    specs.leak()
}

/// `controller_node`'s parameters, read.
struct Settings {
    /// The artifact, its decision tree's thresholds as the parameters set them.
    artifact: Artifact,
    /// Every parameter, the tree's included ([`params_with_tree`]).
    specs: &'static [ParamSpec],
    dt: f64,
    use_sim_time: bool,
    lockstep: bool,
    observation_timeout: f64,
    duration: f64,
    peer_timeout: f64,
    record: Option<String>,
}

/// The parameters of `args`, with the artifact loaded.
fn settings(args: &RosArgs) -> Result<Settings, Box<dyn std::error::Error>> {
    let artifact_path = Params::new(args, PARAMS).string("artifact")?;
    let mut artifact = Artifact::load(std::path::Path::new(&artifact_path.expect("required")))?;
    let specs = params_with_tree(&artifact.controller.tree);
    let p = Params::new(args, specs);
    for spec in &specs[PARAMS.len()..] {
        let name = &spec.name[TREE_PREFIX.len()..];
        artifact.controller.tree.set_threshold(name, p.f64(spec.name)?);
    }
    let set = Settings {
        artifact,
        specs,
        dt: 1.0 / p.f64("control_rate")?,
        use_sim_time: p.bool("use_sim_time")?,
        lockstep: p.bool("lockstep")?,
        observation_timeout: p.f64("observation_timeout")?,
        duration: p.f64("duration")?,
        peer_timeout: p.f64("peer_timeout")?,
        record: p.string("record")?,
    };
    p.finish()?;
    Ok(set)
}

impl Settings {
    /// Whether the node's time is simulated (lockstep, use_sim_time) rather than the wall's.
    fn sim_time(&self) -> bool {
        self.use_sim_time || self.lockstep
    }
}

/// The bag's channels, by topic.
struct Channels {
    target: TopicId,
    imu: TopicId,
    clock: TopicId,
    commands: TopicId,
    state: TopicId,
}

/// The node's DDS endpoints, the wait on its readers, its bag and the bag's clock.
struct Io {
    commands: Publisher<Float64MultiArray>,
    state: Publisher<ControllerState>,
    target: Subscription<TargetObservation>,
    imu: Subscription<Imu>,
    clock: Subscription<Clock>,
    poll: Poll,
    events: Events,
    bag: Recorder<Channels>,
    /// Added to the node's time for the bag's stamps: 0 with simulated time, else the Unix
    /// time (s) at the start.
    epoch: f64,
    log: Logger,
    params: ParamServer,
    /// The state, targets reached and inputs ignored at the last step, to log what changed.
    last: (String, u32, u64),
}

impl Io {
    fn new(
        node: &mut ros2_client::Node,
        args: &RosArgs,
        set: &Settings,
    ) -> Result<Self, Box<dyn std::error::Error>> {
        let qos = dds::reliable(10);
        let mut target = dds::subscription(node, &args.resolve("target"), &qos)?;
        let mut imu = dds::subscription(node, &args.resolve("imu"), &qos)?;
        let mut clock = dds::subscription(node, &args.resolve("/clock"), &qos)?;
        let bag = Recorder::open(
            set.record.as_deref(),
            args,
            &[
                ("target", &msgs::TARGET_OBSERVATION, EndpointQos::DEFAULT),
                ("imu", &msgs::IMU, EndpointQos::DEFAULT),
                ("/clock", &msgs::CLOCK, EndpointQos::DEFAULT),
                ("joint_commands", &msgs::FLOAT64_MULTI_ARRAY, EndpointQos::DEFAULT),
                ("controller_state", &msgs::CONTROLLER_STATE, EndpointQos::DEFAULT),
            ],
            |[target, imu, clock, commands, state]| Channels {
                target,
                imu,
                clock,
                commands,
                state,
            },
        )?;
        // What wakes the node: in lockstep each observation and orientation (a step waits
        // for them); with simulated time each clock message (the ticks follow it); on the
        // wall's time only the ticks, which take what came since. Every reader is drained
        // at each wake whatever woke it, so nothing waits for a wake of its own.
        let poll = Poll::new()?;
        if set.lockstep {
            poll.registry()
                .register(&mut target, Token(1), Interest::READABLE)?;
            poll.registry().register(&mut imu, Token(3), Interest::READABLE)?;
        }
        if set.sim_time() {
            poll.registry()
                .register(&mut clock, Token(2), Interest::READABLE)?;
        }
        let mut params = ParamServer::new(node, args, set.specs)?;
        params.register(&poll, 4)?;
        let unix = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0.0, |d| d.as_secs_f64());
        Ok(Io {
            commands: dds::publisher(node, &args.resolve("joint_commands"), &qos)?,
            state: dds::publisher(node, &args.resolve("controller_state"), &qos)?,
            target,
            imu,
            clock,
            poll,
            events: Events::with_capacity(16),
            bag,
            epoch: if set.sim_time() { 0.0 } else { unix },
            log: Logger::new(node, args)?,
            params,
            last: ("-".into(), 0, 0),
        })
    }

    /// Writes `msg` on the channel `ch` picks, stamped with the node's time `t` (s), when
    /// recording.
    fn log<T: msgs::RosMessage>(
        &mut self,
        ch: fn(&Channels) -> TopicId,
        t: f64,
        msg: &T,
    ) -> Result<(), BagError> {
        let t_ns = ((self.epoch + t) * 1e9).round() as u64;
        self.bag.log(ch, t_ns, msg)
    }

    /// Takes every orientation received on `imu` (recorded at `t`, or at its own stamp when
    /// `t` is `None`) into `logic`; the stamp of the last one kept.
    fn orient(&mut self, logic: &mut Logic, t: Option<f64>) -> Result<Option<Time>, BagError> {
        let mut last = None;
        while let Some(m) = dds::take_next(&self.imu, &mut logic.undecodable) {
            let stamp = m.header.stamp;
            self.log(|ch| ch.imu, t.unwrap_or(stamp.secs_f64()), &m)?;
            let q = m.orientation;
            if logic.orient([q.x, q.y, q.z, q.w]) {
                last = Some(stamp);
            }
        }
        Ok(last)
    }

    /// Publishes (and records at `t`) a control step's commands and state, stamped `stamp`.
    fn publish(
        &mut self,
        step: &Step,
        stamp: Time,
        logic: &Logic,
        t: f64,
    ) -> Result<(Float64MultiArray, ControllerState), BagError> {
        let cmd = Float64MultiArray {
            data: step.commands.clone(),
            ..Default::default()
        };
        let state = ControllerState {
            header: Header {
                stamp,
                frame_id: String::new(),
            },
            state: step.state.clone(),
            targets_reached: logic.reached,
            ignored_inputs: logic.ignored + logic.undecodable,
            commands: step.commands.clone(),
        };
        let _ = self.commands.publish(cmd.clone());
        let _ = self.state.publish(state.clone());
        self.log(|c| c.commands, t, &cmd)?;
        self.log(|c| c.state, t, &state)?;
        self.report(logic, &step.state, t);
        Ok((cmd, state))
    }

    /// Answers the parameter services when a request woke the node; a set of `observation_timeout` or of a decision-tree
    /// threshold takes effect at once.
    fn serve_params(&mut self, logic: &mut Logic) {
        let log = &self.log;
        self.params.serve(&self.events, &mut |name, v| {
            let t = v.as_f64().unwrap_or(f64::NAN);
            let set = match name.strip_prefix(TREE_PREFIX) {
                _ if name == "observation_timeout" => {
                    logic.timeout = t;
                    true
                }
                Some(edge) => logic.set_threshold(edge, t),
                None => false,
            };
            if !set {
                return Err(format!("`{name}` cannot change while the node runs"));
            }
            log.info(&format!("controller_node: {name} set to {t}"));
            Ok(())
        });
        for line in self.params.take_refusals() {
            self.log.warn(&format!("controller_node: {line}"));
        }
    }

    /// Logs what changed since the last step at `t`: a brain switch, a target reached, inputs
    /// ignored (the 1st, 10th, 100th, ...).
    fn report(&mut self, logic: &Logic, state: &str, t: f64) {
        let ignored = logic.ignored + logic.undecodable;
        if state != self.last.0 {
            self.log.info(&format!(
                "controller_node: {} -> {state} at {t:.3} s",
                self.last.0
            ));
        }
        if logic.reached > self.last.1 {
            let n = logic.reached;
            self.log
                .info(&format!("controller_node: target {n} reached at {t:.3} s"));
        }
        if (self.last.2 + 1..=ignored).any(crate::log::worth_logging) {
            self.log.warn(&format!(
                "controller_node: {ignored} inputs ignored so far ({} invalid, {} undecodable)",
                logic.ignored, logic.undecodable
            ));
        }
        self.last = (state.to_string(), logic.reached, ignored);
    }
}

/// Runs the node with command-line arguments `argv` (without the program name) until it
/// stops (SIGINT, SIGTERM, its duration, or the end of the scenario).
pub fn main(argv: &[String]) -> Result<(), Box<dyn std::error::Error>> {
    let Some(started) = runtime::start("controller_node", &help(), argv, settings)? else {
        return Ok(());
    };
    let Started {
        args,
        settings: set,
        stop,
        mut node,
        ..
    } = started;
    let mut logic = Logic::new(&set.artifact, set.observation_timeout)?;
    let mut io = Io::new(&mut node, &args, &set)?;
    io.log.info(&format!(
        "controller_node {}: {} hinges, brains {:?}, {} at {} Hz{}; domain {}, {}",
        args.fqn(),
        set.artifact.body.hinge_count(),
        set.artifact.controller.brains.keys().collect::<Vec<_>>(),
        match (set.lockstep, set.use_sim_time) {
            (true, _) => "lockstep",
            (false, true) => "sim time",
            (false, false) => "wall time",
        },
        1.0 / set.dt,
        if set.duration > 0.0 {
            format!(" for {} s", set.duration)
        } else {
            String::new()
        },
        dds::domain_id()?,
        if dds::loopback_only() {
            "loopback only"
        } else {
            "all networks"
        },
    ));
    let steps = if set.lockstep {
        lockstep(&set, &mut io, &mut logic, &stop, &args.resolve("target"))?
    } else {
        timer(&set, &mut io, &mut logic, &stop)?
    };
    // Leave the robot at neutral, said a few times so that a reliable reader surely has it.
    let neutral = Float64MultiArray {
        data: logic.neutral(),
        ..Default::default()
    };
    for _ in 0..3 {
        let _ = io.commands.publish(neutral.clone());
        std::thread::sleep(Duration::from_millis(20));
    }
    io.bag.finish("controller_node", &io.log)?;
    io.log.info(&format!(
        "controller_node: stopped after {steps} steps; {} targets reached; {} observations ignored ({} invalid, {} undecodable); {} time jumps; hinges set to neutral",
        logic.reached,
        logic.ignored + logic.undecodable,
        logic.ignored,
        logic.undecodable,
        logic.jumps.count
    ));
    // Give /rosout's readers a moment to take the last lines before the writer goes.
    std::thread::sleep(Duration::from_millis(50));
    Ok(())
}

/// Lockstep: one control step per observation with a new stamp, at the stamp's time, until
/// stopped or the duration is over; an error after `peer_timeout` without an observation on
/// `topic`. The steps made.
fn lockstep(
    set: &Settings,
    io: &mut Io,
    logic: &mut Logic,
    stop: &AtomicBool,
    topic: &str,
) -> Result<u64, Box<dyn std::error::Error>> {
    let (mut sim_now, mut steps) = (0.0, 0u64);
    let mut last_sent: Option<(Float64MultiArray, ControllerState)> = None;
    // The stamp of the latest orientation taken, and an observation waiting for its own.
    let (mut oriented, mut pending) = (None::<Time>, None::<TargetObservation>);
    let mut heard = Instant::now(); // the last observation
    while !stop.load(Ordering::Relaxed) {
        if set.duration > 0.0 && (sim_now >= set.duration || steps as f64 * set.dt >= set.duration) {
            break;
        }
        dds::wait(&mut io.poll, &mut io.events, Duration::from_millis(50))?;
        io.serve_params(logic);
        if set.peer_timeout > 0.0 && heard.elapsed().as_secs_f64() > set.peer_timeout {
            let domain = dds::domain_id()?;
            return Err(match pending {
                // Observations came; the orientation of the step the tree waits for did not.
                Some(_) => format!(
                    "lockstep: an observation has waited {} s for its step's orientation on imu \
                     (after {steps} steps): the tree reads the tilt, so in lockstep it steps on both; \
                     does the simulator on domain {domain} publish imu (sim_robot does)?",
                    set.peer_timeout
                ),
                None => format!(
                    "lockstep: no observation on {topic} for {} s (after {steps} steps); is sim_robot running on domain {domain}?",
                    set.peer_timeout
                ),
            }
            .into());
        }
        while let Some(c) = dds::take_next(&io.clock, &mut logic.undecodable) {
            io.log(|ch| ch.clock, c.clock.secs_f64(), &c)?;
        }
        if let Some(stamp) = io.orient(logic, None)? {
            oriented = Some(stamp);
        }
        loop {
            let obs = match pending.take() {
                Some(obs) => obs,
                None => {
                    let Some(obs) = dds::take_next(&io.target, &mut logic.undecodable) else {
                        break;
                    };
                    heard = Instant::now();
                    io.log(|ch| ch.target, obs.header.stamp.secs_f64(), &obs)?;
                    obs
                }
            };
            let stamp = obs.header.stamp;
            // A tree that reads the tilt steps on this step's orientation, which the simulator
            // sends before the observation but DDS may deliver after it.
            if logic.reads_tilt() && oriented != Some(stamp) {
                pending = Some(obs);
                break;
            }
            if let Some((cmd, state)) = &last_sent
                && stamp == state.header.stamp
            {
                // A repeat of an observation already answered: answer again (the first
                // answer may have gone out before the simulator's reader matched).
                let _ = io.commands.publish(cmd.clone());
                let _ = io.state.publish(state.clone());
                continue;
            }
            let t = stamp.secs_f64();
            if let Some(from) = logic.jumps.seen(t) {
                io.log.warn(&TimeJumps::line(from, t));
            }
            logic.observe(obs, t);
            let step = logic.step(t, set.dt);
            last_sent = Some(io.publish(&step, stamp, logic, t)?);
            sim_now = t;
            steps += 1;
        }
    }
    Ok(steps)
}

/// A timer: a control step every period of the wall clock, or of `/clock` with
/// `use_sim_time` (none before the first clock message), on the latest observation; until
/// stopped or the duration is over. The steps made.
fn timer(
    set: &Settings,
    io: &mut Io,
    logic: &mut Logic,
    stop: &AtomicBool,
) -> Result<u64, Box<dyn std::error::Error>> {
    let wall0 = Instant::now();
    let (mut sim_now, mut next_tick, mut steps) = (None::<f64>, 0.0, 0u64);
    let now = |sim_now: Option<f64>| match set.use_sim_time {
        true => sim_now.unwrap_or(0.0),
        false => wall0.elapsed().as_secs_f64(),
    };
    while !stop.load(Ordering::Relaxed) {
        let t = now(sim_now);
        if set.duration > 0.0 && t >= set.duration {
            break;
        }
        let wait = Duration::from_secs_f64((next_tick - t).clamp(0.0, 0.05));
        dds::wait(&mut io.poll, &mut io.events, wait)?;
        io.serve_params(logic);
        while let Some(c) = dds::take_next(&io.clock, &mut logic.undecodable) {
            if set.use_sim_time {
                let t = c.clock.secs_f64();
                sim_now = Some(t);
                if let Some(from) = logic.jumps.seen(t) {
                    io.log.warn(&TimeJumps::line(from, t));
                    next_tick = next_tick.min(t); // back: the period starts again here
                }
            }
            let at = if set.use_sim_time {
                c.clock.secs_f64()
            } else {
                wall0.elapsed().as_secs_f64()
            };
            io.log(|ch| ch.clock, at, &c)?;
        }
        while let Some(obs) = dds::take_next(&io.target, &mut logic.undecodable) {
            io.log(|ch| ch.target, t, &obs)?;
            logic.observe(obs, t);
        }
        io.orient(logic, Some(t))?;
        let t = now(sim_now);
        if (!set.use_sim_time || sim_now.is_some()) && t >= next_tick {
            let step = logic.step(t, set.dt);
            io.publish(&step, Time::from_secs_f64(t), logic, t)?;
            steps += 1;
            next_tick += set.dt;
            if next_tick < t {
                next_tick = t + set.dt; // fell behind: skip rather than burst
            }
        }
    }
    Ok(steps)
}
