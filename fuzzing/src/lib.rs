//! Every parser that a user or a peer can feed, behind one entry point, [`feed`]: parameter,
//! body, artifact and scenario YAML, ROS arguments and parameter files, MCAP bags and their
//! `metadata.yaml`, CDR samples of every message type, topic remaps, and the time stamps a
//! peer sends the controller. Each call parses one input and
//! throws the result away; the contract is only that it returns, without a panic, soon.
//!
//! The fuzzer (`fuzz/`, run by `tools/fuzz.sh`) calls [`feed`] on generated inputs; the tests
//! replay the worst inputs it and earlier bug reports found (`fuzzing/regressions/`).

use controller_node::ros_args::{ParamKind, ParamSpec, Params, RosArgs};
use std::path::PathBuf;

/// What an input is parsed as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// An experiment parameter file (`trainer run --params`).
    Params,
    /// A body file (`params/bodies/`).
    Body,
    /// A robot artifact (`robot.yaml`).
    Artifact,
    /// A scenario file (`--scenario FILE`).
    Scenario,
    /// A node's command line (arguments separated by NUL bytes), read as both nodes' parameters.
    RosArgs,
    /// A ROS parameter file (`--params-file`), read as both nodes' parameters.
    RosParamsFile,
    /// The MCAP file of a bag, read as `bag info`, `bag play` and `bag reindex` read it.
    Bag,
    /// A bag's `metadata.yaml`.
    BagMetadata,
    /// A CDR sample; its first byte picks the message type.
    Cdr,
    /// Lines of `FROM:=TO`, each read as `bag play --remap` and as `controller_node -r` read it.
    Remap,
    /// Time stamps as the controller gets them: 9 bytes each (what carries it, then seconds
    /// and nanoseconds as in `builtin_interfaces/Time`), each taken and stepped on.
    Stamps,
}

impl Target {
    /// Every target (`fuzz/fuzz_targets/` has one libFuzzer target of each name).
    pub const ALL: [Target; 11] = [
        Target::Params,
        Target::Body,
        Target::Artifact,
        Target::Scenario,
        Target::RosArgs,
        Target::RosParamsFile,
        Target::Bag,
        Target::BagMetadata,
        Target::Cdr,
        Target::Remap,
        Target::Stamps,
    ];

    /// The target's name: its fuzz target in `fuzz/` and its folder of saved inputs.
    pub fn name(self) -> &'static str {
        match self {
            Target::Params => "params",
            Target::Body => "body",
            Target::Artifact => "artifact",
            Target::Scenario => "scenario",
            Target::RosArgs => "ros_args",
            Target::RosParamsFile => "ros_params_file",
            Target::Bag => "bag",
            Target::BagMetadata => "bag_metadata",
            Target::Cdr => "cdr",
            Target::Remap => "remap",
            Target::Stamps => "stamps",
        }
    }
}

/// Parses `data` as `target`: whether it was accepted (the fuzzer only asks that this returns).
pub fn feed(target: Target, data: &[u8]) -> bool {
    match target {
        Target::Bag => return bag(data),
        Target::Cdr => return cdr(data),
        Target::Stamps => return stamps(data),
        _ => {}
    }
    // The programs read text files as UTF-8 and refuse others before parsing.
    let Ok(text) = std::str::from_utf8(data) else {
        return false;
    };
    match target {
        Target::Params => trainer::params::ExperimentParams::from_yaml(text).is_ok(),
        Target::Body => robot::body::Body::from_yaml(text).is_ok(),
        Target::Artifact => robot::artifact::Artifact::from_yaml(text).is_ok(),
        Target::Scenario => robot::scenario::Scenario::from_yaml(text).is_ok(),
        Target::RosArgs => {
            let args: Vec<String> = text.split('\0').map(String::from).collect();
            RosArgs::parse("controller_node", &args).is_ok_and(|a| read_params(&a))
        }
        Target::RosParamsFile => {
            let mut a = RosArgs::parse("controller_node", &[]).expect("no arguments parse");
            a.load_params_text("fuzz.yaml", text).is_ok() && read_params(&a)
        }
        Target::BagMetadata => bags::BagInfo::parse(std::path::Path::new("metadata.yaml"), text).is_ok(),
        Target::Remap => text.lines().all(remap),
        Target::Bag | Target::Cdr | Target::Stamps => unreachable!("read as bytes above"),
    }
}

