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
use crate::logic::Logic;
use crate::ros_args::{ParamKind, ParamSpec, Params, RosArgs};
use msgs::{Clock, ControllerState, Float64MultiArray, Header, TargetObservation, Time};
use robot::artifact::Artifact;
use rustdds::mio1::{Events, Interest, Poll, Token};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// What `controller_node` is, for `--help`.
pub const ABOUT: &str = "a robot artifact's multi-brain controller (paper Fig. 3) as a ROS 2 node";

/// Every parameter of `controller_node`.
pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "artifact",
        kind: ParamKind::Str(None),
        required: true,
        description: "the robot artifact file",
    },
    crate::ros_args::CONTROL_RATE,
    ParamSpec {
        name: "use_sim_time",
        kind: ParamKind::Bool(false),
        required: false,
        description: "step on /clock (rosgraph_msgs/msg/Clock) instead of the wall clock",
    },
    ParamSpec {
        name: "lockstep",
        kind: ParamKind::Bool(false),
        required: false,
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
        description: "s; in lockstep, give up with an error after this long without an observation (0 = never)",
    },
    ParamSpec {
        name: "record",
        kind: ParamKind::Str(None),
        required: false,
        description: "a new directory: a rosbag2 MCAP bag of every message received and sent, stamped with the node's time",
    },
];

