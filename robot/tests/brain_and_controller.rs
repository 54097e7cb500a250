//! The CPG against Revolve2's, and the decision tree of Fig. 3.

use robot::body::standard;
use robot::brain::{Coupling, Cpg, CpgWeights, Oscillator, Side, steering_gain};
use robot::controller::{
    Brain, Condition, Controller, DecisionTree, FOLLOW, Fig3, Observation, RIGHT, ROTATE, Righting, STOP,
    TargetObservation, Transition, tilt_of,
};
use robot::prelude::*;

mod common;
use common::*;
use std::f64::consts::PI;

/// Revolve2 writes its CPG as x' = W x with W[i][n+i] = w_i, W[n+i][i] = -w_i and, for a
/// neighbour pair (a, b), W[a][b] = w_ab, W[b][a] = -w_ab. In our terms: w_yx = w_i,
/// w_xy = -w_i, and couplings b -> a (w_ab) and a -> b (-w_ab).
#[test]
fn cpg_states_equal_revolve2_for_its_weights() {
    let fx = fixture("cpg_trajectory_v1_gecko");
    // Our body's hinge order differs from Revolve2's cpg_index; map through module paths.
    let body = standard::gecko();
    let ours = cpg_index_to_hinge(&body, &fixture("v1_gecko"));
    let n = body.hinge_count();
    for case in fx["cases"].as_array().unwrap() {
        let mut osc = vec![
            Oscillator {
                w_yx: 0.0,
                w_xy: 0.0,
                w_out: 1.0,
                bias_x: 0.0,
                bias_y: 0.0
            };
            n
        ];
        for (c, w) in case["internal_weights"].as_array().unwrap().iter().enumerate() {
            let w = w.as_f64().unwrap();
            osc[ours[&c]] = Oscillator {
                w_yx: w,
                w_xy: -w,
                ..osc[ours[&c]]
            };
        }
        let mut couplings = Vec::new();
        for e in case["external_weights"].as_array().unwrap() {
            let (a, b, w) = (
                ours[&(e[0].as_u64().unwrap() as usize)],
                ours[&(e[1].as_u64().unwrap() as usize)],
                e[2].as_f64().unwrap(),
            );
            couplings.push(Coupling {
                from: b,
                to: a,
                weight: w,
            });
            couplings.push(Coupling {
                from: a,
                to: b,
                weight: -w,
            });
        }
        let mut cpg = Cpg::new(
            &body,
            &CpgWeights {
                oscillators: osc,
                couplings,
            },
        )
        .unwrap();
        let mut worst = 0.0f64;
        let steps = case["states_after_step"].as_array().unwrap();
        for expected in steps {
            cpg.advance(0.05);
            for c in 0..n {
                let h = ours[&c];
                for (i, j) in [(h, c), (n + h, n + c)] {
                    worst = worst.max((cpg.state()[i] - expected[j].as_f64().unwrap()).abs());
                }
            }
        }
        println!(
            "case {}: {} steps, largest state difference {worst:.2e}",
            case["name"],
            steps.len()
        );
        assert!(worst < 1e-12, "{worst}");
    }
}

#[test]
fn an_uncoupled_oscillator_runs_at_its_weight_in_rad_per_s() {
    // x' = w y, y' = -w x from (a, -a): x(t) = a (cos wt - sin wt) = a sqrt2 cos(wt + pi/4).
    let body = standard::snake(1);
    let w = 2.0;
    let weights = CpgWeights {
        oscillators: vec![Oscillator {
            w_yx: w,
            w_xy: -w,
            w_out: 1.0,
            bias_x: 0.0,
            bias_y: 0.0,
        }],
        couplings: vec![],
    };
    let mut cpg = Cpg::new(&body, &weights).unwrap();
    let dt = 1.0 / 60.0;
    let a = std::f64::consts::FRAC_1_SQRT_2;
    for k in 1..=600 {
        cpg.advance(dt);
        let t = k as f64 * dt;
        let x = a * ((w * t).cos() - (w * t).sin());
        assert!(
            (cpg.state()[0] - x).abs() < 1e-6,
            "t = {t}: {} vs {x}",
            cpg.state()[0]
        );
    }
    // Output: tanh(w_out x) * range.
    let mut out = Vec::new();
    cpg.targets(None, 1.0, &mut out);
    assert!((out[0] - cpg.state()[0].tanh() * body.servo().range).abs() < 1e-15);
}

