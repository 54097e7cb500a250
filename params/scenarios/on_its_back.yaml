# The paper's one-target scenario, target at (0, 5) m, with the robot starting on its back
# (rolled pi and pitched 0.2 rad, facing +x): a three-brain robot's tree switches at once from
# the search to its righting brain, and back to the search once it has been level for a second.
#   target/release/demo --artifact params/robots/paper/chase_alone_w3_right/seed-02.yaml \
#     --scenario params/scenarios/on_its_back.yaml
targets: [[0.0, 5.0]]
start: { x: 0.0, y: 0.0, heading: 0.0, roll: 3.141592653589793, pitch: 0.2 }
