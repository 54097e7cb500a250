"""What ROS 2's tools see of a running pair of nodes, read by a DDS no one here wrote: Eclipse
Cyclone DDS (PyPI `cyclonedds`, the DDS of rmw_cyclonedds) on loopback joins late and reads
`robot_description`, `/tf_static` and `target_markers` (latched: transient local), `/tf`,
`joint_states` and `/rosout` (transient local, so the start-up lines are there too). It also
sends three non-finite target observations, which the controller must log as ignored.

    python3 tools/cyclone_tools.py DOMAIN SECONDS URDF_OUT

Writes the URDF it received to URDF_OUT and prints a JSON summary; exit status 0 when every
topic delivered. Loopback only: CYCLONEDDS_URI is set below before Cyclone starts.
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
from cyclonedds.internal import InvalidSample  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402
from cyclonedds.util import duration  # noqa: E402
import cyclone_types as C  # noqa: E402


def qos(latched, depth):
    durability = Policy.Durability.TransientLocal if latched else Policy.Durability.Volatile
    return Qos(Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)), durability,
               Policy.History.KeepLast(depth))


def take(reader, n):
    """The samples waiting in `reader`, without the data-less ones (a writer gone away)."""
    return [m for m in reader.take(N=n) if not isinstance(m, InvalidSample)]


def main():
    domain, seconds, urdf_out = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
    dp = DomainParticipant(domain)
    reader = lambda name, ty, latched=False, depth=10: DataReader(dp, Topic(dp, name, ty), qos=qos(latched, depth))
    description = reader('rt/robot_description', C.String, True, 1)
    tf_static = reader('rt/tf_static', C.TFMessage, True, 1)
    tf = reader('rt/tf', C.TFMessage, depth=100)
    markers = reader('rt/target_markers', C.MarkerArray, True, 1)
    joints = reader('rt/joint_states', C.JointState)
    rosout = reader('rt/rosout', C.Log, True, 1000)
    target = DataWriter(dp, Topic(dp, 'rt/target', C.TargetObservation), qos=qos(False, 10))
    out = {'urdf': 0, 'static': [], 'tf_frames': [], 'tf_messages': 0, 'markers': [], 'joint_names': [], 'logs': []}
    nan, sent, t0 = float('nan'), 0, time.time()
    while time.time() - t0 < seconds:
        if sent < 3 and time.time() - t0 > 1.0 + 0.3 * sent:
            target.write(C.TargetObservation(C.Header(C.Time(0, 0), 'core'), True, nan, nan, False))
            sent += 1
        for m in take(description, 10):
            with open(urdf_out, 'w') as f:
                f.write(m.data)
            out['urdf'] = len(m.data)
        for m in take(tf_static, 10):
            out['static'] = [[t.header.frame_id, t.child_frame_id] for t in m.transforms]
        for m in take(tf, 100):
            out['tf_messages'] += 1
            out['tf_frames'] = [[t.header.frame_id, t.child_frame_id] for t in m.transforms]
        for m in take(markers, 10):
            out['markers'] = [[k.ns, k.id, k.type, k.header.frame_id] for k in m.markers]
        for m in take(joints, 100):
            out['joint_names'] = list(m.name)
        for m in take(rosout, 1000):
            out['logs'].append({'name': m.name, 'level': m.level, 'msg': m.msg, 'file': m.file, 'line': m.line})
        time.sleep(0.02)
    ok = out['urdf'] > 0 and out['static'] and out['tf_messages'] > 0 and out['markers'] and out['joint_names'] \
        and out['logs']
    print(json.dumps(out))
    sys.exit(0 if ok else 1)


main()
