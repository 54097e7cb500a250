"""Parameter requests with large replies against a running node, from ROS 2 Jazzy's own Python
client (rclpy on rmw_fastrtps_cpp, Fast DDS: ROS 2's default middleware; PyPI
`ros-jazzy-rclpy`, `ros-jazzy-rmw-fastrtps-cpp`, `ros-jazzy-rcl-interfaces`).

What `ros2 param describe` of several names and `ros2 param dump` do: list the node's names,
describe them all, get 30 (the names repeated) and then 4 again, each reply waited for up to
10 s. A describe of 8 names is a reply of about 1.3 kB, past one datagram at RustDDS's fallback
budget, so it goes in fragments.

    python3 tools/rclpy_params.py DOMAIN NODE

Prints a JSON summary: how many names and how many answers each request got (null: no reply).
Exit status 0 when every request was answered in full. Loopback only.
"""

import json
import os
import sys
import time

os.environ["ROS_DOMAIN_ID"] = sys.argv[1]
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.pop("ROS_LOCALHOST_ONLY", None)  # deprecated in Jazzy; the range above says it
os.environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")

import rclpy  # noqa: E402
from rcl_interfaces.srv import DescribeParameters, GetParameters, ListParameters  # noqa: E402


def call(node, service, name, request, wait=10.0):
    """The reply to `request` on the node's service `name`, or None after `wait` seconds."""
    client = node.create_client(service, f"{sys.argv[2]}/{name}")
    if not client.wait_for_service(timeout_sec=wait):
        return None
    future = client.call_async(request)
    end = time.monotonic() + wait
    while not future.done() and time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.05)
    return future.result() if future.done() else None


def main():
    rclpy.init()
    node = rclpy.create_node("multibrain_rclpy_params")
    listed = call(node, ListParameters, "list_parameters", ListParameters.Request())
    names = list(listed.result.names) if listed else []
    report = {"names": len(names)}
    described = call(node, DescribeParameters, "describe_parameters", DescribeParameters.Request(names=names))
    report["describe_all"] = None if described is None else len(described.descriptors)
    got = call(node, GetParameters, "get_parameters", GetParameters.Request(names=(names * 30)[:30]))
    report["get_30"] = None if got is None else len(got.values)
    again = call(node, DescribeParameters, "describe_parameters", DescribeParameters.Request(names=names[:4]))
    report["describe_4_after"] = None if again is None else len(again.descriptors)
    node.destroy_node()
    rclpy.shutdown()
    print(json.dumps(report))
    full = names and report == {"names": len(names), "describe_all": len(names), "get_30": 30, "describe_4_after": 4}
    sys.exit(0 if full else 1)


if __name__ == "__main__":
    main()