#[test]
fn steering_damps_the_side_of_the_target() {
    assert_eq!(steering_gain(0.0, 1.0), 1.0);
    assert!((steering_gain(PI / 2.0, 1.0) - 0.5).abs() < 1e-15);
    assert!((steering_gain(-PI / 2.0, 2.0) - 0.25).abs() < 1e-15);
    assert_eq!(steering_gain(PI, 1.0), 0.0);
    let body = standard::gecko();
    let weights = CpgWeights::random(&body, &mut rng(3), 1.0);
    let mut cpg = Cpg::new(&body, &weights).unwrap();
    cpg.advance(0.1);
    let (mut free, mut left, mut right) = (Vec::new(), Vec::new(), Vec::new());
    cpg.targets(None, 1.0, &mut free);
    cpg.targets(Some(PI / 2.0), 1.0, &mut left);
    cpg.targets(Some(-PI / 2.0), 1.0, &mut right);
    let sides = cpg.sides().to_vec();
    assert_eq!(
        sides.iter().filter(|s| **s == Side::Left).count(),
        2,
        "gecko: two left legs"
    );
    assert_eq!(sides.iter().filter(|s| **s == Side::Right).count(), 2);
    for i in 0..free.len() {
        let (l, r) = match sides[i] {
            Side::Left => (0.5, 1.0),
            Side::Right => (1.0, 0.5),
            Side::Middle => (1.0, 1.0),
        };
        assert!((left[i] - free[i] * l).abs() < 1e-15 && (right[i] - free[i] * r).abs() < 1e-15);
    }
}

fn seen(angle: f64, distance: f64) -> Observation {
    Observation {
        target: Some(TargetObservation { angle, distance }),
        lost_for: 0.0,
        all_reached: false,
        tilt: 0.0,
    }
}

#[test]
fn fig3_tree_rotates_follows_stops_and_searches_again() {
    let body = standard::gecko();
    let mut rng = rng(1);
    let spec = MultiBrain::fig3(
        CpgWeights::random(&body, &mut rng, 1.0),
        CpgWeights::random(&body, &mut rng, 1.0),
    );
    let mut c = Controller::new(&body, &spec).unwrap();
    let dt = 1.0 / 60.0;
    assert_eq!(c.state(), "rotate");
    assert_eq!(c.step(&seen(1.0, 5.0), dt).state, "rotate");
    assert_eq!(
        c.step(&seen(0.5, 5.0), dt).state,
        "rotate",
        "0.5 rad is not under the 0.2 rad threshold"
    );
    assert_eq!(c.step(&seen(0.1, 5.0), dt).state, "follow");
    assert_eq!(
        c.step(&seen(0.5, 4.0), dt).state,
        "follow",
        "hysteresis: keep following up to 0.8 rad"
    );
    assert_eq!(c.step(&seen(0.9, 4.0), dt).state, "rotate");
    c.step(&seen(0.0, 4.0), dt);
    // Lost for a while: back to search, not a stale chase.
    let lost = |t| Observation {
        target: None,
        lost_for: t,
        all_reached: false,
        tilt: 0.0,
    };
    assert_eq!(c.step(&lost(0.5), dt).state, "follow");
    assert_eq!(c.step(&lost(1.5), dt).state, "rotate");
    c.step(&seen(0.0, 1.0), dt);
    let out = c.step(&seen(0.0, 0.2), dt);
    assert_eq!((out.state, out.reached), (STOP, true));
    assert!(
        out.targets.iter().all(|&t| t == 0.0),
        "stop holds the hinges at neutral"
    );
    // Next target exists: search again; none left: stay stopped.
    let done = Observation {
        target: None,
        lost_for: 0.0,
        all_reached: true,
        tilt: 0.0,
    };
    assert_eq!(c.step(&done, dt).state, STOP);
    assert_eq!(c.step(&seen(2.0, 3.0), dt).state, "rotate");
}

