//! Evaluation: the simulations of phase 1 or of a task give an individual's objectives.
//!
//! Phase 1 measures both objectives on one simulation with the target present and the
//! brain steered by it (the paper's brains do both "simultaneously"): Eq. 5 in its reading
//! and Eq. 6 towards `evaluation.target`. A task ([`crate::task::TaskSpec`], built in or
//! declared; [`crate::params::ExperimentParams::task`]) runs its runs, each from its starts:
//! the brain alone (blind unless the task has a target) or inside the robot's tree, and
//! scores each simulation with its measure ([`score`]); the objective is the lowest.
//! A simulation the guard declares invalid (see `robot::simulate`) scores as a robot that
//! stood still where it started, or lower ([`Measure::invalid_score`] of each objective's
//! measure: 0 for phase 1's two, -1 for righting), and is marked invalid in the run database.

use crate::params::{EvaluationParams, ExperimentParams, HeadingMeasure, RotationMeasure};
use crate::phase::Task;
use crate::task::{Measure, TaskRun, TaskSpec};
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

/// Eq. 6 of a trajectory towards `target` (m).
fn eq6(traj: &Trajectory, target: [f64; 2], ev: &EvaluationParams) -> f64 {
    follow_target(&sample_path(traj, ev.sample_period), target, &ev.follow).value
}

/// What `measure` scores `traj` of a simulation of `scenario` (its first target for the
/// measures taken towards one).
pub fn score(measure: Measure, traj: &Trajectory, scenario: &Scenario, ev: &EvaluationParams) -> f64 {
    let target = || scenario.targets[0];
    match measure {
        Measure::Rotation => rotation_of(traj, ev),
        Measure::Follow => eq6(traj, target(), ev),
        Measure::Sight => {
            let value = eq6(traj, target(), ev);
            let cone = ev.sight.expect("the parameters check that `sight` has its cone");
            if value > 0.0 {
                value * in_sight(traj, target(), cone, ev.upright.unwrap_or(-1.0), ev.sample_period)
            } else {
                value
            }
        }
        Measure::Righting => righting(&sample_ups(traj, ev.sample_period)),
    }
}

/// The two-brain controller of a learned robot: the default Fig. 3 tree, the follow brain
/// steered with `evaluation.steering`.
pub fn fig3(rotate: CpgWeights, follow: CpgWeights, ev: &EvaluationParams) -> MultiBrain {
    let mut controller = MultiBrain::fig3(rotate, follow);
    let follow = controller.brains.get_mut(robot::controller::FOLLOW);
    follow.expect("MultiBrain::fig3 has the follow brain").steering = Some(ev.steering);
    controller
}

/// The controller of a robot with `brains` learned in `learn.tasks` order (the paper's two
/// first): the Fig. 3 tree of `rotate` and `follow` ([`fig3`]), each further brain joined by
/// its task's edges ([`MultiBrain::with_brain`]) and steered when its task has a target.
pub fn robot_controller(brains: Vec<(Task, CpgWeights)>, params: &ExperimentParams) -> MultiBrain {
    let mut brains = brains.into_iter();
    let mut paper = || brains.next().expect("a robot has the paper's two brains first").1;
    let (rotate, follow) = (paper(), paper());
    let mut controller = fig3(rotate, follow, &params.evaluation);
    for (task, weights) in brains {
        let spec = params.task(&task).expect("the parameters check learn.tasks");
        controller = controller.with_brain(
            task.name(),
            brain(weights, &spec, &params.evaluation),
            &spec.edges,
        );
    }
    controller
}

/// A task's brain: steered with `evaluation.steering` when the task has a target, else blind.
pub fn brain(weights: CpgWeights, spec: &TaskSpec, ev: &EvaluationParams) -> Brain {
    Brain {
        weights,
        steering: spec.steered().then_some(ev.steering),
    }
}

/// One simulation of an evaluation: the controller, and the scenario with its one target (none
/// for the rotate task).
pub type Simulation = (MultiBrain, Scenario);

/// The robot's controller with the brain being evaluated as its task's: what a task's runs
/// in the tree run ([`TaskRun::tree`]).
pub type TreeOf<'a> = &'a (dyn Fn(CpgWeights) -> MultiBrain + Sync);

