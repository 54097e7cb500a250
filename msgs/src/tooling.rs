//! The standard messages that ROS 2's tools read: transforms (`/tf`, `/tf_static`), markers
//! (RViz, Foxglove) and log records (`/rosout`). As in [`crate::types`], each struct lists its
//! fields in `.msg` order and names its type table (ROS 2 Jazzy's definitions).

use crate::typedesc::{Base::*, MsgType, Shape::*, field};
use crate::types::{
    HEADER, Header, POINT, POSE, Point, Pose, QUATERNION, Quaternion, RosMessage, TIME, Time, ros_type,
};
use serde::{Deserialize, Serialize};

/// `builtin_interfaces/msg/Duration` description.
pub static DURATION: MsgType = MsgType {
    name: "builtin_interfaces/msg/Duration",
    fields: &[field("sec", Int32, Single), field("nanosec", UInt32, Single)],
};
/// `builtin_interfaces/msg/Duration`: a span of time (0 for a marker: forever).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Duration {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds in [0, 1e9).
    pub nanosec: u32,
}
ros_type!(Duration, DURATION);

/// `geometry_msgs/msg/Vector3` description.
pub static VECTOR3: MsgType = MsgType {
    name: "geometry_msgs/msg/Vector3",
    fields: &[
        field("x", Float64, Single),
        field("y", Float64, Single),
        field("z", Float64, Single),
    ],
};
/// `geometry_msgs/msg/Vector3`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}
ros_type!(Vector3, VECTOR3);

/// `sensor_msgs/msg/Imu` description.
pub static IMU: MsgType = MsgType {
    name: "sensor_msgs/msg/Imu",
    fields: &[
        field("header", Nested(&HEADER), Single),
        field("orientation", Nested(&QUATERNION), Single),
        field("orientation_covariance", Float64, Array(9)),
        field("angular_velocity", Nested(&VECTOR3), Single),
        field("angular_velocity_covariance", Float64, Array(9)),
        field("linear_acceleration", Nested(&VECTOR3), Single),
        field("linear_acceleration_covariance", Float64, Array(9)),
    ],
};
/// `sensor_msgs/msg/Imu`: the simulated robot's core orientation (`imu`), the standard type
/// a real robot's IMU driver publishes. A covariance whose element 0 is -1 says that the
/// quantity is not measured (the message's own convention).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Imu {
    /// Stamp of the measurement; the frame is the sensor's.
    pub header: Header,
    /// Orientation of the sensor in the world frame.
    pub orientation: Quaternion,
    /// Row-major 3 x 3 covariance of the orientation (rad²).
    pub orientation_covariance: [f64; 9],
    /// Angular velocity (rad/s).
    pub angular_velocity: Vector3,
    /// Its covariance.
    pub angular_velocity_covariance: [f64; 9],
    /// Linear acceleration (m/s²).
    pub linear_acceleration: Vector3,
    /// Its covariance.
    pub linear_acceleration_covariance: [f64; 9],
}
ros_type!(Imu, IMU);

/// `geometry_msgs/msg/Transform` description.
pub static TRANSFORM: MsgType = MsgType {
    name: "geometry_msgs/msg/Transform",
    fields: &[
        field("translation", Nested(&VECTOR3), Single),
        field("rotation", Nested(&QUATERNION), Single),
    ],
};
/// `geometry_msgs/msg/Transform`: a child frame's origin and orientation in its parent's.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Transform {
    /// The child frame's origin (m).
    pub translation: Vector3,
    /// The child frame's orientation.
    pub rotation: Quaternion,
}
ros_type!(Transform, TRANSFORM);

/// `geometry_msgs/msg/TransformStamped` description.
pub static TRANSFORM_STAMPED: MsgType = MsgType {
    name: "geometry_msgs/msg/TransformStamped",
    fields: &[
        field("header", Nested(&HEADER), Single),
        field("child_frame_id", String, Single),
        field("transform", Nested(&TRANSFORM), Single),
    ],
};
/// `geometry_msgs/msg/TransformStamped`: `child_frame_id` in `header.frame_id`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TransformStamped {
    /// Stamp and parent frame.
    pub header: Header,
    /// The child frame.
    pub child_frame_id: std::string::String,
    /// The child in the parent.
    pub transform: Transform,
}
ros_type!(TransformStamped, TRANSFORM_STAMPED);

