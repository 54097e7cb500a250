//! Evaluation: one simulation (two for one reading of phase 2's follow task) gives an
//! individual's objectives.
//!
//! Phase 1 measures both objectives on one simulation with the target present and the
//! brain steered by it (the paper's brains do both "simultaneously"). Phase 2 measures one task
//! alone: `rotate` runs the brain blind (no target, no steering), `follow` with the target and
//! steering. The robot starts at the origin facing +x; the target is `evaluation.target`.
//! With `evaluation.chase_target` the follow task instead runs the brain in the Fig. 3 tree
//! beside the rotate brain phase 2 learned first, towards that target, and with
//! `evaluation.follow_alone` alone as well, scoring the lower of the two ([`setup`]).
//! A simulation the guard declares invalid (see `robot::simulate`) scores as a robot that
//! stood still (0 for both objectives) and is marked invalid in the run database.

use crate::params::{EvaluationParams, HeadingMeasure, RotationMeasure};
use crate::phase::Task;
use robot::body::Body;
use robot::brain::CpgWeights;
use robot::controller::{Brain, MultiBrain};
use robot::fitness::{
    follow_target, in_sight, net_rotation, righting, rotation, sample_camera_headings, sample_headings,
    sample_path, sample_ups, upright_headings,
};
use robot::scenario::Scenario;
use robot::{Trajectory, simulate};
use serde::{Deserialize, Serialize};

/// What one evaluation measured.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// Objective values (maximised): `[rotation, follow]` in phase 1, one value in phase 2.
    pub objectives: Vec<f64>,
    /// False when the physics guard declared the simulation invalid.
    pub valid: bool,
}

/// The rotation objective of a trajectory (rad).
pub fn rotation_of(traj: &Trajectory, ev: &EvaluationParams) -> f64 {
    let mut headings = match ev.heading {
        HeadingMeasure::Twist => sample_headings(traj, ev.sample_period),
        HeadingMeasure::Camera => sample_camera_headings(traj, ev.sample_period),
    };
    if let Some(min) = ev.upright {
        headings = upright_headings(&headings, &sample_ups(traj, ev.sample_period), min);
    }
    match ev.rotation {
        RotationMeasure::Sum => rotation(&headings),
        RotationMeasure::Net => net_rotation(&headings),
    }
}

/// The follow objective of a trajectory (Eq. 6, m), towards `target`. For phase 2's follow
/// task (`task`) a positive value is scaled by the share of samples with the target in sight
/// when `evaluation.sight` asks for it (with the core upright as `evaluation.upright` says,
/// else any way up); phase 1's one brain both turns and follows, so there Eq. 6 stands alone.
pub fn follow_of(traj: &Trajectory, target: [f64; 2], task: Option<Task>, ev: &EvaluationParams) -> f64 {
    let value = follow_target(&sample_path(traj, ev.sample_period), target, &ev.follow).value;
    match ev.sight {
        Some(cone) if value > 0.0 && task == Some(Task::Follow) => {
            let min_up = ev.upright.unwrap_or(-1.0);
            value * in_sight(traj, target, cone, min_up, ev.sample_period)
        }
        _ => value,
    }
}

/// The two-brain controller of a learned robot: the default Fig. 3 tree, the follow brain
/// steered with `evaluation.steering`.
pub fn fig3(rotate: CpgWeights, follow: CpgWeights, ev: &EvaluationParams) -> MultiBrain {
    let mut controller = MultiBrain::fig3(rotate, follow);
    let follow = controller.brains.get_mut(Task::Follow.name());
    follow.expect("MultiBrain::fig3 has the follow brain").steering = Some(ev.steering);
    controller
}

/// One simulation of an evaluation: the controller, and the scenario with its one target (none
/// for the rotate task).
pub type Simulation = (MultiBrain, Scenario);

/// The scenario with `target`, or none.
fn towards(target: Option<[f64; 2]>) -> Scenario {
    Scenario {
        targets: target.into_iter().collect(),
        ..Scenario::one_target()
    }
}

/// The simulations a task (or phase 1, `None`) is evaluated on: `weights` alone, towards
/// `evaluation.target` unless the task is rotate or righting (`evaluation.righting.poses`
/// starts on its back, blind). With `evaluation.chase_target` the follow
/// task runs `weights` as the follow brain of [`fig3`] beside `rotate` (the rotate brain phase
/// 2 learned on the body; needed then, else unused) towards that target instead, and with
/// `evaluation.follow_alone` alone as well, after the tree.
pub fn setup(
    weights: CpgWeights,
    task: Option<Task>,
    ev: &EvaluationParams,
    rotate: Option<&CpgWeights>,
) -> Vec<Simulation> {
    let mut simulations = Vec::new();
    if task == Some(Task::Right) {
        let brain = MultiBrain::single(
            Task::Right.name(),
            Brain {
                weights,
                steering: None,
            },
        );
        let poses =
            (0..u64::from(ev.righting.poses)).map(|k| Scenario::on_its_back_within(k, ev.righting.spread));
        return poses.map(|pose| (brain.clone(), pose)).collect();
    }
    let chase = ev.chase_target.filter(|_| task == Some(Task::Follow));
    if let Some(target) = chase {
        let rotate = rotate.expect("the follow task with a chase target needs the learned rotate brain");
        simulations.push((fig3(rotate.clone(), weights.clone(), ev), towards(Some(target))));
    }
    if chase.is_none() || ev.follow_alone {
        let sees_target = task != Some(Task::Rotate);
        let brain = Brain {
            weights,
            steering: sees_target.then_some(ev.steering),
        };
        let name = task.map_or("evolve", Task::name);
        simulations.push((
            MultiBrain::single(name, brain),
            towards(sees_target.then_some(ev.target)),
        ));
    }
    simulations
}