/// A task to evaluate a brain for.
#[derive(Clone, Copy)]
pub struct Job<'a> {
    /// Its name (the brain's).
    pub task: &'a Task,
    /// What it simulates and measures.
    pub spec: &'a TaskSpec,
    /// For its runs in the tree; needed then, else unused.
    pub tree: Option<TreeOf<'a>>,
}

/// The scenarios of one run of a task: at rest, or its lying poses; towards its target or none.
fn scenarios(run: &TaskRun) -> Vec<Scenario> {
    let starts = match &run.lying {
        None => vec![Scenario::one_target()],
        Some(l) => (0..u64::from(l.poses))
            .map(|k| Scenario::lying(k, l.roll, l.spread))
            .collect(),
    };
    let with_target = |s: Scenario| Scenario {
        targets: run.target.into_iter().collect(),
        ..s
    };
    starts.into_iter().map(with_target).collect()
}

/// The simulations a task (or phase 1, `None`) is evaluated on. Phase 1: `weights` alone,
/// steered towards `evaluation.target`. A task: each of its runs, in order: `weights` alone
/// (steered when the task has a target) or, in the tree, the job's controller with it, from
/// each of the run's starts.
pub fn setup(weights: CpgWeights, job: Option<&Job>, ev: &EvaluationParams) -> Vec<Simulation> {
    let Some(job) = job else {
        let brain = Brain {
            weights,
            steering: Some(ev.steering),
        };
        let scenario = Scenario {
            targets: vec![ev.target],
            ..Scenario::one_target()
        };
        return vec![(MultiBrain::single("evolve", brain), scenario)];
    };
    let mut simulations = Vec::new();
    for run in &job.spec.runs {
        let controller = if run.tree {
            let tree = job
                .tree
                .expect("a task run in the tree needs the robot's controller");
            tree(weights.clone())
        } else {
            MultiBrain::single(job.task.name(), brain(weights.clone(), job.spec, ev))
        };
        simulations.extend(scenarios(run).into_iter().map(|s| (controller.clone(), s)));
    }
    simulations
}

/// The objectives of one valid simulation of a task (or phase 1) with `scenario`.
fn objectives_of(
    traj: &Trajectory,
    scenario: &Scenario,
    job: Option<&Job>,
    ev: &EvaluationParams,
) -> Vec<f64> {
    match job {
        None => vec![rotation_of(traj, ev), eq6(traj, scenario.targets[0], ev)],
        Some(job) => vec![score(job.spec.measure, traj, scenario, ev)],
    }
}

/// Simulated seconds of each of [`setup`]'s simulations of a task (or phase 1).
pub fn duration(job: Option<&Job>, ev: &EvaluationParams) -> f64 {
    job.map_or(ev.duration, |j| j.spec.duration)
}

