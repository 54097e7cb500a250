"""Cyclone DDS (Python) IDL structs of the ROS 2 messages multibrain uses, shared by
tools/ros_msgs_fixtures.py and tools/cyclone_interop.py. Module level, as cyclonedds needs."""
from dataclasses import dataclass

from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import array, float32, float64, int32, int64, sequence, uint8, uint32, uint64


@dataclass
class Time(IdlStruct, typename='builtin_interfaces::msg::dds_::Time_'):
    sec: int32
    nanosec: uint32


@dataclass
class Header(IdlStruct, typename='std_msgs::msg::dds_::Header_'):
    stamp: Time
    frame_id: str


@dataclass
class Dim(IdlStruct, typename='std_msgs::msg::dds_::MultiArrayDimension_'):
    label: str
    size: uint32
    stride: uint32


@dataclass
class Layout(IdlStruct, typename='std_msgs::msg::dds_::MultiArrayLayout_'):
    dim: sequence[Dim]
    data_offset: uint32


@dataclass
class Float64MultiArray(IdlStruct, typename='std_msgs::msg::dds_::Float64MultiArray_'):
    layout: Layout
    data: sequence[float64]


@dataclass
class JointState(IdlStruct, typename='sensor_msgs::msg::dds_::JointState_'):
    header: Header
    name: sequence[str]
    position: sequence[float64]
    velocity: sequence[float64]
    effort: sequence[float64]


@dataclass
class TargetObservation(IdlStruct, typename='multibrain_msgs::msg::dds_::TargetObservation_'):
    header: Header
    visible: bool
    angle: float64
    distance: float64
    all_reached: bool


@dataclass
class ControllerState(IdlStruct, typename='multibrain_msgs::msg::dds_::ControllerState_'):
    header: Header
    state: str
    targets_reached: uint32
    ignored_inputs: uint64
    commands: sequence[float64]


@dataclass
class String(IdlStruct, typename='std_msgs::msg::dds_::String_'):
    data: str


@dataclass
class Vector3(IdlStruct, typename='geometry_msgs::msg::dds_::Vector3_'):
    x: float64
    y: float64
    z: float64


@dataclass
class Point(IdlStruct, typename='geometry_msgs::msg::dds_::Point_'):
    x: float64
    y: float64
    z: float64


@dataclass
class Quaternion(IdlStruct, typename='geometry_msgs::msg::dds_::Quaternion_'):
    x: float64
    y: float64
    z: float64
    w: float64


@dataclass
class Pose(IdlStruct, typename='geometry_msgs::msg::dds_::Pose_'):
    position: Point
    orientation: Quaternion


@dataclass
class Transform(IdlStruct, typename='geometry_msgs::msg::dds_::Transform_'):
    translation: Vector3
    rotation: Quaternion


@dataclass
class TransformStamped(IdlStruct, typename='geometry_msgs::msg::dds_::TransformStamped_'):
    header: Header
    child_frame_id: str
    transform: Transform


@dataclass
class TFMessage(IdlStruct, typename='tf2_msgs::msg::dds_::TFMessage_'):
    transforms: sequence[TransformStamped]


@dataclass
class Duration(IdlStruct, typename='builtin_interfaces::msg::dds_::Duration_'):
    sec: int32
    nanosec: uint32


@dataclass
class ColorRGBA(IdlStruct, typename='std_msgs::msg::dds_::ColorRGBA_'):
    r: float32
    g: float32
    b: float32
    a: float32


@dataclass
class CompressedImage(IdlStruct, typename='sensor_msgs::msg::dds_::CompressedImage_'):
    header: Header
    format: str
    data: sequence[uint8]


@dataclass
class UVCoordinate(IdlStruct, typename='visualization_msgs::msg::dds_::UVCoordinate_'):
    u: float32
    v: float32


@dataclass
class MeshFile(IdlStruct, typename='visualization_msgs::msg::dds_::MeshFile_'):
    filename: str
    data: sequence[uint8]


@dataclass
class Marker(IdlStruct, typename='visualization_msgs::msg::dds_::Marker_'):
    header: Header
    ns: str
    id: int32
    type: int32
    action: int32
    pose: Pose
    scale: Vector3
    color: ColorRGBA
    lifetime: Duration
    frame_locked: bool
    points: sequence[Point]
    colors: sequence[ColorRGBA]
    texture_resource: str
    texture: CompressedImage
    uv_coordinates: sequence[UVCoordinate]
    text: str
    mesh_resource: str
    mesh_file: MeshFile
    mesh_use_embedded_materials: bool


