"""Writes a small rosbag2 MCAP bag with rosbags' own writer (a real third-party writer):
50 std_msgs/msg/Float64 on /x (data = i / 2) and 50 sensor_msgs/msg/JointState on
/joint_states (stamp i s + 7 ns, one joint `a` at position i), log times 1000 + i ns.

    python3 tools/write_bag_rosbags.py OUT_DIR
"""
import sys
from pathlib import Path

import numpy as np
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore

ts = get_typestore(Stores.ROS2_JAZZY)
T = ts.types
with Writer(Path(sys.argv[1]), version=9, storage_plugin=StoragePlugin.MCAP) as w:
    a = w.add_connection('/x', 'std_msgs/msg/Float64', typestore=ts)
    b = w.add_connection('/joint_states', 'sensor_msgs/msg/JointState', typestore=ts)
    for i in range(50):
        w.write(a, 1000 + i, ts.serialize_cdr(T['std_msgs/msg/Float64'](data=i * 0.5), 'std_msgs/msg/Float64'))
        stamp = T['builtin_interfaces/msg/Time'](sec=i, nanosec=7)
        js = T['sensor_msgs/msg/JointState'](
            header=T['std_msgs/msg/Header'](stamp=stamp, frame_id='f'),
            name=['a'],
            position=np.array([float(i)]),
            velocity=np.array([], dtype=np.float64),
            effort=np.array([], dtype=np.float64),
        )
        w.write(b, 1000 + i, ts.serialize_cdr(js, 'sensor_msgs/msg/JointState'))