/// Simulates `weights` on `body` for phase 1 (`job` = `None`: both objectives) or a task, on
/// each of [`setup`]'s simulations; each objective is the lowest the simulations scored, and
/// an evaluation with an invalid simulation is invalid.
pub fn evaluate(body: &Body, weights: CpgWeights, job: Option<&Job>, ev: &EvaluationParams) -> Evaluation {
    let mut lowest: Option<Vec<f64>> = None;
    for (controller, scenario) in setup(weights, job, ev) {
        let traj = simulate(body, &controller, &scenario, duration(job, ev), &ev.physics)
            .expect("decoded bodies and brains always validate");
        if !traj.is_valid() {
            return Evaluation {
                objectives: match job {
                    None => vec![Measure::Rotation.invalid_score(), Measure::Follow.invalid_score()],
                    Some(job) => vec![job.spec.measure.invalid_score()],
                },
                valid: false,
            };
        }
        let scored = objectives_of(&traj, &scenario, job, ev);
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
    use robot::artifact::Artifact;

    /// `f` of the job of `task` under `p` (none for phase 1), its runs in the tree beside `rotate`.
    fn with_job<R>(
        task: Option<Task>,
        p: &ExperimentParams,
        rotate: Option<&CpgWeights>,
        f: impl FnOnce(Option<&Job>) -> R,
    ) -> R {
        let Some(task) = task else { return f(None) };
        let spec = p.task(&task).unwrap();
        let tree = |w| {
            fig3(
                rotate.expect("a tree run needs the rotate brain").clone(),
                w,
                &p.evaluation,
            )
        };
        f(Some(&Job {
            task: &task,
            spec: &spec,
            tree: Some(&tree),
        }))
    }

    /// [`evaluate`] of `weights` for `task` under `p`, beside `rotate` in the tree.
    fn eval(
        body: &Body,
        w: &CpgWeights,
        task: Option<Task>,
        p: &ExperimentParams,
        rotate: Option<&CpgWeights>,
    ) -> Evaluation {
        with_job(task, p, rotate, |job| {
            evaluate(body, w.clone(), job, &p.evaluation)
        })
    }

    /// [`setup`] of `weights` for `task` under `p`, beside `rotate` in the tree.
    fn sims(
        w: &CpgWeights,
        task: Option<Task>,
        p: &ExperimentParams,
        rotate: Option<&CpgWeights>,
    ) -> Vec<Simulation> {
        with_job(task, p, rotate, |job| setup(w.clone(), job, &p.evaluation))
    }

    #[test]
    fn sight_scales_only_phase_2_follow_by_the_share_in_sight() {
        // The camera candidate's seed-1 follow brain walks towards (5, 0) with its camera
        // swinging (in sight 16 % of 50 s at 0.8 rad, `trainer check`).
        let a = Artifact::from_yaml(include_str!("../../params/robots/paper/camera/seed-01.yaml")).unwrap();
        let w = a.controller.brains["follow"].weights.clone();
        let mut p = ExperimentParams::from_yaml(include_str!("../../params/paper_sight.yaml")).unwrap();
        p.evaluation.physics = a.physics.clone();
        let with = eval(&a.body, &w, Some(Task::follow()), &p, None);
        let phase1_with = eval(&a.body, &w, None, &p, None);
        p.evaluation.sight = None;
        let without = eval(&a.body, &w, Some(Task::follow()), &p, None);
        let phase1_without = eval(&a.body, &w, None, &p, None);
        let [(controller, scenario)] = &sims(&w, Some(Task::follow()), &p, None)[..] else {
            panic!("the follow brain alone is one simulation")
        };
        let traj = simulate(
            &a.body,
            controller,
            scenario,
            p.evaluation.duration,
            &p.evaluation.physics,
        )
        .unwrap();
        let share = in_sight(&traj, p.evaluation.target, 0.8, 0.0, p.evaluation.sample_period);
        assert!(
            without.objectives[0] > 0.5 && share > 0.05 && share < 0.3,
            "{without:?} {share}"
        );
        assert_eq!(with.objectives[0], without.objectives[0] * share);
        assert_eq!(phase1_with, phase1_without);
    }

    /// A committed robot artifact and an experiment file's evaluation, with the artifact's physics.
    fn robot_and_evaluation(artifact: &str, params: &str) -> (Artifact, ExperimentParams) {
        let a = Artifact::from_yaml(artifact).unwrap();
        let mut p = ExperimentParams::from_yaml(params).unwrap();
        p.evaluation.physics = a.physics.clone();
        (a, p)
    }

    #[test]
    fn a_chase_target_runs_phase_2_follow_in_the_fig3_tree_beside_the_rotate_brain() {
        // The quick camera candidate's seed-2 robot (30 of 30 one-target trials).
        let (a, mut p) = robot_and_evaluation(
            include_str!("../../params/robots/quick/camera/seed-02.yaml"),
            include_str!("../../params/quick_camera.yaml"),
        );
        let (rotate, follow) = (
            &a.controller.brains["rotate"].weights,
            &a.controller.brains["follow"].weights,
        );
        let before: Vec<Evaluation> = [None, Some(Task::rotate()), Some(Task::follow())]
            .map(|t| eval(&a.body, follow, t, &p, None))
            .into();
        p.evaluation.chase_target = Some([-5.0, 0.0]);
        // Phase 1 and the rotate task are unchanged.
        assert_eq!(eval(&a.body, follow, None, &p, Some(rotate)), before[0]);
        assert_eq!(
            eval(&a.body, follow, Some(Task::rotate()), &p, Some(rotate)),
            before[1]
        );
        // The follow task runs the artifact's own controller towards the target behind it.
        let [(controller, scenario)] = &sims(follow, Some(Task::follow()), &p, Some(rotate))[..] else {
            panic!("the chase target alone is one simulation")
        };
        assert_eq!(*controller, a.controller);
        assert_eq!(scenario.targets, vec![[-5.0, 0.0]]);
        let traj = simulate(
            &a.body,
            controller,
            scenario,
            p.evaluation.duration,
            &p.evaluation.physics,
        )
        .unwrap();
        let state = |k: usize| traj.states[usize::from(traj.samples[k].state)].as_str();
        let switch = (0..traj.samples.len()).find(|&k| state(k) == "follow").unwrap();
        assert_eq!(state(0), "rotate");
        let turned = traj.samples[switch].yaw.rem_euclid(std::f64::consts::TAU);
        assert!(
            (turned - std::f64::consts::PI).abs() < 0.5,
            "{turned} rad at the switch"
        );
        let by_hand = follow_target(
            &sample_path(&traj, p.evaluation.sample_period),
            [-5.0, 0.0],
            &p.evaluation.follow,
        )
        .value;
        let chased = eval(&a.body, follow, Some(Task::follow()), &p, Some(rotate));
        assert_eq!(chased.objectives, vec![by_hand]);
        assert_ne!(chased, before[2]);
    }

    #[test]
    fn follow_alone_scores_the_lower_of_the_tree_and_the_brain_alone() {
        // The quick "chase" seed-3 robot: 30 of 30 in the chase, but its follow brain alone
        // goes nowhere from rest (docs/RESULTS.md).
        let (a, mut p) = robot_and_evaluation(
            include_str!("../../params/robots/quick/chase/seed-03.yaml"),
            include_str!("../../params/quick.yaml"),
        );
        let (rotate, follow) = (
            &a.controller.brains["rotate"].weights,
            &a.controller.brains["follow"].weights,
        );
        // The tree towards the chase target first, then the brain alone towards the target ahead.
        let simulations = sims(follow, Some(Task::follow()), &p, Some(rotate));
        let alone = Brain {
            weights: follow.clone(),
            steering: Some(p.evaluation.steering),
        };
        assert_eq!(simulations.len(), 2);
        assert_eq!(simulations[0].0, a.controller);
        assert_eq!(simulations[0].1.targets, vec![[-5.0, 0.0]]);
        assert_eq!(simulations[1].0, MultiBrain::single("follow", alone));
        assert_eq!(simulations[1].1.targets, vec![p.evaluation.target]);
        let both = eval(&a.body, follow, Some(Task::follow()), &p, Some(rotate));
        let phase1 = eval(&a.body, follow, None, &p, Some(rotate));
        let rotation = eval(&a.body, rotate, Some(Task::rotate()), &p, Some(rotate));
        p.evaluation.follow_alone = false;
        let tree = eval(&a.body, follow, Some(Task::follow()), &p, Some(rotate));
        p.evaluation.chase_target = None;
        let by_itself = eval(&a.body, follow, Some(Task::follow()), &p, None);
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
        assert_eq!(eval(&a.body, follow, None, &p, None), phase1);
        assert_eq!(eval(&a.body, rotate, Some(Task::rotate()), &p, None), rotation);
    }

    #[test]
    fn a_task_declared_in_yaml_as_the_built_in_righting_scores_what_trainer_extend_recorded() {
        // The built-in `right` written out as data (named `up`): the same simulations, so the
        // same objective, which is the fitness `trainer extend` recorded for the brain.
        let a = Artifact::from_yaml(include_str!(
            "../../params/robots/quick/chase_alone_right/seed-01.yaml"
        ))
        .unwrap();
        let yaml = "tasks:\n  up:\n    measure: righting\n    duration: 10.0\n    \
                    runs: [{ lying: { roll: 3.141592653589793, spread: 0.35, poses: 3 } }]\n    \
                    edges: [{ from: any, to: up, when: { tilt_above: 1.75 } }]\n";
        let mut p = ExperimentParams::from_yaml(yaml).unwrap();
        p.evaluation.physics = a.physics.clone();
        let w = &a.controller.brains["right"].weights;
        let built_in = eval(&a.body, w, Some(Task::right()), &p, None);
        let declared = eval(&a.body, w, Some(Task::new("up").unwrap()), &p, None);
        assert_eq!(declared, built_in);
        let recorded = a.provenance["extended"]["fitness"].as_f64().unwrap();
        assert_eq!(built_in.objectives, vec![recorded]);
        // Three poses, each 10 s, the brain alone and blind.
        let simulations = sims(w, Some(Task::new("up").unwrap()), &p, None);
        assert_eq!(simulations.len(), 3);
        assert!(
            simulations
                .iter()
                .all(|(c, s)| c.brains["up"].steering.is_none() && s.targets.is_empty())
        );
    }
}