/// The objectives of one valid simulation of `task` (or phase 1) with `scenario`.
fn objectives_of(
    traj: &Trajectory,
    scenario: &Scenario,
    task: Option<Task>,
    ev: &EvaluationParams,
) -> Vec<f64> {
    let follow = || follow_of(traj, scenario.targets[0], task, ev);
    match task {
        None => vec![rotation_of(traj, ev), follow()],
        Some(Task::Rotate) => vec![rotation_of(traj, ev)],
        Some(Task::Follow) => vec![follow()],
        Some(Task::Right) => vec![righting(&sample_ups(traj, ev.sample_period))],
    }
}

/// Simulated seconds of each of [`setup`]'s simulations of `task`.
pub fn duration(task: Option<Task>, ev: &EvaluationParams) -> f64 {
    match task {
        Some(Task::Right) => ev.righting.duration,
        _ => ev.duration,
    }
}

/// Simulates `weights` on `body` for phase 1 (`task` = `None`: both objectives) or one task,
/// on each of [`setup`]'s simulations (`rotate` as there); each objective is the lowest the
/// simulations scored, and an evaluation with an invalid simulation is invalid.
pub fn evaluate(
    body: &Body,
    weights: CpgWeights,
    task: Option<Task>,
    ev: &EvaluationParams,
    rotate: Option<&CpgWeights>,
) -> Evaluation {
    let mut lowest: Option<Vec<f64>> = None;
    for (controller, scenario) in setup(weights, task, ev, rotate) {
        let traj = simulate(body, &controller, &scenario, duration(task, ev), &ev.physics)
            .expect("decoded bodies and brains always validate");
        if !traj.is_valid() {
            let n = if task.is_some() { 1 } else { 2 };
            return Evaluation {
                objectives: vec![0.0; n],
                valid: false,
            };
        }
        let scored = objectives_of(&traj, &scenario, task, ev);
        lowest = Some(match lowest {
            None => scored,
            Some(low) => low.into_iter().zip(scored).map(|(l, s)| l.min(s)).collect(),
        });
    }
    Evaluation {
        objectives: lowest.expect("every evaluation runs at least one simulation"),
        valid: true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::ExperimentParams;
    use robot::artifact::Artifact;

    #[test]
    fn sight_scales_only_phase_2_follow_by_the_share_in_sight() {
        // The camera candidate's seed-1 follow brain walks towards (5, 0) with its camera
        // swinging (in sight 16 % of 50 s at 0.8 rad, `trainer check`).
        let a = Artifact::from_yaml(include_str!("../../params/robots/paper/camera/seed-01.yaml")).unwrap();
        let w = a.controller.brains["follow"].weights.clone();
        let mut ev = ExperimentParams::from_yaml(include_str!("../../params/paper_sight.yaml"))
            .unwrap()
            .evaluation;
        ev.physics = a.physics.clone();
        let with = evaluate(&a.body, w.clone(), Some(Task::Follow), &ev, None);
        let phase1_with = evaluate(&a.body, w.clone(), None, &ev, None);
        ev.sight = None;
        let without = evaluate(&a.body, w.clone(), Some(Task::Follow), &ev, None);
        let phase1_without = evaluate(&a.body, w.clone(), None, &ev, None);
        let [(controller, scenario)] = &setup(w, Some(Task::Follow), &ev, None)[..] else {
            panic!("the follow brain alone is one simulation")
        };
        let traj = simulate(&a.body, controller, scenario, ev.duration, &ev.physics).unwrap();
        let share = in_sight(&traj, ev.target, 0.8, 0.0, ev.sample_period);
        assert!(
            without.objectives[0] > 0.5 && share > 0.05 && share < 0.3,
            "{without:?} {share}"
        );
        assert_eq!(with.objectives[0], without.objectives[0] * share);
        assert_eq!(phase1_with, phase1_without);
    }

    /// A committed robot artifact and an experiment file's evaluation, with the artifact's physics.
    fn robot_and_evaluation(artifact: &str, params: &str) -> (Artifact, EvaluationParams) {
        let a = Artifact::from_yaml(artifact).unwrap();
        let mut ev = ExperimentParams::from_yaml(params).unwrap().evaluation;
        ev.physics = a.physics.clone();
        (a, ev)
    }

    #[test]
    fn a_chase_target_runs_phase_2_follow_in_the_fig3_tree_beside_the_rotate_brain() {
        // The quick camera candidate's seed-2 robot (30 of 30 one-target trials).
        let (a, mut ev) = robot_and_evaluation(
            include_str!("../../params/robots/quick/camera/seed-02.yaml"),
            include_str!("../../params/quick_camera.yaml"),
        );
        let (rotate, follow) = (
            &a.controller.brains["rotate"].weights,
            &a.controller.brains["follow"].weights,
        );
        let before: Vec<Evaluation> = [None, Some(Task::Rotate), Some(Task::Follow)]
            .map(|t| evaluate(&a.body, follow.clone(), t, &ev, None))
            .into();
        ev.chase_target = Some([-5.0, 0.0]);
        // Phase 1 and the rotate task are unchanged.
        assert_eq!(
            evaluate(&a.body, follow.clone(), None, &ev, Some(rotate)),
            before[0]
        );
        assert_eq!(
            evaluate(&a.body, follow.clone(), Some(Task::Rotate), &ev, Some(rotate)),
            before[1]
        );
        // The follow task runs the artifact's own controller towards the target behind it.
        let [(controller, scenario)] = &setup(follow.clone(), Some(Task::Follow), &ev, Some(rotate))[..]
        else {
            panic!("the chase target alone is one simulation")
        };
        assert_eq!(*controller, a.controller);
        assert_eq!(scenario.targets, vec![[-5.0, 0.0]]);
        let traj = simulate(&a.body, controller, scenario, ev.duration, &ev.physics).unwrap();
        let state = |k: usize| traj.states[usize::from(traj.samples[k].state)].as_str();
        let switch = (0..traj.samples.len()).find(|&k| state(k) == "follow").unwrap();
        assert_eq!(state(0), "rotate");
        let turned = traj.samples[switch].yaw.rem_euclid(std::f64::consts::TAU);
        assert!(
            (turned - std::f64::consts::PI).abs() < 0.5,
            "{turned} rad at the switch"
        );
        let by_hand = follow_target(&sample_path(&traj, ev.sample_period), [-5.0, 0.0], &ev.follow).value;
        let chased = evaluate(&a.body, follow.clone(), Some(Task::Follow), &ev, Some(rotate));
        assert_eq!(chased.objectives, vec![by_hand]);
        assert_ne!(chased, before[2]);
    }

    #[test]
    fn follow_alone_scores_the_lower_of_the_tree_and_the_brain_alone() {
        // The quick "chase" seed-3 robot: 30 of 30 in the chase, but its follow brain alone
        // goes nowhere from rest (docs/RESULTS.md).
        let (a, mut ev) = robot_and_evaluation(
            include_str!("../../params/robots/quick/chase/seed-03.yaml"),
            include_str!("../../params/quick.yaml"),
        );
        let (rotate, follow) = (
            &a.controller.brains["rotate"].weights,
            &a.controller.brains["follow"].weights,
        );
        // The tree towards the chase target first, then the brain alone towards the target ahead.
        let simulations = setup(follow.clone(), Some(Task::Follow), &ev, Some(rotate));
        let alone = Brain {
            weights: follow.clone(),
            steering: Some(ev.steering),
        };
        assert_eq!(simulations.len(), 2);
        assert_eq!(simulations[0].0, a.controller);
        assert_eq!(simulations[0].1.targets, vec![[-5.0, 0.0]]);
        assert_eq!(simulations[1].0, MultiBrain::single("follow", alone));
        assert_eq!(simulations[1].1.targets, vec![ev.target]);
        let both = evaluate(&a.body, follow.clone(), Some(Task::Follow), &ev, Some(rotate));
        let phase1 = evaluate(&a.body, follow.clone(), None, &ev, Some(rotate));
        let rotation = evaluate(&a.body, rotate.clone(), Some(Task::Rotate), &ev, Some(rotate));
        ev.follow_alone = false;
        let tree = evaluate(&a.body, follow.clone(), Some(Task::Follow), &ev, Some(rotate));
        ev.chase_target = None;
        let by_itself = evaluate(&a.body, follow.clone(), Some(Task::Follow), &ev, None);
        // In the tree it gains 0.62 m towards the target behind; alone it stays put.
        assert!(
            tree.objectives[0] > 0.5 && by_itself.objectives[0].abs() < 0.05,
            "{tree:?} {by_itself:?}"
        );
        assert_eq!(
            both.objectives,
            vec![tree.objectives[0].min(by_itself.objectives[0])]
        );
        assert!(both.valid && tree.valid && by_itself.valid);
        // Phase 1 and the rotate task still run one simulation each, as without the key.
        assert_eq!(evaluate(&a.body, follow.clone(), None, &ev, None), phase1);
        assert_eq!(
            evaluate(&a.body, rotate.clone(), Some(Task::Rotate), &ev, None),
            rotation
        );
    }
}
