//! The trajectory the Python package must reproduce bit for bit (python/tests/test_simulate.py):
//! the gecko driven by Revolve2's random CPG of seed 42, 5 s towards the paper's one target,
//! default physics. The fixture holds the brain as its weight vector (the package's layout:
//! per hinge `w_yx, w_xy, w_out, bias_x, bias_y`, then each neighbouring pair's couplings `a -> b`,
//! `b -> a`) and every sample's time, position and yaw, written with serde_json's round-trip
//! floats. Set `MULTIBRAIN_WRITE_FIXTURE=1` to write it again after a deliberate physics change.

mod common;

use common::root;
use robot::prelude::*;
use serde_json::{Value, json};

fn vector(w: &CpgWeights) -> Vec<f64> {
    let mut v: Vec<f64> = w
        .oscillators
        .iter()
        .flat_map(|o| [o.w_yx, o.w_xy, o.w_out, o.bias_x, o.bias_y])
        .collect();
    v.extend(w.couplings.iter().map(|c| c.weight));
    v
}

#[test]
fn the_python_fixture_is_this_build_s_trajectory() {
    let body = robot::body::standard::gecko();
    let controller = common::gait(&body, 42);
    let traj = simulate(
        &body,
        &controller,
        &Scenario::one_target(),
        5.0,
        &PhysicsConfig::default(),
    )
    .unwrap();
    let s = &traj.samples;
    let last = s.last().unwrap();
    let fixture = json!({
        "body": "gecko",
        "seed": 42,
        "seconds": 5.0,
        "weights": vector(&controller.brains["gait"].weights),
        "time": s.iter().map(|s| s.time).collect::<Vec<_>>(),
        "position": s.iter().map(|s| s.position).collect::<Vec<_>>(),
        "yaw": s.iter().map(|s| s.yaw).collect::<Vec<_>>(),
        "last_orientation": last.orientation,
        "last_joints": last.joints,
        "last_commands": last.commands,
        "reached": traj.reached,
        "valid": traj.is_valid(),
    });
    let path = root().join("robot/tests/fixtures/gecko_random42.json");
    if std::env::var_os("MULTIBRAIN_WRITE_FIXTURE").is_some() {
        std::fs::write(&path, serde_json::to_string(&fixture).unwrap() + "\n").unwrap();
    }
    let stored: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(
        stored,
        fixture,
        "{} is not this build's trajectory: after a deliberate physics change, MULTIBRAIN_WRITE_FIXTURE=1 cargo test --release -p robot --test trajectory_fixture",
        path.display()
    );
    assert!(s.len() == 301 && traj.is_valid());
}
