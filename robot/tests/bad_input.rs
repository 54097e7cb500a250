//! Malformed or impossible input gives an error that names the problem and the place.

use robot::body::standard;
use robot::prelude::*;

mod common;
use common::*;

fn body_error(yaml: &str) -> String {
    Body::from_yaml(yaml).expect_err("must be rejected").to_string()
}

fn says(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "`{msg}` should mention `{p}`");
    }
}

#[test]
fn overlapping_modules_name_both_places_and_the_cell() {
    // Core left -> brick -> front -> brick -> right -> brick comes back to... the cell in front of
    // the core's left arm: go left, turn back right twice to reach (1, 1, 0), where a module
    // reached from the front already sits.
    let yaml = "core:\n  front:\n    type: brick\n    left:\n      type: brick\n  left:\n    type: brick\n    right:\n      type: brick\n";
    let msg = body_error(yaml);
    println!("{msg}");
    says(&msg, &["core.left.right", "core.front.left", "(1, 1, 0)"]);
}

#[test]
fn unknown_module_type_names_the_line() {
    let msg = body_error("core:\n  front:\n    type: wheel\n");
    println!("{msg}");
    says(&msg, &["wheel", "line 3"]);
}

#[test]
fn a_hinge_with_two_children_is_rejected() {
    // A hinge has one slot; `front` beside `attachment` is a second child.
    let msg = body_error(
        "core:\n  left:\n    type: hinge\n    attachment: { type: brick }\n    front: { type: brick }\n",
    );
    println!("{msg}");
    says(&msg, &["core.left", "hinge has no slot `front`"]);
}

#[test]
fn misspelt_slot_and_bad_rotation_and_second_core() {
    let msg = body_error("core:\n  frnt: { type: brick }\n");
    says(&msg, &["frnt", "line 2"]);
    let msg = body_error("core:\n  back: { type: hinge, rotation: 4 }\n");
    says(&msg, &["core.back", "rotation"]);
    let msg = body_error("core:\n  back: { type: core }\n");
    says(&msg, &["core.back", "one core"]);
    let msg = body_error("core:\n  back: { type: brick, back: { type: brick } }\n");
    says(&msg, &["core.back", "brick has no slot `back`"]);
    let msg = body_error("core: [1, 2]\n");
    says(&msg, &["body"]);
    let msg =
        body_error("core: {}\nservo: { range: .nan, effort: 1, velocity: 1, armature: 0, kp: 1, kd: 0 }\n");
    says(&msg, &["servo", "range"]);
}

#[test]
fn nan_in_a_weight_names_the_field() {
    let body = standard::gecko();
    let mut rng = rng(1);
    let mut w = CpgWeights::random(&body, &mut rng, 1.0);
    w.oscillators[2].w_xy = f64::NAN;
    let spec = MultiBrain::fig3(CpgWeights::random(&body, &mut rng, 1.0), w.clone());
    let msg = robot::controller::Controller::new(&body, &spec)
        .expect_err("NaN")
        .to_string();
    println!("{msg}");
    says(&msg, &["follow", "oscillators[2].w_xy", "NaN"]);
    // The same from a YAML brain file.
    let yaml = serde_yaml::to_string(&w).unwrap();
    assert!(yaml.contains("w_xy: .nan"), "YAML writes NaN as .nan");
    let parsed: CpgWeights = serde_yaml::from_str(&yaml).unwrap();
    says(
        &parsed.validate(&body).unwrap_err().to_string(),
        &["oscillators[2].w_xy"],
    );
}

#[test]
fn a_brain_for_another_body_is_rejected() {
    let gecko = standard::gecko();
    let snake = standard::snake(3);
    let mut rng = rng(1);
    let w = CpgWeights::random(&gecko, &mut rng, 1.0);
    says(
        &w.validate(&snake).unwrap_err().to_string(),
        &["6 oscillators", "3 hinges"],
    );
    let mut w = CpgWeights::random(&snake, &mut rng, 1.0);
    w.couplings.push(robot::brain::Coupling {
        from: 0,
        to: 2,
        weight: 0.1,
    });
    // hinges 0 and 2 of the snake are 4 cells apart
    says(
        &w.validate(&snake).unwrap_err().to_string(),
        &["couplings[", "not neighbours"],
    );
}

#[test]
fn a_tree_naming_a_missing_brain_is_rejected() {
    let body = standard::gecko();
    let mut rng = rng(1);
    let mut spec = MultiBrain::fig3(
        CpgWeights::random(&body, &mut rng, 1.0),
        CpgWeights::random(&body, &mut rng, 1.0),
    );
    spec.tree.transitions[0].to = "folow".into();
    let msg = spec.validate(&body).unwrap_err().to_string();
    says(&msg, &["transitions[0]", "folow"]);
}

#[test]
fn bad_scenario_and_duration_are_errors_not_panics() {
    let body = standard::gecko();
    let mut rng = rng(1);
    let ctl = MultiBrain::single(
        "g",
        Brain {
            weights: CpgWeights::random(&body, &mut rng, 1.0),
            steering: None,
        },
    );
    let mut s = Scenario::one_target();
    s.targets[0][1] = f64::INFINITY;
    says(
        &simulate(&body, &ctl, &s, 1.0, &PhysicsConfig::default())
            .unwrap_err()
            .to_string(),
        &["targets[0]"],
    );
    says(
        &simulate(
            &body,
            &ctl,
            &Scenario::one_target(),
            f64::NAN,
            &PhysicsConfig::default(),
        )
        .unwrap_err()
        .to_string(),
        &["duration"],
    );
}
