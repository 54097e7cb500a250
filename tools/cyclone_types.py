"""Cyclone DDS (Python) IDL structs of the ROS 2 messages multibrain uses, shared by
tools/ros_msgs_fixtures.py and tools/cyclone_interop.py. Module level, as cyclonedds needs."""
from dataclasses import dataclass

from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import float64, int32, sequence, uint32, uint64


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
