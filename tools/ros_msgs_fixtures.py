"""Reference type hashes and CDR bytes for the msgs crate, from rosbags (PyPI), a third-party
ROS 2 type system and CDR serialiser, and from Eclipse Cyclone DDS's Python binding (the DDS
of rmw_cyclonedds) for the types the nodes put on the wire.

    pip install rosbags==0.11.9 cyclonedds==11.0.1
    python3 tools/ros_msgs_fixtures.py > msgs/tests/fixtures/rosbags.json
"""
import json
from pathlib import Path

import numpy as np
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

ROOT = Path(__file__).resolve().parent.parent
ts = get_typestore(Stores.ROS2_JAZZY)
for f in sorted((ROOT / 'msgs/ros/multibrain_msgs/msg').glob('*.msg')):
    ts.register(get_types_from_msg(f.read_text(), f'multibrain_msgs/msg/{f.stem}'))

T = ts.types
time = T['builtin_interfaces/msg/Time']
header = lambda s, n, f: T['std_msgs/msg/Header'](stamp=time(sec=s, nanosec=n), frame_id=f)
dim = T['std_msgs/msg/MultiArrayDimension']
samples = {
    'builtin_interfaces/msg/Time': time(sec=12, nanosec=345678901),
    'std_msgs/msg/Float64': T['std_msgs/msg/Float64'](data=-0.1),
    'std_msgs/msg/String': T['std_msgs/msg/String'](data='follow'),
    'std_msgs/msg/Float64MultiArray': T['std_msgs/msg/Float64MultiArray'](
        layout=T['std_msgs/msg/MultiArrayLayout'](dim=[dim(label='hinges', size=3, stride=3)], data_offset=0),
        data=np.array([0.5, -1.0471975511965979, 0.0])),
    'sensor_msgs/msg/JointState': T['sensor_msgs/msg/JointState'](
        header=header(1, 500, 'base'), name=['h0', 'h1'], position=np.array([0.1, -0.2]),
        velocity=np.array([1.5, 0.0]), effort=np.array([], dtype=np.float64)),
    'rosgraph_msgs/msg/Clock': T['rosgraph_msgs/msg/Clock'](clock=time(sec=3, nanosec=16666667)),
    'geometry_msgs/msg/PoseStamped': T['geometry_msgs/msg/PoseStamped'](
        header=header(2, 0, 'world'),
        pose=T['geometry_msgs/msg/Pose'](position=T['geometry_msgs/msg/Point'](x=1.0, y=-2.0, z=0.03),
                                        orientation=T['geometry_msgs/msg/Quaternion'](x=0.0, y=0.0, z=0.7071067811865476, w=0.7071067811865476))),
    'multibrain_msgs/msg/TargetObservation': T['multibrain_msgs/msg/TargetObservation'](
        header=header(4, 250000000, 'core'), visible=True, angle=0.25, distance=4.5, all_reached=False),
    'multibrain_msgs/msg/ControllerState': T['multibrain_msgs/msg/ControllerState'](
        header=header(5, 0, ''), state='rotate', targets_reached=1, ignored_inputs=7,
        commands=np.array([0.25, -0.5])),
    'tf2_msgs/msg/TFMessage': T['tf2_msgs/msg/TFMessage'](transforms=[
        T['geometry_msgs/msg/TransformStamped'](
            header=header(6, 5, 'odom'), child_frame_id='core',
            transform=T['geometry_msgs/msg/Transform'](
                translation=T['geometry_msgs/msg/Vector3'](x=0.5, y=-1.25, z=0.04),
                rotation=T['geometry_msgs/msg/Quaternion'](x=0.0, y=0.0, z=0.6, w=0.8)))]),
    'visualization_msgs/msg/MarkerArray': T['visualization_msgs/msg/MarkerArray'](markers=[
        T['visualization_msgs/msg/Marker'](
            header=header(7, 0, 'world'), ns='targets', id=1, type=3, action=0,
            pose=T['geometry_msgs/msg/Pose'](position=T['geometry_msgs/msg/Point'](x=0.0, y=5.0, z=0.05),
                                            orientation=T['geometry_msgs/msg/Quaternion'](x=0.0, y=0.0, z=0.0, w=1.0)),
            scale=T['geometry_msgs/msg/Vector3'](x=0.5, y=0.5, z=0.1),
            color=T['std_msgs/msg/ColorRGBA'](r=1.0, g=0.5, b=0.0, a=0.75),
            lifetime=T['builtin_interfaces/msg/Duration'](sec=0, nanosec=0), frame_locked=False,
            points=[], colors=[], texture_resource='',
            texture=T['sensor_msgs/msg/CompressedImage'](header=header(0, 0, ''), format='', data=np.array([], dtype=np.uint8)),
            uv_coordinates=[], text='target 1', mesh_resource='',
            mesh_file=T['visualization_msgs/msg/MeshFile'](filename='', data=np.array([], dtype=np.uint8)),
            mesh_use_embedded_materials=False)]),
    'sensor_msgs/msg/Imu': T['sensor_msgs/msg/Imu'](
        header=header(9, 16666667, 'core'),
        orientation=T['geometry_msgs/msg/Quaternion'](x=0.9987502603949663, y=0.0, z=0.0, w=0.04997916927067833),
        orientation_covariance=np.zeros(9),
        angular_velocity=T['geometry_msgs/msg/Vector3'](x=0.0, y=0.0, z=0.0),
        angular_velocity_covariance=np.array([-1.0] + [0.0] * 8),
        linear_acceleration=T['geometry_msgs/msg/Vector3'](x=0.0, y=0.0, z=0.0),
        linear_acceleration_covariance=np.array([-1.0] + [0.0] * 8)),
    'rcl_interfaces/msg/Log': T['rcl_interfaces/msg/Log'](
        stamp=time(8, 9), level=20, name='robot1.controller_node', msg='switched to follow',
        file='controller.rs', function='run', line=42),
}
names = ['builtin_interfaces/msg/Time', 'std_msgs/msg/Header', 'std_msgs/msg/Float64', 'std_msgs/msg/String',
         'std_msgs/msg/MultiArrayDimension', 'std_msgs/msg/MultiArrayLayout', 'std_msgs/msg/Float64MultiArray',
         'sensor_msgs/msg/JointState', 'rosgraph_msgs/msg/Clock', 'geometry_msgs/msg/Point',
         'geometry_msgs/msg/Quaternion', 'geometry_msgs/msg/Pose', 'geometry_msgs/msg/PoseStamped',
         'multibrain_msgs/msg/TargetObservation', 'multibrain_msgs/msg/ControllerState',
         'builtin_interfaces/msg/Duration', 'geometry_msgs/msg/Vector3', 'sensor_msgs/msg/Imu', 'geometry_msgs/msg/Transform',
         'geometry_msgs/msg/TransformStamped', 'tf2_msgs/msg/TFMessage', 'std_msgs/msg/ColorRGBA',
         'sensor_msgs/msg/CompressedImage', 'visualization_msgs/msg/UVCoordinate', 'visualization_msgs/msg/MeshFile',
         'visualization_msgs/msg/Marker', 'visualization_msgs/msg/MarkerArray', 'rcl_interfaces/msg/Log']