#[test]
fn a_trees_thresholds_are_named_by_edge_and_kind_and_can_be_set() {
    let mut tree = DecisionTree::fig3(ROTATE, FOLLOW, Fig3::default());
    // A second edge between the same states, with two numbers of one kind.
    tree.transitions.push(Transition {
        from: "follow".into(),
        to: "rotate".into(),
        when: Condition::All(vec![
            Condition::TimeInStateAbove(5.0),
            Condition::Not(Box::new(Condition::TimeInStateAbove(9.0))),
        ]),
        reached: false,
    });
    let named: Vec<(String, &str, f64)> = tree
        .thresholds()
        .into_iter()
        .map(|t| (t.name, t.kind, t.value))
        .collect();
    let want = [
        ("rotate_to_follow.angle_below", "angle_below", 0.2),
        ("follow_to_stop.distance_below", "distance_below", 0.3),
        ("follow_to_rotate.angle_above", "angle_above", 0.8),
        ("follow_to_rotate.lost_for", "lost_for", 1.0),
        (
            "follow_to_rotate_2.time_in_state_above",
            "time_in_state_above",
            5.0,
        ),
        (
            "follow_to_rotate_2.time_in_state_above_2",
            "time_in_state_above",
            9.0,
        ),
    ];
    let want: Vec<(String, &str, f64)> = want.iter().map(|&(n, k, v)| (n.into(), k, v)).collect();
    assert_eq!(named, want);
    // Setting one changes that number only; an unknown name changes nothing.
    assert!(tree.set_threshold("follow_to_rotate.lost_for", 2.5));
    assert!(!tree.set_threshold("follow_to_rotate.lost_for_2", 7.0));
    let mut expected = DecisionTree::fig3(
        ROTATE,
        FOLLOW,
        Fig3 {
            lost: 2.5,
            ..Fig3::default()
        },
    );
    expected.transitions.push(tree.transitions[4].clone());
    assert_eq!(tree, expected);
    // The controller's own tree: a wider entry angle takes effect at once.
    let body = standard::gecko();
    let w = CpgWeights::random(&body, &mut rng(1), 1.0);
    let mut c = Controller::new(&body, &MultiBrain::fig3(w.clone(), w)).unwrap();
    assert_eq!(c.step(&seen(0.5, 5.0), 1.0 / 60.0).state, "rotate");
    assert!(c.set_threshold("rotate_to_follow.angle_below", 0.6));
    assert_eq!(c.step(&seen(0.5, 5.0), 1.0 / 60.0).state, "follow");
}

#[test]
fn a_newly_entered_brain_starts_from_its_initial_state() {
    let body = standard::gecko();
    let mut rng = rng(1);
    let w = CpgWeights::random(&body, &mut rng, 1.0);
    let spec = MultiBrain::fig3(w.clone(), w.clone());
    let mut c = Controller::new(&body, &spec).unwrap();
    let dt = 1.0 / 60.0;
    let first = c.step(&seen(1.0, 5.0), dt).targets.to_vec();
    for _ in 0..30 {
        c.step(&seen(1.0, 5.0), dt);
    }
    // Entering `follow` (same weights, no steering at angle 0) repeats the rotate brain's first step.
    let entered = c.step(&seen(0.0, 5.0), dt);
    assert_eq!(entered.state, "follow");
    assert_eq!(entered.targets, first.as_slice());
}

#[test]
fn controller_yaml_round_trips_and_reads_by_hand() {
    let body = standard::gecko();
    let mut rng = rng(1);
    let spec = MultiBrain::fig3(
        CpgWeights::random(&body, &mut rng, 1.0),
        CpgWeights::random(&body, &mut rng, 1.0),
    );
    let yaml = serde_yaml::to_string(&spec).unwrap();
    assert_eq!(serde_yaml::from_str::<MultiBrain>(&yaml).unwrap(), spec);
    let tree: DecisionTree = serde_yaml::from_str(
        "initial: rotate\ntransitions:\n  - { from: rotate, to: follow, when: { angle_below: 0.2 } }\n  - { from: follow, to: stop, when: { all: [ visible, { distance_below: 0.3 } ] }, reached: true }\n  - { from: stop, to: rotate, when: { not: all_reached } }\n",
    )
    .unwrap();
    assert_eq!(tree.transitions[0].when, Condition::AngleBelow(0.2));
    assert_eq!(
        tree.transitions[1].when,
        Condition::All(vec![Condition::Visible, Condition::DistanceBelow(0.3)])
    );
    assert!(tree.transitions[1].reached);
    assert_eq!(
        tree.transitions[2].when,
        Condition::Not(Box::new(Condition::AllReached))
    );
}