/// `tf2_msgs/msg/TFMessage` description.
pub static TF_MESSAGE: MsgType = MsgType {
    name: "tf2_msgs/msg/TFMessage",
    fields: &[field("transforms", Nested(&TRANSFORM_STAMPED), Sequence)],
};
/// `tf2_msgs/msg/TFMessage`: what `/tf` and `/tf_static` carry.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TfMessage {
    /// The transforms.
    pub transforms: Vec<TransformStamped>,
}
ros_type!(TfMessage, TF_MESSAGE);

/// `std_msgs/msg/ColorRGBA` description.
pub static COLOR_RGBA: MsgType = MsgType {
    name: "std_msgs/msg/ColorRGBA",
    fields: &[
        field("r", Float32, Single),
        field("g", Float32, Single),
        field("b", Float32, Single),
        field("a", Float32, Single),
    ],
};
/// `std_msgs/msg/ColorRGBA`: components in [0, 1].
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ColorRgba {
    /// Red.
    pub r: f32,
    /// Green.
    pub g: f32,
    /// Blue.
    pub b: f32,
    /// Opacity.
    pub a: f32,
}
ros_type!(ColorRgba, COLOR_RGBA);

/// `sensor_msgs/msg/CompressedImage` description.
pub static COMPRESSED_IMAGE: MsgType = MsgType {
    name: "sensor_msgs/msg/CompressedImage",
    fields: &[
        field("header", Nested(&HEADER), Single),
        field("format", String, Single),
        field("data", UInt8, Sequence),
    ],
};
/// `sensor_msgs/msg/CompressedImage` (a marker's texture; empty here).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct CompressedImage {
    /// Stamp and frame.
    pub header: Header,
    /// `jpeg` or `png`.
    pub format: std::string::String,
    /// The compressed bytes.
    pub data: Vec<u8>,
}
ros_type!(CompressedImage, COMPRESSED_IMAGE);

/// `visualization_msgs/msg/UVCoordinate` description.
pub static UV_COORDINATE: MsgType = MsgType {
    name: "visualization_msgs/msg/UVCoordinate",
    fields: &[field("u", Float32, Single), field("v", Float32, Single)],
};
/// `visualization_msgs/msg/UVCoordinate` (texture coordinates; none here).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct UvCoordinate {
    /// u.
    pub u: f32,
    /// v.
    pub v: f32,
}
ros_type!(UvCoordinate, UV_COORDINATE);

/// `visualization_msgs/msg/MeshFile` description.
pub static MESH_FILE: MsgType = MsgType {
    name: "visualization_msgs/msg/MeshFile",
    fields: &[field("filename", String, Single), field("data", UInt8, Sequence)],
};
/// `visualization_msgs/msg/MeshFile` (an embedded mesh; none here).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MeshFile {
    /// The mesh's file name.
    pub filename: std::string::String,
    /// Its bytes.
    pub data: Vec<u8>,
}
ros_type!(MeshFile, MESH_FILE);

