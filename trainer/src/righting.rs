//! Righting trials (`trainer righting`): a robot laid on its back (or on its side, `--roll`)
//! in seeded poses ([`Scenario::on_its_back`], [`Scenario::lying`]), its whole controller running from the tree's start, and the
//! time at which it is upright again by the tree's own rule (tilted less than the righting
//! edges' `level` for their `settle` seconds, [`robot::controller::Righting`]).

use crate::chase::{Spread, check_trials, spread};
use crate::error::Result;
use crate::evolution::derive_seed;
use rayon::prelude::*;
use robot::artifact::Artifact;
use robot::controller::{Righting, tilt_of};
use robot::fitness::upright_after;
use robot::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// One trial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RightingTrial {
    /// Trial index.
    pub trial: usize,
    /// The start: roll, pitch and heading (rad).
    pub pose: [f64; 3],
    /// When the robot was upright (s), if it was within the trial.
    pub upright_at: Option<f64>,
    /// The core's tilt at the end (rad).
    pub end_tilt: f64,
    /// Whether the controller was back in the tree's start state (the search) at the end.
    pub searching: bool,
    /// False when the physics guard stopped the simulation.
    pub valid: bool,
}

/// All trials and their summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RightingTrials {
    /// Length of each trial (s).
    pub seconds: f64,
    /// The seed of the poses.
    pub seed: u64,
    /// The body's hinges.
    pub hinges: usize,
    /// Those whose axis is vertical in the core's frame at the zero pose: each swings its limb
    /// within the plane of the body, so it cannot push against the ground a body lying flat on
    /// its back lies on. A body of only these cannot right itself.
    pub in_plane_hinges: usize,
    /// Trials in which the robot was upright in time.
    pub upright: usize,
    /// When it was, over those trials (s).
    pub time: Spread,
    /// Every trial.
    pub trials: Vec<RightingTrial>,
}

/// `trials` trials of `seconds` s of `artifact` lying rolled `roll` rad (pi: on its back), the
/// poses drawn from `seed` (trial i: [`Scenario::lying`] of a seed derived from `seed` and i,
/// so none is one of the poses a brain is learned on, turned by up to
/// [`robot::scenario::ON_ITS_BACK_SPREAD`]; at pi, [`Scenario::on_its_back`]).
pub fn righting(
    artifact: &Artifact,
    trials: usize,
    seconds: f64,
    seed: u64,
    roll: f64,
) -> Result<RightingTrials> {
    check_trials(trials, seconds)?;
    let pose = crate::task::Lying {
        roll,
        spread: robot::scenario::ON_ITS_BACK_SPREAD,
        poses: 1,
    };
    if let Some((_, problem)) = pose.problem() {
        return Err(crate::TrainerError::InvalidParams {
            name: "roll".into(),
            problem,
        });
    }
    let Righting { level, settle, .. } = Righting::default();
    let run = |i: usize| -> Result<RightingTrial> {
        let pose = derive_seed(seed, "righting", i as u64);
        let scenario = Scenario::lying(pose, roll, robot::scenario::ON_ITS_BACK_SPREAD);
        let traj = robot::simulate(
            &artifact.body,
            &artifact.controller,
            &scenario,
            seconds,
            &artifact.physics,
        )?;
        let last = traj.samples.last().expect("a trajectory has its first sample");
        let start = scenario.start;
        Ok(RightingTrial {
            trial: i,
            pose: [start.roll, start.pitch, start.heading],
            upright_at: upright_after(&traj, level, settle),
            end_tilt: tilt_of(last.orientation),
            searching: traj.states[usize::from(last.state)] == artifact.controller.tree.initial,
            valid: traj.is_valid(),
        })
    };
    let trials: Vec<RightingTrial> = (0..trials).into_par_iter().map(run).collect::<Result<_>>()?;
    let times: Vec<f64> = trials.iter().filter_map(|t| t.upright_at).collect();
    let geometry = robot::body::ModuleGeometry::of(&artifact.body);
    Ok(RightingTrials {
        seconds,
        seed,
        hinges: geometry.hinges.len(),
        in_plane_hinges: geometry.hinges.iter().filter(|h| h.axis[2].abs() > 0.5).count(),
        upright: times.len(),
        time: spread(&times),
        trials,
    })
}

impl std::fmt::Display for RightingTrials {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "trial  roll   pitch  heading  upright at  end tilt  searching")?;
        for t in &self.trials {
            let at = t.upright_at.map_or("-".to_string(), |s| format!("{s:.2} s"));
            let [r, p, h] = t.pose;
            let valid = if t.valid { "" } else { "  (invalid)" };
            writeln!(
                f,
                "{:>5}  {r:.3}  {p:>6.3}  {h:>7.3}  {at:>10}  {:>8.3}  {}{valid}",
                t.trial, t.end_tilt, t.searching
            )?;
        }
        writeln!(
            f,
            "{} hinges, {} of them with a vertical axis (swinging within the body's plane)",
            self.hinges, self.in_plane_hinges
        )?;
        writeln!(
            f,
            "upright within {} s in {} of {} trials (at {:.2} ± {:.2} s)",
            self.seconds,
            self.upright,
            self.trials.len(),
            self.time.mean,
            self.time.std
        )
    }
}