/// Reads every parameter that `sim_robot` and then the controller declare, by kind, and checks
/// for unknown ones: whether the controller's all read (`sim_robot`'s are read for the
/// parsing, and refuse the controller's own parameters as unknown).
fn read_params(a: &RosArgs) -> bool {
    read_all(a, controller_node::sim::PARAMS);
    read_all(a, controller_node::controller::PARAMS)
}

/// Whether every parameter of `specs` reads from `a` and `a` has no other.
fn read_all(a: &RosArgs, specs: &'static [ParamSpec]) -> bool {
    let p = Params::new(a, specs);
    let all = specs.iter().all(|spec| read_param(&p, spec));
    p.finish().is_ok() && all
}

fn read_param(p: &Params, spec: &ParamSpec) -> bool {
    match spec.kind {
        ParamKind::Bool(_) => p.bool(spec.name).is_ok(),
        ParamKind::Float { .. } => p.f64(spec.name).is_ok(),
        ParamKind::Int { .. } => p.int(spec.name).is_ok(),
        ParamKind::Str(_) => p.string(spec.name).is_ok(),
    }
}

/// Whether both programs that remap accept `line`: `bag play --remap` and the node's `-r`
/// (then resolving its own topics through it).
fn remap(line: &str) -> bool {
    let bag = bags::play::parse_remap(line).is_ok();
    let args = ["--ros-args".to_string(), "-r".into(), line.into()];
    let node = RosArgs::parse("controller_node", &args).is_ok_and(|a| {
        ["target", "imu", "/clock", "joint_commands", "controller_state"]
            .iter()
            .all(|t| controller_node::dds::topic_name(&a.resolve(t)).is_ok())
    });
    bag && node
}

/// The controller of the quick robot, loaded once.
fn logic() -> controller_node::logic::Logic {
    static ARTIFACT: std::sync::OnceLock<robot::artifact::Artifact> = std::sync::OnceLock::new();
    let a = ARTIFACT.get_or_init(|| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../params/robots/quick.yaml");
        robot::artifact::Artifact::load(std::path::Path::new(path)).expect("the quick robot loads")
    });
    controller_node::logic::Logic::new(a, 0.5).expect("its controller builds")
}

/// Feeds the stamps of `data` to a fresh controller as the node does in lockstep: each one
/// seen by its time-jump check, then an observation (visible, 0.2 rad, 2 m), an orientation
/// or nothing (by its first byte), then a step at that time: whether none was a jump.
fn stamps(data: &[u8]) -> bool {
    let mut l = logic();
    for c in data.chunks_exact(9) {
        let sec = i32::from_le_bytes([c[1], c[2], c[3], c[4]]);
        let nanosec = u32::from_le_bytes([c[5], c[6], c[7], c[8]]);
        let stamp = msgs::Time { sec, nanosec };
        let t = stamp.secs_f64();
        l.jumps.seen(t);
        match c[0] % 3 {
            0 => drop(l.observe(
                msgs::TargetObservation {
                    header: msgs::Header {
                        stamp,
                        frame_id: String::new(),
                    },
                    visible: true,
                    angle: 0.2,
                    distance: 2.0,
                    all_reached: false,
                },
                t,
            )),
            1 => drop(l.orient([0.0, 0.0, (t.sin() * 0.5).clamp(-1.0, 1.0), 1.0])),
            _ => {}
        }
        let _ = l.step(t, 1.0 / 60.0);
    }
    l.jumps.count == 0
}

/// The `metadata.yaml` of a bag of one file.
const METADATA: &str = "rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration: { nanoseconds: 0 }
  starting_time: { nanoseconds_since_epoch: 0 }
  message_count: 0
  topics_with_message_count: []
  compression_format: ''
  compression_mode: ''
  relative_file_paths: [fuzz.mcap]
  files: []
";