#[test]
fn search_and_chase_runs_the_tree_in_simulation() {
    // A blind controller that only ever rotates (the target is behind a 0.05 rad threshold
    // it never meets) must stay in `rotate`; one that is told to stop at once must stop.
    let body = standard::gecko();
    let mut rng = rng(1);
    let w = CpgWeights::random(&body, &mut rng, 1.0);
    let mut spec = MultiBrain::fig3(w.clone(), w);
    spec.tree = DecisionTree::fig3(
        ROTATE,
        FOLLOW,
        Fig3 {
            enter: 1e-9,
            ..Fig3::default()
        },
    );
    let t = simulate(
        &body,
        &spec,
        &Scenario::one_target(),
        5.0,
        &PhysicsConfig::default(),
    )
    .unwrap();
    assert_eq!(t.states, vec!["rotate".to_string()]);
    spec.tree = DecisionTree::fig3(
        ROTATE,
        FOLLOW,
        Fig3 {
            enter: 1e-9,
            reach: 10.0,
            ..Fig3::default()
        },
    );
    spec.tree.transitions.insert(
        0,
        robot::controller::Transition {
            from: "rotate".into(),
            to: "follow".into(),
            when: Condition::Always,
            reached: false,
        },
    );
    let t = simulate(
        &body,
        &spec,
        &Scenario::two_targets(),
        2.0,
        &PhysicsConfig::default(),
    )
    .unwrap();
    // follow -> stop (target 1 within 10 m, reached) -> rotate -> follow -> stop (target 2) -> stays.
    assert_eq!(t.reached.len(), 2);
    assert_eq!(t.samples.last().unwrap().target, 2);
    assert_eq!(t.states[t.samples.last().unwrap().state as usize], STOP);
}

/// Observation `seen` with the core tilted by `tilt` rad.
fn tilted(angle: f64, distance: f64, tilt: f64) -> Observation {
    Observation {
        tilt,
        ..seen(angle, distance)
    }
}

#[test]
fn the_righting_tree_rights_from_any_state_and_searches_again_once_level_for_a_second() {
    let body = standard::gecko();
    let mut rng = rng(2);
    let mut w = || CpgWeights::random(&body, &mut rng, 1.0);
    let (rotate, follow, right) = (w(), w(), w());
    let spec = MultiBrain::fig3(rotate, follow).with_righting(
        Brain {
            weights: right,
            steering: None,
        },
        Righting::default(),
    );
    assert_eq!(spec.brains.len(), 3);
    let names: Vec<(String, f64)> = spec
        .tree
        .thresholds()
        .into_iter()
        .map(|t| (t.name, t.value))
        .collect();
    assert_eq!(names[0], ("any_to_right.tilt_above".to_string(), 1.75));
    assert_eq!(
        names[names.len() - 2..],
        [
            ("right_to_rotate.held_for".to_string(), 1.0),
            ("right_to_rotate.tilt_below".to_string(), 0.6)
        ]
    );
    let mut c = Controller::new(&body, &spec).unwrap();
    let dt = 1.0 / 60.0;
    // Upright, the tree is Fig. 3's: follow once the target is ahead.
    assert_eq!(c.step(&tilted(0.1, 5.0, 1.0), dt).state, FOLLOW);
    // Over: from follow (and from stop or rotate alike) to the righting brain at once.
    assert_eq!(c.step(&tilted(0.1, 5.0, 2.0), dt).state, RIGHT);
    // Still over: `any` does not leave the state it enters.
    assert_eq!(c.step(&tilted(0.1, 5.0, 3.0), dt).state, RIGHT);
    // Level for 50 steps, then a wobble past 0.6 rad: the second starts again.
    for _ in 0..50 {
        assert_eq!(c.step(&tilted(0.1, 5.0, 0.3), dt).state, RIGHT);
    }
    assert_eq!(c.step(&tilted(0.1, 5.0, 0.7), dt).state, RIGHT);
    for k in 0..59 {
        assert_eq!(c.step(&tilted(0.1, 5.0, 0.3), dt).state, RIGHT, "step {k}");
    }
    // Level for 1 s (60 steps of 1/60 s): back to the search, the tree's start.
    assert_eq!(c.step(&tilted(0.1, 5.0, 0.3), dt).state, ROTATE);
    // And from stop: a robot that has reached its target and rolls over rights itself.
    let mut c = Controller::new(&body, &spec).unwrap();
    c.step(&tilted(0.0, 4.0, 0.0), dt);
    assert_eq!(c.step(&tilted(0.0, 0.2, 0.0), dt).state, STOP);
    assert_eq!(c.step(&tilted(0.0, 0.2, 1.8), dt).state, RIGHT);
    // A second righting brain replaces the first and its edges.
    let again = spec
        .clone()
        .with_righting(spec.brains[RIGHT].clone(), Righting::default());
    assert_eq!(again, spec);
}

