//! Tasks as data: what a task's brain is learned for, declared in the parameters (`tasks:`)
//! beside the built-in three ([`crate::params::ExperimentParams::task`] gives every task's
//! declaration, built in or not).
//!
//! A task is a measure from the project's library ([`Measure`]), the simulated seconds of a
//! run, its runs (each a start, a target or none, and the brain alone or inside the robot's
//! tree) and the tree edges that switch to its brain and back. Its objective is the lowest
//! value any of its runs scores. YAML form (the worked example of `docs/guide/tasks.md`):
//!
//! ```yaml
//! tasks:
//!   side:
//!     measure: righting
//!     duration: 10.0
//!     runs:
//!       - lying: { roll: 1.5708, spread: 0.35, poses: 3 }
//!     edges:
//!       - { from: rotate, to: side, when: { held_for: { seconds: 1.0, when: { tilt_above: 1.2 } } } }
//!       - { from: side, to: rotate, when: { held_for: { seconds: 1.0, when: { tilt_below: 0.6 } } } }
//! ```
//! A leaf beside [`crate::phase`]: it uses no other module of the crate.

use crate::phase::Task;
use robot::controller::Transition;
use serde::{Deserialize, Serialize};

/// What a task's runs are scored by: the project's library of measures (maximised).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// Eq. 5 in the reading `evaluation.rotation`, `heading` and `upright` choose (rad).
    Rotation,
    /// Eq. 6 towards the run's target (m).
    Follow,
    /// Eq. 6 towards the run's target, a positive value scaled by the share of samples with
    /// the target in the camera's sight within `evaluation.sight` rad (with the core as
    /// upright as `evaluation.upright` asks): [`robot::fitness::in_sight`].
    Sight,
    /// Being upright at the end, shaped by being upright on the way:
    /// [`robot::fitness::righting`].
    Righting,
}

impl Measure {
    /// The measure's name in the parameters.
    pub fn name(self) -> &'static str {
        match self {
            Measure::Rotation => "rotation",
            Measure::Follow => "follow",
            Measure::Sight => "sight",
            Measure::Righting => "righting",
        }
    }

    /// The score of a simulation the physics guard declared invalid: that of a robot that
    /// stood still where it started. For the measures of motion, 0 (as since the first runs,
    /// so that their results stay); for righting, which starts on the back, -1, the
    /// measure's least: at 0 an invalid brain outscored every valid one that had not yet got
    /// the robot onto its side, and was picked as the righting brain (paper seeds 1 and 3,
    /// 2026-12-21; docs/RESULTS.md).
    pub fn invalid_score(self) -> f64 {
        match self {
            Measure::Rotation | Measure::Follow | Measure::Sight => 0.0,
            Measure::Righting => -1.0,
        }
    }

    /// True for the measures taken towards a target.
    pub fn needs_target(self) -> bool {
        matches!(self, Measure::Follow | Measure::Sight)
    }
}

/// A start lying down: [`robot::scenario::Scenario::lying`] with pose seeds 0 to `poses - 1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lying {
    /// Roll about the forward axis (rad): pi on its back, pi/2 on its side.
    pub roll: f64,
    /// Roll and pitch further turned by up to this (rad), seeded per pose.
    pub spread: f64,
    /// Seeded poses: each is one simulation of the run.
    pub poses: u32,
}

impl Lying {
    /// What is wrong with the pose, if anything: the field (`roll`, `spread`, `poses`) and why.
    /// The one check of a lying start, for declared tasks, `evaluation.righting` and
    /// `trainer righting --roll`.
    pub fn problem(&self) -> Option<(&'static str, String)> {
        if !(self.roll.is_finite() && self.roll.abs() <= std::f64::consts::TAU) {
            return Some(("roll", format!("must be within 2 pi rad, found {}", self.roll)));
        }
        if !(self.spread.is_finite() && (0.0..=std::f64::consts::PI).contains(&self.spread)) {
            return Some(("spread", format!("must be 0 to pi rad, found {}", self.spread)));
        }
        if !(1..=100).contains(&self.poses) {
            return Some(("poses", format!("must be 1 to 100, found {}", self.poses)));
        }
        None
    }
}

/// One run of a task: where it starts, what it sees, how its brain runs.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskRun {
    /// Lying down in seeded poses. Absent: at rest at the origin facing +x (the paper's start).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lying: Option<Lying>,
    /// The target (m). A brain with a target sees it (steered with `evaluation.steering`);
    /// without one it runs blind.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<[f64; 2]>,
    /// Runs the brain inside the robot's decision tree beside the brains learned before it
    /// (phase 2: the earlier tasks of `learn.tasks`; `trainer extend`: the robot's), as the
    /// chase runs it. False: the brain alone.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub tree: bool,
}

impl TaskRun {
    /// How many simulations the run is: its poses, or one.
    pub fn simulations(&self) -> u32 {
        self.lying.as_ref().map_or(1, |l| l.poses)
    }
}

/// A task's declaration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskSpec {
    /// What its runs are scored by.
    pub measure: Measure,
    /// Simulated seconds of each simulation.
    pub duration: f64,
    /// Its runs (at least one); the objective is the lowest any simulation scores.
    pub runs: Vec<TaskRun>,
    /// The tree edges into and out of its brain, added to a robot's tree as
    /// [`robot::controller::DecisionTree::with_edges`] says (edges from `any` first). The
    /// paper's two tasks have none: they make the Fig. 3 tree.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub edges: Vec<Transition>,
}

impl TaskSpec {
    /// True when the brain sees the target: some run has one.
    pub fn steered(&self) -> bool {
        self.runs.iter().any(|r| r.target.is_some())
    }

    /// The declaration's problems for task `name`, each with the key it is under
    /// (`tasks.NAME.runs[0].target`...): runs, measure and start; the duration and the
    /// edges' states are checked where their limits and the tree are known (`params.rs`).
    pub fn problems(&self, name: &Task) -> Vec<(String, String)> {
        let key = |k: &str| format!("tasks.{name}.{k}");
        let mut out = Vec::new();
        if self.runs.is_empty() {
            out.push((key("runs"), "needs at least one run".into()));
        }
        for (k, run) in self.runs.iter().enumerate() {
            let key = |f: &str| key(&format!("runs[{k}].{f}"));
            if self.measure.needs_target() && run.target.is_none() {
                out.push((
                    key("target"),
                    format!("the `{}` measure needs a target", self.measure.name()),
                ));
            }
            if let Some(t) = run
                .target
                .filter(|t| !t.iter().all(|v| v.is_finite() && v.abs() <= 1e3))
            {
                out.push((
                    key("target"),
                    format!("must be finite and within 1000 m, found {t:?}"),
                ));
            }
            if let Some((field, problem)) = run.lying.as_ref().and_then(Lying::problem) {
                out.push((key(&format!("lying.{field}")), problem));
            }
        }
        out
    }
}
