//! ROS 2 messages for multibrain, with no ROS installation: serde structs in `.msg` field
//! order, their ROS type names, `.msg` texts, rosbag2 schemas, DDS type names and RIHS01 type
//! hashes (all from one table per type, see [`typedesc`]), and CDR encoding with the
//! encapsulation header DDS and rosbag2 put in front of every message.
//!
//! The project's own messages (`multibrain_msgs`) are also a ROS 2 interface package in
//! `msgs/ros/multibrain_msgs`, buildable with colcon; a test keeps its `.msg` files equal to
//! the tables here.
//!
//! [`dds`] sets up DDS the ROS 2 way (domain, loopback-only discovery, names, QoS) for every
//! program of the project, and carries messages of any type as raw CDR (for `bag`).

mod cdr;
pub mod dds;
mod tooling;
pub mod typedesc;
mod types;

pub use cdr::{CdrError, ENCAPSULATION, decode, encode};
pub use tooling::*;
pub use typedesc::MsgType;
pub use types::*;

/// Every type this crate defines (the tools' types, `tooling`, last).
pub static ALL: [&MsgType; 28] = [
    &TIME,
    &HEADER,
    &FLOAT64,
    &STRING,
    &MULTI_ARRAY_DIMENSION,
    &MULTI_ARRAY_LAYOUT,
    &FLOAT64_MULTI_ARRAY,
    &JOINT_STATE,
    &CLOCK,
    &POINT,
    &QUATERNION,
    &POSE,
    &POSE_STAMPED,
    &TARGET_OBSERVATION,
    &CONTROLLER_STATE,
    &DURATION,
    &VECTOR3,
    &IMU,
    &TRANSFORM,
    &TRANSFORM_STAMPED,
    &TF_MESSAGE,
    &COLOR_RGBA,
    &COMPRESSED_IMAGE,
    &UV_COORDINATE,
    &MESH_FILE,
    &MARKER,
    &MARKER_ARRAY,
    &LOG,
];

/// The project's own types (those in the `multibrain_msgs` interface package).
pub static PROJECT: [&MsgType; 2] = [&TARGET_OBSERVATION, &CONTROLLER_STATE];

/// The type of [`ALL`] named `name` (e.g. `sensor_msgs/msg/JointState`).
pub fn find(name: &str) -> Option<&'static MsgType> {
    ALL.iter().copied().find(|t| t.name == name)
}