@dataclass
class MarkerArray(IdlStruct, typename='visualization_msgs::msg::dds_::MarkerArray_'):
    markers: sequence[Marker]


@dataclass
class Log(IdlStruct, typename='rcl_interfaces::msg::dds_::Log_'):
    stamp: Time
    level: uint8
    name: str
    msg: str
    file: str
    function: str
    line: uint32


# rcl_interfaces, for the parameter services. A request or reply under rmw_cyclonedds starts
# with its header (the client's GUID's second half and the request's sequence number), as
# rmw_cyclonedds writes it (ros2-client's `ServiceMapping::Cyclone`).
@dataclass
class ParameterValue(IdlStruct, typename='rcl_interfaces::msg::dds_::ParameterValue_'):
    type: uint8
    bool_value: bool
    integer_value: int64
    double_value: float64
    string_value: str
    byte_array_value: sequence[uint8]
    bool_array_value: sequence[bool]
    integer_array_value: sequence[int64]
    double_array_value: sequence[float64]
    string_array_value: sequence[str]


@dataclass
class Parameter(IdlStruct, typename='rcl_interfaces::msg::dds_::Parameter_'):
    name: str
    value: ParameterValue


@dataclass
class SetParametersResult(IdlStruct, typename='rcl_interfaces::msg::dds_::SetParametersResult_'):
    successful: bool
    reason: str


@dataclass
class FloatingPointRange(IdlStruct, typename='rcl_interfaces::msg::dds_::FloatingPointRange_'):
    from_value: float64
    to_value: float64
    step: float64


@dataclass
class IntegerRange(IdlStruct, typename='rcl_interfaces::msg::dds_::IntegerRange_'):
    from_value: int64
    to_value: int64
    step: uint64


@dataclass
class ParameterDescriptor(IdlStruct, typename='rcl_interfaces::msg::dds_::ParameterDescriptor_'):
    name: str
    type: uint8
    description: str
    additional_constraints: str
    read_only: bool
    dynamic_typing: bool
    floating_point_range: sequence[FloatingPointRange]
    integer_range: sequence[IntegerRange]


@dataclass
class ParameterEvent(IdlStruct, typename='rcl_interfaces::msg::dds_::ParameterEvent_'):
    stamp: Time
    node: str
    new_parameters: sequence[Parameter]
    changed_parameters: sequence[Parameter]
    deleted_parameters: sequence[Parameter]


@dataclass
class ListParametersResult(IdlStruct, typename='rcl_interfaces::msg::dds_::ListParametersResult_'):
    names: sequence[str]
    prefixes: sequence[str]


@dataclass
class ListParametersRequest(IdlStruct, typename='rcl_interfaces::srv::dds_::ListParameters_Request_'):
    guid: array[uint8, 8]
    seq_high: int32
    seq_low: uint32
    prefixes: sequence[str]
    depth: uint64


@dataclass
class ListParametersReply(IdlStruct, typename='rcl_interfaces::srv::dds_::ListParameters_Response_'):
    guid: array[uint8, 8]
    seq_high: int32
    seq_low: uint32
    result: ListParametersResult


@dataclass
class GetParametersRequest(IdlStruct, typename='rcl_interfaces::srv::dds_::GetParameters_Request_'):
    guid: array[uint8, 8]
    seq_high: int32
    seq_low: uint32
    names: sequence[str]


@dataclass
class GetParametersReply(IdlStruct, typename='rcl_interfaces::srv::dds_::GetParameters_Response_'):
    guid: array[uint8, 8]
    seq_high: int32
    seq_low: uint32
    values: sequence[ParameterValue]


@dataclass
class DescribeParametersRequest(IdlStruct, typename='rcl_interfaces::srv::dds_::DescribeParameters_Request_'):
    guid: array[uint8, 8]
    seq_high: int32
    seq_low: uint32
    names: sequence[str]


@dataclass
class DescribeParametersReply(IdlStruct, typename='rcl_interfaces::srv::dds_::DescribeParameters_Response_'):
    guid: array[uint8, 8]
    seq_high: int32
    seq_low: uint32
    descriptors: sequence[ParameterDescriptor]


@dataclass
class SetParametersRequest(IdlStruct, typename='rcl_interfaces::srv::dds_::SetParameters_Request_'):
    guid: array[uint8, 8]
    seq_high: int32
    seq_low: uint32
    parameters: sequence[Parameter]


@dataclass
class SetParametersReply(IdlStruct, typename='rcl_interfaces::srv::dds_::SetParameters_Response_'):
    guid: array[uint8, 8]
    seq_high: int32
    seq_low: uint32
    results: sequence[SetParametersResult]