/// `visualization_msgs/msg/Marker` description.
pub static MARKER: MsgType = MsgType {
    name: "visualization_msgs/msg/Marker",
    fields: &[
        field("header", Nested(&HEADER), Single),
        field("ns", String, Single),
        field("id", Int32, Single),
        field("type", Int32, Single),
        field("action", Int32, Single),
        field("pose", Nested(&POSE), Single),
        field("scale", Nested(&VECTOR3), Single),
        field("color", Nested(&COLOR_RGBA), Single),
        field("lifetime", Nested(&DURATION), Single),
        field("frame_locked", Bool, Single),
        field("points", Nested(&POINT), Sequence),
        field("colors", Nested(&COLOR_RGBA), Sequence),
        field("texture_resource", String, Single),
        field("texture", Nested(&COMPRESSED_IMAGE), Single),
        field("uv_coordinates", Nested(&UV_COORDINATE), Sequence),
        field("text", String, Single),
        field("mesh_resource", String, Single),
        field("mesh_file", Nested(&MESH_FILE), Single),
        field("mesh_use_embedded_materials", Bool, Single),
    ],
};
/// `visualization_msgs/msg/Marker`: one shape for RViz or Foxglove to draw.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Marker {
    /// Stamp and frame of `pose`.
    pub header: Header,
    /// Namespace: with `id`, the marker's identity.
    pub ns: std::string::String,
    /// Identity within `ns`.
    pub id: i32,
    /// Shape ([`Marker::CYLINDER`], ...).
    #[serde(rename = "type")]
    pub kind: i32,
    /// [`Marker::ADD`] (also modifies) or [`Marker::DELETE`].
    pub action: i32,
    /// Where the shape is.
    pub pose: Pose,
    /// Its size (m).
    pub scale: Vector3,
    /// Its colour.
    pub color: ColorRgba,
    /// How long it stays (0: until replaced).
    pub lifetime: Duration,
    /// Whether it moves with its frame.
    pub frame_locked: bool,
    /// Points of list shapes.
    pub points: Vec<Point>,
    /// Per-point colours.
    pub colors: Vec<ColorRgba>,
    /// Texture URI.
    pub texture_resource: std::string::String,
    /// Embedded texture.
    pub texture: CompressedImage,
    /// Texture coordinates.
    pub uv_coordinates: Vec<UvCoordinate>,
    /// Text of a text marker.
    pub text: std::string::String,
    /// Mesh URI.
    pub mesh_resource: std::string::String,
    /// Embedded mesh.
    pub mesh_file: MeshFile,
    /// Whether a mesh uses its own materials.
    pub mesh_use_embedded_materials: bool,
}
ros_type!(Marker, MARKER);

impl Marker {
    /// `type`: a cylinder along z.
    pub const CYLINDER: i32 = 3;
    /// `type`: text facing the viewer.
    pub const TEXT_VIEW_FACING: i32 = 9;
    /// `action`: add or modify.
    pub const ADD: i32 = 0;
    /// `action`: delete this marker.
    pub const DELETE: i32 = 2;
}

/// `visualization_msgs/msg/MarkerArray` description.
pub static MARKER_ARRAY: MsgType = MsgType {
    name: "visualization_msgs/msg/MarkerArray",
    fields: &[field("markers", Nested(&MARKER), Sequence)],
};
/// `visualization_msgs/msg/MarkerArray`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MarkerArray {
    /// The markers.
    pub markers: Vec<Marker>,
}
ros_type!(MarkerArray, MARKER_ARRAY);

/// `rcl_interfaces/msg/Log` description.
pub static LOG: MsgType = MsgType {
    name: "rcl_interfaces/msg/Log",
    fields: &[
        field("stamp", Nested(&TIME), Single),
        field("level", UInt8, Single),
        field("name", String, Single),
        field("msg", String, Single),
        field("file", String, Single),
        field("function", String, Single),
        field("line", UInt32, Single),
    ],
};
/// `rcl_interfaces/msg/Log`: one log record, as `/rosout` carries it.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Log {
    /// When it was logged.
    pub stamp: Time,
    /// [`Log::DEBUG`] to [`Log::FATAL`].
    pub level: u8,
    /// The logger: the node's name, dots for slashes and no leading one (`ns.node`).
    pub name: std::string::String,
    /// The text.
    pub msg: std::string::String,
    /// The source file.
    pub file: std::string::String,
    /// The function.
    pub function: std::string::String,
    /// The line.
    pub line: u32,
}
ros_type!(Log, LOG);

impl Log {
    /// Level `DEBUG`.
    pub const DEBUG: u8 = 10;
    /// Level `INFO`.
    pub const INFO: u8 = 20;
    /// Level `WARN`.
    pub const WARN: u8 = 30;
    /// Level `ERROR`.
    pub const ERROR: u8 = 40;
    /// Level `FATAL`.
    pub const FATAL: u8 = 50;
}
