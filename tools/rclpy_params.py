"""Parameter requests with large replies against a running node, from ROS 2 Jazzy's own Python
client (rclpy on rmw_fastrtps_cpp, Fast DDS: ROS 2's default middleware; PyPI
`ros-jazzy-rclpy`, `ros-jazzy-rmw-fastrtps-cpp`, `ros-jazzy-rcl-interfaces`).

What `ros2 param describe` of several names and `ros2 param dump` do: list the node's names,
describe them all, get them all, get 100 (the names repeated) and then describe 4 again, each
reply waited for up to 10 s; the time from request to reply of the first describe and get of
every name is printed (ms, `ms_describe_all`, `ms_get_all`: figures, not checks). A describe of 8 names is a reply of about 1.3 kB, past one datagram at RustDDS's fallback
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


ELAPSED = {}


def call(node, service, name, request, wait=10.0, timed=None):
    """The reply to `request` on the node's service `name`, or None after `wait` seconds."""
    client = node.create_client(service, f"{sys.argv[2]}/{name}")
    if not client.wait_for_service(timeout_sec=wait):
        return None
    t0 = time.monotonic()
    future = client.call_async(request)
    end = t0 + wait
    while not future.done() and time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.001)
    if timed and future.done():
        ELAPSED[timed] = round(1000 * (time.monotonic() - t0), 1)
    return future.result() if future.done() else None


def main():
    rclpy.init()
    node = rclpy.create_node("multibrain_rclpy_params")
    listed = call(node, ListParameters, "list_parameters", ListParameters.Request())
    names = list(listed.result.names) if listed else []
    report = {"names": len(names)}
    describe = DescribeParameters.Request(names=names)
    described = call(node, DescribeParameters, "describe_parameters", describe, timed="ms_describe_all")
    report["describe_all"] = None if described is None else len(described.descriptors)
    got = call(node, GetParameters, "get_parameters", GetParameters.Request(names=names), timed="ms_get_all")
    report["get_all"] = None if got is None else len(got.values)
    got = call(node, GetParameters, "get_parameters", GetParameters.Request(names=(names * 100)[:100]))
    report["get_100"] = None if got is None else len(got.values)
    again = call(node, DescribeParameters, "describe_parameters", DescribeParameters.Request(names=names[:4]))
    report["describe_4_after"] = None if again is None else len(again.descriptors)
    node.destroy_node()
    rclpy.shutdown()
    n = len(names)
    full = n and report == {"names": n, "describe_all": n, "get_all": n, "get_100": 100, "describe_4_after": 4}
    print(json.dumps({**report, **ELAPSED}))
    sys.exit(0 if full else 1)


if __name__ == "__main__":
    main()