#[test]
fn tilt_is_the_angle_of_the_up_axis_from_the_vertical() {
    let half = |a: f64| [(a / 2.0).sin(), 0.0, 0.0, (a / 2.0).cos()];
    assert_eq!(tilt_of([0.0, 0.0, 0.0, 1.0]), 0.0);
    assert!((tilt_of(half(PI)) - PI).abs() < 1e-7);
    assert!((tilt_of(half(PI / 2.0)) - PI / 2.0).abs() < 1e-12);
    // A turn about the vertical tilts nothing.
    let yaw = [0.0, 0.0, (0.7f64).sin(), (0.7f64).cos()];
    assert!(tilt_of(yaw).abs() < 1e-7);
}

#[test]
fn held_for_must_be_a_whole_condition_and_any_is_only_a_from() {
    let body = standard::gecko();
    let mut rng = rng(3);
    let mut spec = MultiBrain::fig3(
        CpgWeights::random(&body, &mut rng, 1.0),
        CpgWeights::random(&body, &mut rng, 1.0),
    );
    let held = Condition::HeldFor {
        seconds: 1.0,
        when: Box::new(Condition::TiltBelow(0.5)),
    };
    spec.tree.transitions.push(Transition {
        from: "any".into(),
        to: ROTATE.into(),
        when: Condition::Not(Box::new(held)),
        reached: false,
    });
    let e = Controller::new(&body, &spec).err().unwrap().to_string();
    assert!(
        e.contains("transitions[4]: `held_for` must be the transition's whole condition"),
        "{e}"
    );
    spec.tree.transitions[4].when = Condition::Always;
    spec.tree.transitions[4].to = "any".into();
    let e = Controller::new(&body, &spec).err().unwrap().to_string();
    assert!(
        e.contains("transitions[4]: state `any` is not a brain or `stop`"),
        "{e}"
    );
    let brain = spec.brains[ROTATE].clone();
    spec.tree.transitions.pop();
    spec.brains.insert("any".into(), brain);
    let e = Controller::new(&body, &spec).err().unwrap().to_string();
    assert!(e.contains("`any` is reserved"), "{e}");
    // The YAML form of the righting edges.
    let tree: DecisionTree = serde_yaml::from_str(
        "initial: rotate\ntransitions:\n  - { from: any, to: right, when: { tilt_above: 1.75 } }\n  - { from: right, to: rotate, when: { held_for: { seconds: 1.0, when: { tilt_below: 0.6 } } } }\n",
    )
    .unwrap();
    assert_eq!(
        tree,
        DecisionTree::single(ROTATE).with_righting(RIGHT, Righting::default())
    );
}

/// The vector layout: per hinge w_yx, w_xy, w_out, bias_x, bias_y, then each neighbouring pair
/// a -> b and b -> a; worked on the gecko (6 hinges, 7 neighbouring pairs: 30 + 14 = 44 values).
#[test]
fn weights_go_to_a_vector_and_back_in_the_layout() {
    use rand::SeedableRng;
    let body = standard::gecko();
    assert_eq!(
        CpgWeights::vector_len(&body),
        5 * 6 + 2 * body.hinge_neighbours().len()
    );
    let w = CpgWeights::random(&body, &mut rand_chacha::ChaCha8Rng::seed_from_u64(3), 1.0);
    let v = w.to_vector(&body).unwrap();
    assert_eq!(v.len(), CpgWeights::vector_len(&body));
    let o = &w.oscillators[1];
    assert_eq!(v[5..10], [o.w_yx, o.w_xy, o.w_out, o.bias_x, o.bias_y]);
    let (a, b) = body.hinge_neighbours()[0];
    assert_eq!(
        (w.couplings[0].from, w.couplings[0].to, w.couplings[1].from),
        (a, b, b)
    );
    assert_eq!(v[30], w.couplings[0].weight);
    assert_eq!(CpgWeights::from_vector(&body, &v).unwrap(), w);
    let short = CpgWeights::from_vector(&body, &v[1..]).unwrap_err().to_string();
    assert!(
        short.contains("has 44 values") && short.contains("found 43"),
        "{short}"
    );
    let mut reversed = w.clone();
    reversed.couplings.reverse();
    assert!(reversed.to_vector(&body).is_err());
}
