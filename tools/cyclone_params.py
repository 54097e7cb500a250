"""`ros2 param list/get/describe/set` against a running controller_node, by a DDS no one here
wrote: Eclipse Cyclone DDS (PyPI `cyclonedds`) on loopback issues the rcl_interfaces service
requests as rmw_cyclonedds does (the node runs with RMW_IMPLEMENTATION=rmw_cyclonedds_cpp).

It checks that a set takes effect in the node's behaviour: a single visible target
observation switches the controller to `follow`, and it stays there until the observation is
`observation_timeout` old (and then as long as its decision tree waits for a lost target). That time is measured before and after setting the timeout from
0.5 s to 2.5 s.

    python3 tools/cyclone_params.py DOMAIN NODE

Prints a JSON summary (exit status 0 when every answer came). Loopback only.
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
import cyclone_types as C  # noqa: E402

QOS = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)), Policy.Durability.Volatile,
          Policy.History.KeepLast(10))
GUID = [7, 1, 2, 3, 4, 5, 6, 8]


class Service:
    """One service of the node: rq/NODE/NAMERequest and rr/NODE/NAMEReply."""

    def __init__(self, dp, node, name, request, reply):
        self.request, self.seq = request, 0
        self.writer = DataWriter(dp, Topic(dp, f'rq{node}/{name}Request', request), qos=QOS)
        self.reader = DataReader(dp, Topic(dp, f'rr{node}/{name}Reply', reply), qos=QOS)

    def call(self, *args, timeout=10.0):
        """The reply to a request of `args`, resent every 0.5 s until it comes."""
        self.seq += 1
        t0, sent = time.time(), 0.0
        while time.time() - t0 < timeout:
            if time.time() - sent > 0.5:
                self.writer.write(self.request(GUID, 0, self.seq, *args))
                sent = time.time()
            for r in self.reader.take(N=10):
                if r.seq_low == self.seq:
                    return r
            time.sleep(0.01)
        raise TimeoutError(f'no reply from {self.request.__name__}')


def value(kind, v):
    """A ParameterValue of type `kind` (1 bool, 2 integer, 3 double, 4 string)."""
    return C.ParameterValue(kind, v if kind == 1 else False, v if kind == 2 else 0, v if kind == 3 else 0.0,
                            v if kind == 4 else '', [], [], [], [], [])


def follow_time(target, state, seconds=6.0):
    """Sends one visible observation; how long (s) the controller then stays in `follow`."""
    for _ in state.take(N=1000):
        pass
    target.write(C.TargetObservation(C.Header(C.Time(0, 0), 'core'), True, 0.05, 4.0, False))
    t0, first, last = time.time(), None, None
    while time.time() - t0 < seconds:
        for s in state.take(N=100):
            if s.state == 'follow':
                now = time.time()
                first = first or now
                last = now
        time.sleep(0.01)
    return 0.0 if first is None else last - first


def main():
    domain, node = int(sys.argv[1]), sys.argv[2]
    dp = DomainParticipant(domain)
    svc = lambda name, q, r: Service(dp, node, name, q, r)
    lister = svc('list_parameters', C.ListParametersRequest, C.ListParametersReply)
    getter = svc('get_parameters', C.GetParametersRequest, C.GetParametersReply)
    describer = svc('describe_parameters', C.DescribeParametersRequest, C.DescribeParametersReply)
    setter = svc('set_parameters', C.SetParametersRequest, C.SetParametersReply)
    events = DataReader(dp, Topic(dp, 'rt/parameter_events', C.ParameterEvent), qos=QOS)
    target = DataWriter(dp, Topic(dp, 'rt/target', C.TargetObservation), qos=QOS)
    state = DataReader(dp, Topic(dp, 'rt/controller_state', C.ControllerState), qos=QOS)
    out = {'names': list(lister.call([], 0).result.names)}
    got = getter.call(['observation_timeout', 'control_rate', 'artifact', 'nope']).values
    out['get'] = [[v.type, v.double_value, v.string_value] for v in got]
    # A reply of about 300 kB (`ros2 param dump` of a large node): it goes in fragments.
    out['get_10000'] = len(getter.call(['duration'] * 10000, timeout=30.0).values)
    # One name over the node's bound (param_server::REQUEST_NAMES): an empty reply, refused in its log.
    out['get_10001'] = len(getter.call(['duration'] * 10001, timeout=30.0).values)
    described = describer.call(['observation_timeout', 'artifact']).descriptors
    out['describe'] = [{'name': d.name, 'type': d.type, 'read_only': d.read_only, 'description': d.description,
                        'range': [[r.from_value, r.to_value] for r in d.floating_point_range]} for d in described]
    time.sleep(1.0)
    out['follow_before'] = follow_time(target, state)
    results = setter.call([C.Parameter('observation_timeout', value(3, 2.5)), C.Parameter('artifact', value(4, 'x')),
                           C.Parameter('observation_timeout', value(3, -1.0)),
                           C.Parameter('observation_timeout', value(4, 'soon'))]).results
    out['set'] = [[r.successful, r.reason] for r in results]
    out['events'] = []
    for _ in range(100):
        for e in events.take(N=10):
            out['events'] += [[e.node, p.name, p.value.double_value] for p in e.changed_parameters]
        if out['events']:
            break
        time.sleep(0.02)
    out['get_after'] = getter.call(['observation_timeout']).values[0].double_value
    time.sleep(1.0)
    out['follow_after'] = follow_time(target, state)
    # A decision-tree threshold: -p gave the lost-target wait; a narrower entry angle than the
    # observation's 0.05 rad keeps the robot rotating.
    tree = 'decision_tree.rotate_to_follow.angle_below'
    out['get_tree'] = [v.double_value for v in getter.call([tree, 'decision_tree.follow_to_rotate.lost_for']).values]
    d = describer.call([tree]).descriptors[0]
    out['describe_tree'] = {'read_only': d.read_only, 'description': d.description,
                            'range': [[r.from_value, r.to_value] for r in d.floating_point_range]}
    out['set_tree'] = setter.call([C.Parameter(tree, value(3, 0.01))]).results[0].successful
    out['follow_tree'] = follow_time(target, state)
    print(json.dumps(out))


main()
