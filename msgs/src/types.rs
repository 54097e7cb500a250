//! The messages multibrain speaks: standard ROS 2 types and the project's own.
//!
//! Each struct lists its fields in `.msg` order (CDR is positional) and names its type table.

use crate::typedesc::{Base::*, FieldDef, MsgType, Shape::*, field};
use serde::{Deserialize, Serialize};

/// A ROS 2 message type: the serde struct and its description.
pub trait RosMessage: Serialize + for<'de> Deserialize<'de> {
    /// The type's description (name, fields, hash).
    const TYPE: &'static MsgType;
}

macro_rules! ros_type {
    ($t:ty, $desc:ident) => {
        impl RosMessage for $t {
            const TYPE: &'static MsgType = &$desc;
        }
    };
}
pub(crate) use ros_type;

/// `builtin_interfaces/msg/Time` description.
pub static TIME: MsgType = MsgType {
    name: "builtin_interfaces/msg/Time",
    fields: &[field("sec", Int32, Single), field("nanosec", UInt32, Single)],
};
/// `builtin_interfaces/msg/Time`: a point in time (ROS time or sim time).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Time {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds in [0, 1e9).
    pub nanosec: u32,
}
ros_type!(Time, TIME);

impl Time {
    /// From nanoseconds since the epoch (or since sim start).
    pub fn from_nanos(ns: u64) -> Self {
        Time {
            sec: (ns / 1_000_000_000) as i32,
            nanosec: (ns % 1_000_000_000) as u32,
        }
    }

    /// From seconds.
    pub fn from_secs_f64(s: f64) -> Self {
        Self::from_nanos((s.max(0.0) * 1e9).round() as u64)
    }

    /// As nanoseconds.
    pub fn nanos(&self) -> u64 {
        self.sec.max(0) as u64 * 1_000_000_000 + u64::from(self.nanosec)
    }

    /// As seconds.
    pub fn secs_f64(&self) -> f64 {
        f64::from(self.sec) + f64::from(self.nanosec) * 1e-9
    }
}

/// `std_msgs/msg/Header` description.
pub static HEADER: MsgType = MsgType {
    name: "std_msgs/msg/Header",
    fields: &[
        field("stamp", Nested(&TIME), Single),
        field("frame_id", String, Single),
    ],
};
/// `std_msgs/msg/Header`: time stamp and frame.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// When the data was measured.
    pub stamp: Time,
    /// Coordinate frame.
    pub frame_id: std::string::String,
}
ros_type!(Header, HEADER);

/// `std_msgs/msg/Float64` description.
pub static FLOAT64: MsgType = MsgType {
    name: "std_msgs/msg/Float64",
    fields: &[field("data", Float64, Single)],
};
/// `std_msgs/msg/Float64`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Float64Msg {
    /// The value.
    pub data: f64,
}
ros_type!(Float64Msg, FLOAT64);

/// `std_msgs/msg/String` description.
pub static STRING: MsgType = MsgType {
    name: "std_msgs/msg/String",
    fields: &[field("data", String, Single)],
};
/// `std_msgs/msg/String`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct StringMsg {
    /// The text.
    pub data: std::string::String,
}
ros_type!(StringMsg, STRING);

/// `std_msgs/msg/MultiArrayDimension` description.
pub static MULTI_ARRAY_DIMENSION: MsgType = MsgType {
    name: "std_msgs/msg/MultiArrayDimension",
    fields: &[
        field("label", String, Single),
        field("size", UInt32, Single),
        field("stride", UInt32, Single),
    ],
};
/// `std_msgs/msg/MultiArrayDimension`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MultiArrayDimension {
    /// Dimension label.
    pub label: std::string::String,
    /// Size of the dimension.
    pub size: u32,
    /// Stride of the dimension.
    pub stride: u32,
}
ros_type!(MultiArrayDimension, MULTI_ARRAY_DIMENSION);

/// `std_msgs/msg/MultiArrayLayout` description.
pub static MULTI_ARRAY_LAYOUT: MsgType = MsgType {
    name: "std_msgs/msg/MultiArrayLayout",
    fields: &[
        field("dim", Nested(&MULTI_ARRAY_DIMENSION), Sequence),
        field("data_offset", UInt32, Single),
    ],
};
/// `std_msgs/msg/MultiArrayLayout`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MultiArrayLayout {
    /// Dimensions (empty for a plain vector, as ros2_control's forward controllers send).
    pub dim: Vec<MultiArrayDimension>,
    /// Padding elements at the front.
    pub data_offset: u32,
}
ros_type!(MultiArrayLayout, MULTI_ARRAY_LAYOUT);

/// `std_msgs/msg/Float64MultiArray` description.
pub static FLOAT64_MULTI_ARRAY: MsgType = MsgType {
    name: "std_msgs/msg/Float64MultiArray",
    fields: &[
        field("layout", Nested(&MULTI_ARRAY_LAYOUT), Single),
        field("data", Float64, Sequence),
    ],
};
/// `std_msgs/msg/Float64MultiArray`: the hinge position commands (ros2_control's
/// forward-command convention: one value per joint, in joint order).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Float64MultiArray {
    /// Layout (left empty for a vector).
    pub layout: MultiArrayLayout,
    /// The values.
    pub data: Vec<f64>,
}
ros_type!(Float64MultiArray, FLOAT64_MULTI_ARRAY);

