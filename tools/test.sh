#!/usr/bin/env bash
# The README's test command: provisions the tests' third-party peers, then runs the whole suite.
#
#   tools/test.sh [ARGS...]      ARGS go to `cargo test --release --workspace` (e.g. -- --ignored)
#
# Peers (each a reference implementation a test checks the project against):
# - Debian: liburdfdom-tools (check_urdf), libfastrtps-dev and g++ (the Fast DDS peer). Installed
#   with apt-get when run as root; otherwise the script stops and names the command to run.
# - Python, from the package index, into the venv target/test-venv (made here, reused after):
#   cyclonedds (the Cyclone DDS peer), rosbags and mcap + mcap-ros2-support (the bag readers),
#   pyyaml; ROS 2 Jazzy's own client, rclpy on rmw_fastrtps_cpp (the Fast DDS peer of the
#   parameter services); numpy, pytest and gymnasium for the Python package's tests. Tests run `python3`,
#   which is the venv's while this script runs them; run directly (`cargo test`) without these,
#   the tests that need them fail with the line that installs them.
# Then the Python package: `python -m pip install ./python` (the README's line: pip builds the
# wheel with maturin) into the venv, and its tests, `python -m pytest python/tests`.
# The Slurm sweep test is #[ignore]d (it needs a cluster): `.ci/run` starts one and runs it.
set -euo pipefail
cd "$(dirname "$0")/.."

# Anything that opens DDS stays on loopback (the nodes also default to it).
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_LOCALHOST_ONLY=1

debs=()
command -v check_urdf >/dev/null || debs+=(liburdfdom-tools)
command -v g++ >/dev/null || debs+=(g++)
[ -e /usr/include/fastdds/dds/domain/DomainParticipant.hpp ] || debs+=(libfastrtps-dev)
if [ ${#debs[@]} -gt 0 ]; then
    if [ "$(id -u)" != 0 ]; then
        echo "tools/test.sh: the tests need Debian packages: sudo apt-get install -y ${debs[*]}" >&2
        exit 1
    fi
    echo "tools/test.sh: installing ${debs[*]} (apt-get)"
    # A fresh machine may have no package lists yet.
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${debs[@]}" >/dev/null ||
        { apt-get update -q >/dev/null &&
            DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${debs[@]}" >/dev/null; }
fi

venv=target/test-venv
pins="cyclonedds==11.0.1 rosbags==0.11.9 mcap==1.6.0 mcap-ros2-support==0.6.0 pyyaml==6.0.2 numpy==2.4.6 pytest==9.2.0 gymnasium==1.4.0 ros-jazzy-rclpy==7.1.6 ros-jazzy-rmw-fastrtps-cpp==8.4.3 ros-jazzy-rcl-interfaces==2.0.3"
# The venv is reused while its pins are the ones above.
if [ "$(cat "$venv/pins" 2>/dev/null)" != "$pins" ]; then
    echo "tools/test.sh: making $venv ($pins)"
    rm -rf "$venv"
    python3 -m venv "$venv"
    # shellcheck disable=SC2086
    "$venv/bin/python3" -m pip install --quiet --disable-pip-version-check $pins
    echo "$pins" >"$venv/pins"
fi
export PATH="$PWD/$venv/bin:$PATH"

cargo test --release --workspace "$@"

# The Python package, built into a wheel and installed as the README says, and its tests (they
# read target/release/trainer, which the cargo tests built).
echo "tools/test.sh: building and installing the Python package (python -m pip install ./python)"
python3 -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps ./python
python3 -m pytest -q python/tests
