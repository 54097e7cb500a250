"""Interop with a DDS no one here wrote: Eclipse Cyclone DDS (PyPI `cyclonedds`, the DDS of
rmw_cyclonedds) on loopback receives controller_node's joint commands and publishes target
observations that switch its state from `rotate` to `follow`.

    python3 tools/cyclone_interop.py DOMAIN HINGES SECONDS

Prints a JSON summary; exit status 0 when commands arrived and the state reached `follow`.
Loopback only: CYCLONEDDS_URI is set below before Cyclone starts (no multicast, peer 127.0.0.1).
"""
import json
import os
import sys
import time
from dataclasses import dataclass

os.environ['CYCLONEDDS_URI'] = (
    '<General><Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast></General>'
    '<Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery>')

from cyclonedds.core import Qos, Policy  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl.types import float64, int32, sequence, uint32, uint64  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402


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


def main():
    domain, hinges, seconds = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
    qos = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)), Policy.Durability.Volatile,
              Policy.History.KeepLast(10))
    dp = DomainParticipant(domain)
    commands = DataReader(dp, Topic(dp, 'rt/joint_commands', Float64MultiArray), qos=qos)
    state = DataReader(dp, Topic(dp, 'rt/controller_state', ControllerState), qos=qos)
    target = DataWriter(dp, Topic(dp, 'rt/target', TargetObservation), qos=qos)
    got, states, sizes = 0, set(), set()
    t0 = time.time()
    while time.time() - t0 < seconds:
        # A target 0.05 rad to the left: the decision tree goes rotate -> follow.
        target.write(TargetObservation(Header(Time(0, 0), 'core'), True, 0.05, 4.0, False))
        for m in commands.take(N=100):
            got += 1
            sizes.add(len(m.data))
        for s in state.take(N=100):
            states.add(s.state)
        if got >= 30 and 'follow' in states:
            break
        time.sleep(0.02)
    ok = got >= 30 and 'follow' in states and sizes == {hinges}
    print(json.dumps({'commands': got, 'states': sorted(states), 'sizes': sorted(sizes), 'ok': ok}))
    sys.exit(0 if ok else 1)


main()
