//! Evaluation: one simulation gives an individual's objectives.
//!
//! Phase 1 measures both objectives on one simulation with the target present and the
//! brain steered by it (the paper's brains do both "simultaneously"). Phase 2 measures one task
//! alone: `rotate` runs the brain blind (no target, no steering), `follow` with the target and
//! steering. The robot starts at the origin facing +x; the target is `evaluation.target`.
//! A simulation the guard declares invalid (see `robot::simulate`) scores as a robot that
//! stood still (0 for both objectives) and is marked invalid in the run database.

use crate::params::{EvaluationParams, HeadingMeasure, RotationMeasure};
use robot::body::Body;
use robot::brain::CpgWeights;
use robot::controller::{Brain, MultiBrain};
use robot::fitness::{
    follow_target, in_sight, net_rotation, rotation, sample_camera_headings, sample_headings, sample_path,
    sample_ups, upright_headings,
};
use robot::scenario::Scenario;
use robot::{Trajectory, simulate};
use serde::{Deserialize, Serialize};

/// The paper's two tasks, in objective order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    /// Turn on the spot to look around (Eq. 5).
    Rotate,
    /// Walk to the target (Eq. 6).
    Follow,
}

impl Task {
    /// Both tasks, in objective order.
    pub const ALL: [Task; 2] = [Task::Rotate, Task::Follow];

    /// The task's name: also its brain's name in the robot artifact.
    pub fn name(self) -> &'static str {
        match self {
            Task::Rotate => "rotate",
            Task::Follow => "follow",
        }
    }

    /// The task named `name`.
    pub fn from_name(name: &str) -> Option<Task> {
        Task::ALL.into_iter().find(|t| t.name() == name)
    }
}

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

/// The follow objective of a trajectory (Eq. 6, m). For phase 2's follow task (`task`) a
/// positive value is scaled by the share of samples with the target in sight when
/// `evaluation.sight` asks for it (with the core upright as `evaluation.upright` says, else
/// any way up); phase 1's one brain both turns and follows, so there Eq. 6 stands alone.
pub fn follow_of(traj: &Trajectory, task: Option<Task>, ev: &EvaluationParams) -> f64 {
    let value = follow_target(&sample_path(traj, ev.sample_period), ev.target, &ev.follow).value;
    match ev.sight {
        Some(cone) if value > 0.0 && task == Some(Task::Follow) => {
            let min_up = ev.upright.unwrap_or(-1.0);
            value * in_sight(traj, ev.target, cone, min_up, ev.sample_period)
        }
        _ => value,
    }
}

/// The controller and scenario a task (or phase 1, `None`) is simulated with.
pub fn setup(weights: CpgWeights, task: Option<Task>, ev: &EvaluationParams) -> (MultiBrain, Scenario) {
    let sees_target = task != Some(Task::Rotate);
    let brain = Brain {
        weights,
        steering: sees_target.then_some(ev.steering),
    };
    let name = task.map_or("evolve", Task::name);
    let scenario = Scenario {
        targets: if sees_target { vec![ev.target] } else { Vec::new() },
        ..Scenario::one_target()
    };
    (MultiBrain::single(name, brain), scenario)
}

/// Simulates `weights` on `body` for phase 1 (`task` = `None`: both objectives) or one task.
pub fn evaluate(body: &Body, weights: CpgWeights, task: Option<Task>, ev: &EvaluationParams) -> Evaluation {
    let (controller, scenario) = setup(weights, task, ev);
    let traj = simulate(body, &controller, &scenario, ev.duration, &ev.physics)
        .expect("decoded bodies and brains always validate");
    if !traj.is_valid() {
        let n = if task.is_some() { 1 } else { 2 };
        return Evaluation {
            objectives: vec![0.0; n],
            valid: false,
        };
    }
    let objectives = match task {
        None => vec![rotation_of(&traj, ev), follow_of(&traj, None, ev)],
        Some(Task::Rotate) => vec![rotation_of(&traj, ev)],
        Some(Task::Follow) => vec![follow_of(&traj, task, ev)],
    };
    Evaluation {
        objectives,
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
        let with = evaluate(&a.body, w.clone(), Some(Task::Follow), &ev);
        let phase1_with = evaluate(&a.body, w.clone(), None, &ev);
        ev.sight = None;
        let without = evaluate(&a.body, w.clone(), Some(Task::Follow), &ev);
        let phase1_without = evaluate(&a.body, w.clone(), None, &ev);
        let (controller, scenario) = setup(w, Some(Task::Follow), &ev);
        let traj = simulate(&a.body, &controller, &scenario, ev.duration, &ev.physics).unwrap();
        let share = in_sight(&traj, ev.target, 0.8, 0.0, ev.sample_period);
        assert!(
            without.objectives[0] > 0.5 && share > 0.05 && share < 0.3,
            "{without:?} {share}"
        );
        assert_eq!(with.objectives[0], without.objectives[0] * share);
        assert_eq!(phase1_with, phase1_without);
    }
}