# Cyclone DDS: the same samples through its own XCDR1 serialiser.
from cyclone_types import Dim as CDim, Float64MultiArray as CArray, Header as CHeader  # noqa: E402
from cyclone_types import JointState as CJointState, Layout as CLayout, TargetObservation as CTarget  # noqa: E402
from cyclone_types import Time as CTime  # noqa: E402
import cyclone_types as C  # noqa: E402

cyclone = {
    'std_msgs/msg/Float64MultiArray': CArray(CLayout([CDim('hinges', 3, 3)], 0), [0.5, -1.0471975511965979, 0.0]),
    'sensor_msgs/msg/JointState': CJointState(CHeader(CTime(1, 500), 'base'), ['h0', 'h1'], [0.1, -0.2], [1.5, 0.0], []),
    'multibrain_msgs/msg/TargetObservation': CTarget(CHeader(CTime(4, 250000000), 'core'), True, 0.25, 4.5, False),
    'tf2_msgs/msg/TFMessage': C.TFMessage([C.TransformStamped(
        CHeader(CTime(6, 5), 'odom'), 'core', C.Transform(C.Vector3(0.5, -1.25, 0.04), C.Quaternion(0.0, 0.0, 0.6, 0.8)))]),
    'visualization_msgs/msg/MarkerArray': C.MarkerArray([C.Marker(
        CHeader(CTime(7, 0), 'world'), 'targets', 1, 3, 0,
        C.Pose(C.Point(0.0, 5.0, 0.05), C.Quaternion(0.0, 0.0, 0.0, 1.0)), C.Vector3(0.5, 0.5, 0.1),
        C.ColorRGBA(1.0, 0.5, 0.0, 0.75), C.Duration(0, 0), False, [], [], '',
        C.CompressedImage(CHeader(CTime(0, 0), ''), '', []), [], 'target 1', '', C.MeshFile('', []), False)]),
    'rcl_interfaces/msg/Log': C.Log(CTime(8, 9), 20, 'robot1.controller_node', 'switched to follow', 'controller.rs', 'run', 42),
}

out = {
    'tool': 'rosbags (Stores.ROS2_JAZZY)',
    'hashes': {n: ts.hash_rihs01(n) for n in names},
    'cdr': {n: bytes(ts.serialize_cdr(m, n)).hex() for n, m in samples.items()},
    'cyclonedds_cdr': {n: m.serialize().hex() for n, m in cyclone.items()},
}
print(json.dumps(out, indent=1, sort_keys=True))