/// Runs the node with command-line arguments `argv` (without the program name) until it
/// stops (SIGINT, SIGTERM, its duration, or the end of the scenario).
pub fn main(argv: &[String]) -> Result<(), Box<dyn std::error::Error>> {
    if crate::ros_args::wants_help(argv) {
        print!("{}", crate::ros_args::usage("controller_node", ABOUT, PARAMS));
        return Ok(());
    }
    let args = RosArgs::parse("controller_node", argv)?;
    let p = Params::new(&args, PARAMS);
    let artifact_path = p.string("artifact")?.expect("a required parameter");
    let rate = p.f64("control_rate")?;
    let use_sim_time = p.bool("use_sim_time")?;
    let lockstep = p.bool("lockstep")?;
    let timeout = p.f64("observation_timeout")?;
    let duration = p.f64("duration")?;
    let peer_timeout = p.f64("peer_timeout")?;
    let record_dir = p.string("record")?;
    p.finish()?;
    let artifact = Artifact::load(std::path::Path::new(&artifact_path))?;
    let mut logic = Logic::new(&artifact, timeout)?;
    let dt = 1.0 / rate;

    let stop = crate::stop_flag()?;

    let ctx = dds::context()?;
    let mut node = dds::node(&ctx, &args)?;
    let qos = dds::reliable(10);
    let cmd_pub = dds::publisher::<Float64MultiArray>(&mut node, &args.resolve("joint_commands"), &qos)?;
    let state_pub = dds::publisher::<ControllerState>(&mut node, &args.resolve("controller_state"), &qos)?;
    let mut target_sub = dds::subscription::<TargetObservation>(&mut node, &args.resolve("target"), &qos)?;
    let mut clock_sub = dds::subscription::<Clock>(&mut node, &args.resolve("/clock"), &qos)?;
    let mut bag = crate::open_bag(
        record_dir.as_deref(),
        &args,
        &[
            ("target", &msgs::TARGET_OBSERVATION),
            ("/clock", &msgs::CLOCK),
            ("joint_commands", &msgs::FLOAT64_MULTI_ARRAY),
            ("controller_state", &msgs::CONTROLLER_STATE),
        ],
    )?;
    // The node's time in ns: simulated (lockstep, use_sim_time) or since the Unix epoch.
    let epoch = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64());
    let stamp_ns = |t: f64| {
        let t = if use_sim_time || lockstep { t } else { epoch + t };
        (t * 1e9).round() as u64
    };
    let mut poll = Poll::new()?;
    poll.registry()
        .register(&mut target_sub, Token(1), Interest::READABLE)?;
    poll.registry()
        .register(&mut clock_sub, Token(2), Interest::READABLE)?;
    let mut events = Events::with_capacity(16);

    eprintln!(
        "controller_node {}: {} hinges, brains {:?}, {} at {rate} Hz{}; domain {}, {}",
        args.fqn(),
        artifact.body.hinge_count(),
        artifact.controller.brains.keys().collect::<Vec<_>>(),
        if lockstep {
            "lockstep"
        } else if use_sim_time {
            "sim time"
        } else {
            "wall time"
        },
        if duration > 0.0 {
            format!(" for {duration} s")
        } else {
            String::new()
        },
        dds::domain_id()?,
        if dds::loopback_only() {
            "loopback only"
        } else {
            "all networks"
        },
    );

    let wall0 = Instant::now();
    let mut sim_now: Option<f64> = None;
    let mut last_stamp: Option<Time> = None;
    let mut last_sent: Option<(Float64MultiArray, ControllerState)> = None;
    let mut next_tick = 0.0;
    let mut steps: u64 = 0;
    let mut heard = Instant::now(); // the last observation (lockstep's peer timeout)
    let publish = |step: &crate::logic::Step, stamp: Time, logic: &Logic| {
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
            ignored_inputs: logic.ignored,
            commands: step.commands.clone(),
        };
        let _ = cmd_pub.publish(cmd.clone());
        let _ = state_pub.publish(state.clone());
        (cmd, state)
    };
    while !stop.load(Ordering::Relaxed) {
        let wall = wall0.elapsed().as_secs_f64();
        let now = if use_sim_time || lockstep {
            sim_now.unwrap_or(0.0)
        } else {
            wall
        };
        if duration > 0.0 && (now >= duration || (lockstep && steps as f64 * dt >= duration)) {
            break;
        }
        let wait = if lockstep {
            Duration::from_millis(50)
        } else {
            Duration::from_secs_f64((next_tick - now).clamp(0.0, 0.05))
        };
        dds::wait(&mut poll, &mut events, wait)?;
        if lockstep && peer_timeout > 0.0 && heard.elapsed().as_secs_f64() > peer_timeout {
            return Err(format!(
                "lockstep: no observation on {} for {peer_timeout} s (after {steps} steps); is sim_robot running on domain {}?",
                args.resolve("target"),
                dds::domain_id()?
            )
            .into());
        }
        while let Ok(Some((c, _))) = clock_sub.take() {
            if use_sim_time && !lockstep {
                sim_now = Some(c.clock.secs_f64());
            }
            if let Some((w, ids)) = &mut bag {
                let t = stamp_ns(if use_sim_time || lockstep {
                    c.clock.secs_f64()
                } else {
                    wall0.elapsed().as_secs_f64()
                });
                w.write(ids[1], t, t, &c)?;
            }
        }
        while let Ok(Some((obs, _))) = target_sub.take() {
            heard = Instant::now();
            if let Some((w, ids)) = &mut bag {
                let t = stamp_ns(if lockstep {
                    obs.header.stamp.secs_f64()
                } else {
                    now
                });
                w.write(ids[0], t, t, &obs)?;
            }
            if lockstep {
                let stamp = obs.header.stamp;
                if last_stamp.is_some_and(|l| stamp <= l) {
                    // A repeat of an observation already answered: answer again (the first
                    // answer may have gone out before the simulator's reader matched).
                    if let Some((cmd, state)) = &last_sent
                        && state.header.stamp == stamp
                    {
                        let _ = cmd_pub.publish(cmd.clone());
                        let _ = state_pub.publish(state.clone());
                    }
                    continue;
                }
                let t = stamp.secs_f64();
                logic.observe(obs, t);
                let step = logic.step(t, dt);
                let sent = publish(&step, stamp, &logic);
                if let Some((w, ids)) = &mut bag {
                    let t = stamp_ns(t);
                    w.write(ids[2], t, t, &sent.0)?;
                    w.write(ids[3], t, t, &sent.1)?;
                }
                last_sent = Some(sent);
                last_stamp = Some(stamp);
                sim_now = Some(t);
                steps += 1;
            } else {
                logic.observe(obs, now);
            }
        }
        if !lockstep {
            let now = if use_sim_time {
                sim_now.unwrap_or(0.0)
            } else {
                wall0.elapsed().as_secs_f64()
            };
            if (!use_sim_time || sim_now.is_some()) && now >= next_tick {
                let step = logic.step(now, dt);
                let (cmd, state) = publish(&step, Time::from_secs_f64(now), &logic);
                if let Some((w, ids)) = &mut bag {
                    let t = stamp_ns(now);
                    w.write(ids[2], t, t, &cmd)?;
                    w.write(ids[3], t, t, &state)?;
                }
                steps += 1;
                next_tick += dt;
                if next_tick < now {
                    next_tick = now + dt; // fell behind: skip rather than burst
                }
            }
        }
    }
    // Leave the robot at neutral, said a few times so that a reliable reader surely has it.
    let neutral = Float64MultiArray {
        data: logic.neutral(),
        ..Default::default()
    };
    for _ in 0..3 {
        let _ = cmd_pub.publish(neutral.clone());
        std::thread::sleep(Duration::from_millis(20));
    }
    if let Some((w, _)) = bag {
        let info = w.finish()?;
        eprintln!(
            "controller_node: recorded {} messages into {}",
            info.message_count,
            record_dir.as_deref().unwrap_or_default()
        );
    }
    eprintln!(
        "controller_node: stopped after {steps} steps; {} targets reached; {} observations ignored; hinges set to neutral",
        logic.reached, logic.ignored
    );
    Ok(())
}