/// Reads `mcap` as `bag info` reads each file of a bag: whether it read whole.
fn bag(mcap: &[u8]) -> bool {
    bags::read_mcap(std::path::Path::new("fuzz.mcap"), mcap)
        .1
        .is_none()
}

/// A valid MCAP file of two messages, written by the bag writer.
fn small_mcap() -> Vec<u8> {
    let dir = std::env::temp_dir().join(format!("multibrain_fuzz_seed_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut w = bags::BagWriter::create(&dir).expect("a bag in the temporary directory");
    let topic = w.add_topic("/clock", &msgs::CLOCK).expect("a topic");
    for s in 0..2 {
        let clock = msgs::Clock {
            clock: msgs::Time { sec: s, nanosec: 0 },
        };
        let t = s as u64 * 1_000_000_000;
        w.write(topic, t, t, &clock).expect("a message");
    }
    let info = w.finish().expect("the bag closes");
    let bytes = std::fs::read(dir.join(&info.files()[0])).expect("the bag's file");
    let _ = std::fs::remove_dir_all(&dir);
    bytes
}

/// Whether `bytes` decode as a `T`.
fn decodes<T: msgs::RosMessage>(bytes: &[u8]) -> bool {
    msgs::decode::<T>(bytes).is_ok()
}

/// Every message type, by the byte that picks it in a [`Target::Cdr`] input.
const DECODERS: [fn(&[u8]) -> bool; 27] = [
    decodes::<msgs::Time>,
    decodes::<msgs::Header>,
    decodes::<msgs::Float64Msg>,
    decodes::<msgs::StringMsg>,
    decodes::<msgs::MultiArrayDimension>,
    decodes::<msgs::MultiArrayLayout>,
    decodes::<msgs::Float64MultiArray>,
    decodes::<msgs::JointState>,
    decodes::<msgs::Clock>,
    decodes::<msgs::Point>,
    decodes::<msgs::Quaternion>,
    decodes::<msgs::Pose>,
    decodes::<msgs::PoseStamped>,
    decodes::<msgs::TargetObservation>,
    decodes::<msgs::ControllerState>,
    decodes::<msgs::Duration>,
    decodes::<msgs::Vector3>,
    decodes::<msgs::Transform>,
    decodes::<msgs::TransformStamped>,
    decodes::<msgs::TfMessage>,
    decodes::<msgs::ColorRgba>,
    decodes::<msgs::CompressedImage>,
    decodes::<msgs::UvCoordinate>,
    decodes::<msgs::MeshFile>,
    decodes::<msgs::Marker>,
    decodes::<msgs::MarkerArray>,
    decodes::<msgs::Log>,
];

/// Decodes `data[1..]` as the message type `data[0]` picks ([`DECODERS`]): whether it decoded.
fn cdr(data: &[u8]) -> bool {
    let Some((&which, bytes)) = data.split_first() else {
        return false;
    };
    DECODERS[which as usize % DECODERS.len()](bytes)
}

/// Valid inputs of `target` to start the fuzzer from: the committed files of that kind and a
/// few made here. Each has a name (for the corpus folder) and is accepted by [`feed`].
pub fn seeds(target: Target) -> Vec<(String, Vec<u8>)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let files = |dirs: &[&str]| -> Vec<(String, Vec<u8>)> {
        let mut out = Vec::new();
        for d in dirs {
            let Ok(entries) = std::fs::read_dir(root.join(d)) else {
                continue;
            };
            let mut paths: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
            paths.sort();
            for p in paths
                .into_iter()
                .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
            {
                let name = format!(
                    "{}_{}",
                    d.replace('/', "_"),
                    p.file_name().unwrap().to_string_lossy()
                );
                out.push((name, std::fs::read(&p).expect("a committed file reads")));
            }
        }
        out
    };
    let text = |name: &str, t: String| vec![(name.to_string(), t.into_bytes())];
    match target {
        Target::Params => {
            let mut v = files(&["params"]);
            v.retain(|(name, _)| name != "params_controller_node.yaml"); // a ROS parameter file
            v
        }
        Target::Body => files(&["params/bodies"]),
        Target::Artifact => files(&["params/robots", "params/robots/paper"]),
        Target::Scenario => {
            let yaml = |s| serde_yaml::to_string(&s).expect("a scenario serialises");
            let mut v = text("one.yaml", yaml(robot::scenario::Scenario::one_target()));
            v.extend(text("two.yaml", yaml(robot::scenario::Scenario::two_targets())));
            v
        }
        Target::RosArgs => [
            "--ros-args\0-p\0artifact:=robot.yaml\0-p\0control_rate:=30.0",
            "--ros-args\0-r\0__node:=ctl\0-r\0__ns:=/a\0-p\0artifact:=r.yaml\0-p\0lockstep:=true",
            "--ros-args\0-p\0artifact:=r\0-r\0target:=/t\0--log-level\0info",
        ]
        .iter()
        .enumerate()
        .map(|(i, a)| (format!("args_{i}"), a.as_bytes().to_vec()))
        .collect(),
        Target::RosParamsFile => {
            let mut v = files(&["params"]);
            v.retain(|(name, _)| name == "params_controller_node.yaml");
            v.extend(text(
                "wildcard.yaml",
                "/**:\n  ros__parameters:\n    artifact: robot.yaml\n    control_rate: 30.0\n    observation_timeout: 0.3\n".into(),
            ));
            v
        }
        Target::Bag => vec![("two_clocks.mcap".into(), small_mcap())],
        Target::BagMetadata => text("metadata.yaml", METADATA.into()),
        Target::Cdr => cdr_seeds(),
        Target::Remap => text(
            "remaps.txt",
            "target:=/robot1/target\n/pose:=/robot1/pose\njoint_commands:=cmd".into(),
        ),
        Target::Stamps => {
            // 120 stamps 1/60 s apart from 10 s, observation, orientation, nothing in turn.
            let mut v = Vec::new();
            for k in 0..120u32 {
                let ns = 10_000_000_000u64 + u64::from(k) * 16_666_667;
                v.push((k % 3) as u8);
                v.extend_from_slice(&((ns / 1_000_000_000) as i32).to_le_bytes());
                v.extend_from_slice(&((ns % 1_000_000_000) as u32).to_le_bytes());
            }
            vec![("lockstep_2s.bin".into(), v)]
        }
    }
}

/// One encoded message of each type, behind the byte that picks it, in [`DECODERS`]' order.
fn cdr_seeds() -> Vec<(String, Vec<u8>)> {
    use msgs::encode;
    let obs = msgs::TargetObservation {
        visible: true,
        angle: 0.5,
        distance: 2.0,
        ..Default::default()
    };
    let joints = msgs::JointState {
        name: vec!["h0".into(), "h1".into()],
        position: vec![0.1, -0.2],
        ..Default::default()
    };
    let all: Vec<Vec<u8>> = vec![
        encode(&msgs::Time { sec: 3, nanosec: 5 }),
        encode(&msgs::Header::default()),
        encode(&msgs::Float64Msg::default()),
        encode(&msgs::StringMsg::default()),
        encode(&msgs::MultiArrayDimension::default()),
        encode(&msgs::MultiArrayLayout::default()),
        encode(&msgs::Float64MultiArray {
            data: vec![1.0, 2.0],
            ..Default::default()
        }),
        encode(&joints),
        encode(&msgs::Clock::default()),
        encode(&msgs::Point::default()),
        encode(&msgs::Quaternion::default()),
        encode(&msgs::Pose::default()),
        encode(&msgs::PoseStamped::default()),
        encode(&obs),
        encode(&msgs::ControllerState::default()),
        encode(&msgs::Duration::default()),
        encode(&msgs::Vector3::default()),
        encode(&msgs::Transform::default()),
        encode(&msgs::TransformStamped::default()),
        encode(&msgs::TfMessage::default()),
        encode(&msgs::ColorRgba::default()),
        encode(&msgs::CompressedImage::default()),
        encode(&msgs::UvCoordinate::default()),
        encode(&msgs::MeshFile::default()),
        encode(&msgs::Marker::default()),
        encode(&msgs::MarkerArray::default()),
        encode(&msgs::Log::default()),
    ];
    all.into_iter()
        .enumerate()
        .map(|(i, b)| (format!("type_{i:02}"), [vec![i as u8], b].concat()))
        .collect()
}
