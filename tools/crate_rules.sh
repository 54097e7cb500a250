#!/usr/bin/env bash
# The crate rules of docs/ARCHITECTURE.md, checked on the normal (non-dev) dependency trees:
# robot knows neither evolution nor ROS (no ROS crate, no crate of ours); evo knows nothing of
# robots, databases, plots or ROS; trainer knows no ROS (no ROS crate, no msgs, bags or
# controller_node); msgs knows no robot; the Python package (multibrain_python) knows no ROS.
set -euo pipefail
cd "$(dirname "$0")/.."
ros='ros2-client|rustdds|cyclors|cyclonedds'
fail=0
check() { # crate, forbidden pattern, why
    local found
    found=$(cargo tree -p "$1" -e normal --prefix none --format '{p}' | awk '{print $1}' | sort -u |
        grep -vx "$1" | grep -Ex "$2" || true)
    if [ -n "$found" ]; then
        echo "crate rule broken: $1 depends on $(echo $found | tr '\n' ' ')($3)" >&2
        fail=1
    fi
}
check robot "$ros|trainer|msgs|bags|controller_node|multibrain" "robot knows neither evolution nor ROS"
check evo "$ros|robot|rusqlite|libsqlite3-sys|plotters|trainer|msgs|bags|controller_node|yaml_guard|multibrain" \
    "evo knows nothing of robots, databases, plots or ROS"
check trainer "$ros|msgs|bags|controller_node|multibrain" "trainer knows no ROS"
check cli_io "$ros|robot|evo|trainer|msgs|bags|controller_node|yaml_guard|multibrain" "cli_io is a leaf"
check msgs "robot|trainer|controller_node|multibrain" "msgs knows no robot"
check multibrain_python "$ros|msgs|bags|controller_node|multibrain" "the Python package knows no ROS"
# Outside text is read through yaml_guard (docs/ARCHITECTURE.md, "YAML in").
direct=$(grep -rln 'serde_yaml::from_str\|serde_yaml::from_slice\|serde_yaml::from_reader' \
    --include='*.rs' bags cli_io controller_node evo msgs python robot src trainer | grep -v '/tests/' || true)
if [ -n "$direct" ]; then
    echo "crate rule broken: serde_yaml parses text directly in $(echo $direct | tr '\n' ' ')(use yaml_guard::from_str)" >&2
    fail=1
fi
[ "$fail" = 0 ] && echo "crate rules hold: robot, evo, trainer, cli_io, msgs, python, YAML through yaml_guard"
exit "$fail"
