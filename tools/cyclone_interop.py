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

os.environ['CYCLONEDDS_URI'] = (
    '<General><Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast></General>'
    '<Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery>')

from cyclonedds.core import Policy, Qos  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402
from cyclone_types import ControllerState, Float64MultiArray, Header, TargetObservation, Time  # noqa: E402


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