/// `sensor_msgs/msg/JointState` description.
pub static JOINT_STATE: MsgType = MsgType {
    name: "sensor_msgs/msg/JointState",
    fields: &[
        field("header", Nested(&HEADER), Single),
        field("name", String, Sequence),
        field("position", Float64, Sequence),
        field("velocity", Float64, Sequence),
        field("effort", Float64, Sequence),
    ],
};
/// `sensor_msgs/msg/JointState`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct JointState {
    /// Stamp of the measurement.
    pub header: Header,
    /// Joint names.
    pub name: Vec<std::string::String>,
    /// Angles (rad).
    pub position: Vec<f64>,
    /// Angular velocities (rad/s).
    pub velocity: Vec<f64>,
    /// Torques (N·m).
    pub effort: Vec<f64>,
}
ros_type!(JointState, JOINT_STATE);

/// `rosgraph_msgs/msg/Clock` description.
pub static CLOCK: MsgType = MsgType {
    name: "rosgraph_msgs/msg/Clock",
    fields: &[field("clock", Nested(&TIME), Single)],
};
/// `rosgraph_msgs/msg/Clock`: simulation time on `/clock`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Clock {
    /// The current simulation time.
    pub clock: Time,
}
ros_type!(Clock, CLOCK);

/// `geometry_msgs/msg/Point` description.
pub static POINT: MsgType = MsgType {
    name: "geometry_msgs/msg/Point",
    fields: &[
        field("x", Float64, Single),
        field("y", Float64, Single),
        field("z", Float64, Single),
    ],
};
/// `geometry_msgs/msg/Point`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// z (m).
    pub z: f64,
}
ros_type!(Point, POINT);

const W_DEFAULT: FieldDef = FieldDef {
    default: Some("1"),
    ..field("w", Float64, Single)
};
/// `geometry_msgs/msg/Quaternion` description.
pub static QUATERNION: MsgType = MsgType {
    name: "geometry_msgs/msg/Quaternion",
    fields: &[
        FieldDef {
            default: Some("0"),
            ..field("x", Float64, Single)
        },
        FieldDef {
            default: Some("0"),
            ..field("y", Float64, Single)
        },
        FieldDef {
            default: Some("0"),
            ..field("z", Float64, Single)
        },
        W_DEFAULT,
    ],
};
/// `geometry_msgs/msg/Quaternion`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}
ros_type!(Quaternion, QUATERNION);

impl Default for Quaternion {
    fn default() -> Self {
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }
    }
}

/// `geometry_msgs/msg/Pose` description.
pub static POSE: MsgType = MsgType {
    name: "geometry_msgs/msg/Pose",
    fields: &[
        field("position", Nested(&POINT), Single),
        field("orientation", Nested(&QUATERNION), Single),
    ],
};
/// `geometry_msgs/msg/Pose`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position (m).
    pub position: Point,
    /// Orientation.
    pub orientation: Quaternion,
}
ros_type!(Pose, POSE);

/// `geometry_msgs/msg/PoseStamped` description.
pub static POSE_STAMPED: MsgType = MsgType {
    name: "geometry_msgs/msg/PoseStamped",
    fields: &[
        field("header", Nested(&HEADER), Single),
        field("pose", Nested(&POSE), Single),
    ],
};
/// `geometry_msgs/msg/PoseStamped`: the simulated robot's core pose.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct PoseStamped {
    /// Stamp and frame (`world`).
    pub header: Header,
    /// The pose.
    pub pose: Pose,
}
ros_type!(PoseStamped, POSE_STAMPED);

/// `multibrain_msgs/msg/TargetObservation` description.
pub static TARGET_OBSERVATION: MsgType = MsgType {
    name: "multibrain_msgs/msg/TargetObservation",
    fields: &[
        field("header", Nested(&HEADER), Single),
        field("visible", Bool, Single),
        field("angle", Float64, Single),
        field("distance", Float64, Single),
        field("all_reached", Bool, Single),
    ],
};
/// `multibrain_msgs/msg/TargetObservation`: what the robot's camera sees of the current
/// target. `angle` is positive to the left of the camera axis (rad), `distance` in metres;
/// both are ignored when `visible` is false. `all_reached` says the mission has no target left.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TargetObservation {
    /// Stamp of the observation.
    pub header: Header,
    /// Whether the target is in view.
    pub visible: bool,
    /// Angle to the target, counter-clockwise from the camera axis (rad).
    pub angle: f64,
    /// Distance to the target (m).
    pub distance: f64,
    /// Every target of the mission has been reached: there is no current target.
    pub all_reached: bool,
}
ros_type!(TargetObservation, TARGET_OBSERVATION);

/// `multibrain_msgs/msg/ControllerState` description.
pub static CONTROLLER_STATE: MsgType = MsgType {
    name: "multibrain_msgs/msg/ControllerState",
    fields: &[
        field("header", Nested(&HEADER), Single),
        field("state", String, Single),
        field("targets_reached", UInt32, Single),
        field("ignored_inputs", UInt64, Single),
        field("commands", Float64, Sequence),
    ],
};
/// `multibrain_msgs/msg/ControllerState`: the decision tree's state.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    /// Stamp of the control step.
    pub header: Header,
    /// The active brain's name, or `stop`.
    pub state: std::string::String,
    /// Targets reached so far.
    pub targets_reached: u32,
    /// Inputs dropped so far (non-finite or out-of-range observations).
    pub ignored_inputs: u64,
    /// The hinge commands sent in this step (rad), as on the commands topic; stamped here, so
    /// a lockstep simulator can pair them with its observation.
    pub commands: Vec<f64>,
}
ros_type!(ControllerState, CONTROLLER_STATE);
