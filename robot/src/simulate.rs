//! The one pure entry point: a body, a controller and a scenario in, a trajectory out.

use crate::body::Body;
use crate::controller::{Controller, MultiBrain};
use crate::episode::{Episode, EpisodeState};
use crate::error::Result;
use crate::physics::{CHECKPOINT_STEPS, Invalid, PhysicsConfig, Refine};
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// The robot's state after one control step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Simulated time (s).
    pub time: f64,
    /// Core centre (m).
    pub position: [f64; 3],
    /// Core orientation, quaternion `[x, y, z, w]`.
    pub orientation: [f64; 4],
    /// Yaw of the forward direction (rad).
    pub yaw: f64,
    /// Index of the active state in [`Trajectory::states`].
    pub state: u16,
    /// Index of the current target (equal to the number of targets once all are reached).
    pub target: u16,
    /// Commanded hinge angles (rad).
    pub commands: Vec<f64>,
    /// Measured hinge angles (rad).
    pub joints: Vec<f64>,
}

/// Everything a simulation recorded.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    /// One sample at t = 0 and one after every control step.
    pub samples: Vec<Sample>,
    /// Names of the controller states, indexed by [`Sample::state`].
    pub states: Vec<String>,
    /// Times (s) at which each target was marked reached.
    pub reached: Vec<f64>,
    /// Set when the guard stopped the run: the time (s) and the reason. The samples end there.
    pub invalid: Option<(f64, Invalid)>,
    /// The most physics steps per control period any stretch of the run used (larger than
    /// configured when the guard tripped and a stretch or the whole run was repeated finer).
    pub steps_per_control: u32,
}

impl Trajectory {
    /// True when the run completed without tripping the guard.
    pub fn is_valid(&self) -> bool {
        self.invalid.is_none()
    }

    /// The samples every `period` seconds, the first at t = 0: each sample at or past the next
    /// multiple of `period` (1e-9 s of slack for the sum of control periods).
    pub fn every(&self, period: f64) -> impl Iterator<Item = &Sample> {
        let mut next = 0.0;
        self.samples.iter().filter(move |s| {
            let take = s.time + 1e-9 >= next;
            if take {
                next += period;
            }
            take
        })
    }

    /// Ground-plane distance between the first and the last core position (m).
    pub fn displacement(&self) -> f64 {
        match (self.samples.first(), self.samples.last()) {
            (Some(a), Some(b)) => (b.position[0] - a.position[0]).hypot(b.position[1] - a.position[1]),
            _ => 0.0,
        }
    }
}

/// The longest simulation `simulate` runs: an hour of simulated time (216,000 control steps at
/// 60 Hz, about 20 MB of trajectory). The paper's longest trial is 400 s.
pub const MAX_DURATION: f64 = 3600.0;

/// Simulates `body` driven by `controller` in `scenario` for `duration` seconds.
///
/// Deterministic: the same inputs give a bit-identical trajectory, whatever thread or process
/// runs it. Each control step: observe the current target, step the decision tree and the
/// active brain, command the hinges, advance the physics one control period, check the guard.
/// When the guard trips, the run is repeated with a twice finer physics step, up to
/// `physics.refinements` times in a row: the whole run ([`Refine::Restart`]) or from the last
/// checkpoint ([`Refine::Checkpoint`]); if the finest try still trips, the trajectory says so
/// in [`Trajectory::invalid`] and ends where it tripped.
pub fn simulate(
    body: &Body,
    controller: &MultiBrain,
    scenario: &Scenario,
    duration: f64,
    physics: &PhysicsConfig,
) -> Result<Trajectory> {
    scenario.validate()?;
    if !(duration.is_finite() && (0.0..=MAX_DURATION).contains(&duration)) {
        return Err(crate::RobotError::InvalidScenario(format!(
            "duration {duration} s must be 0 to {MAX_DURATION} s (the trajectory keeps every control step)"
        )));
    }
    physics.validate().map_err(crate::RobotError::InvalidPhysics)?;
    match physics.refine {
        Refine::Checkpoint => Run::new(body, controller, scenario, duration, physics)?.finish(),
        Refine::Restart => {
            let mut config = physics.clone();
            loop {
                // Each try ends at its first trip; this loop does the refining.
                let once = PhysicsConfig {
                    refinements: 0,
                    ..config.clone()
                };
                let traj = Run::new(body, controller, scenario, duration, &once)?.finish()?;
                if traj.is_valid()
                    || config.steps_per_control >= physics.steps_per_control << physics.refinements
                {
                    return Ok(traj);
                }
                config.steps_per_control *= 2;
            }
        }
    }
}

/// What a checkpoint holds: everything the rest of the run depends on.
struct Checkpoint {
    step: usize,
    episode: EpisodeState,
    ctl: Controller,
    samples: usize,
    reached: usize,
    states: usize,
}

/// One simulation in progress: the episode, the controller that drives it, the record.
struct Run {
    steps: usize,
    period: f64,
    base: u32,
    /// Refinement level now (physics steps = base << level) and the most allowed.
    level: u32,
    max_level: u32,
    /// The step from which the configured physics step is used again.
    fine_until: usize,
    ctl: Controller,
    episode: Episode,
    states: Vec<String>,
    traj: Trajectory,
}

impl Run {
    fn new(
        body: &Body,
        controller: &MultiBrain,
        scenario: &Scenario,
        duration: f64,
        physics: &PhysicsConfig,
    ) -> Result<Self> {
        let ctl = Controller::new(body, controller)?;
        let steps = (duration / physics.control_period).round() as usize;
        let mut run = Run {
            steps,
            period: physics.control_period,
            base: physics.steps_per_control,
            level: 0,
            max_level: physics.refinements,
            fine_until: 0,
            states: vec![ctl.state().to_string()],
            ctl,
            episode: Episode::new(body, scenario, physics),
            traj: Trajectory {
                samples: Vec::with_capacity(steps + 1),
                states: Vec::new(),
                reached: Vec::new(),
                invalid: None,
                steps_per_control: physics.steps_per_control,
            },
        };
        let zeros = vec![0.0; body.hinge_count()];
        run.record(0, &zeros);
        Ok(run)
    }

    fn record(&mut self, state: u16, commands: &[f64]) {
        let world = self.episode.world();
        let (position, orientation) = world.core_pose();
        self.traj.samples.push(Sample {
            time: world.time(),
            position,
            orientation,
            yaw: world.forward_yaw(),
            state,
            target: self.episode.target() as u16,
            commands: commands.to_vec(),
            joints: world.joint_angles().to_vec(),
        });
    }

    fn checkpoint(&self, step: usize) -> Checkpoint {
        Checkpoint {
            step,
            episode: self.episode.snapshot(),
            ctl: self.ctl.clone(),
            samples: self.traj.samples.len(),
            reached: self.traj.reached.len(),
            states: self.states.len(),
        }
    }

    fn restore(&mut self, c: &Checkpoint) {
        self.episode.restore(&c.episode);
        self.ctl = c.ctl.clone();
        self.traj.samples.truncate(c.samples);
        self.traj.reached.truncate(c.reached);
        self.states.truncate(c.states);
    }

    /// One control step; the guard's verdict.
    fn step(&mut self) -> Option<Invalid> {
        let obs = self.episode.observe();
        let out = self.ctl.step(&obs, self.period);
        let state = match self.states.iter().position(|s| s == out.state) {
            Some(i) => i,
            None => {
                self.states.push(out.state.to_string());
                self.states.len() - 1
            }
        };
        if out.reached
            && let Some(t) = self.episode.reached()
        {
            self.traj.reached.push(t);
        }
        let commands = out.targets.to_vec();
        let why = self.episode.advance(&commands);
        if why.is_none() {
            self.record(state as u16, &commands);
        }
        why
    }

    /// Runs to the end. A trip below `max_level` goes back to the last checkpoint one level
    /// finer, until `fine_until`; at `max_level` (0 for a restart or no refinements: then no
    /// checkpoints are taken) it ends the run as invalid.
    fn finish(mut self) -> Result<Trajectory> {
        // No checkpoints where a trip ends the run (Refine::Restart, or no refinements).
        let mut last = (self.max_level > 0).then(|| self.checkpoint(0));
        let mut n = 0;
        while n < self.steps {
            if let Some(c) = &last
                && n % CHECKPOINT_STEPS == 0
                && n != c.step
            {
                last = Some(self.checkpoint(n));
            }
            if self.level > 0 && n >= self.fine_until {
                self.level = 0;
                self.episode.set_steps_per_control(self.base);
            }
            match (self.step(), &last) {
                (None, _) => n += 1,
                (Some(_), Some(c)) if self.level < self.max_level => {
                    self.restore(c);
                    self.level += 1;
                    self.fine_until = n + 1 + CHECKPOINT_STEPS;
                    self.episode.set_steps_per_control(self.base << self.level);
                    let used = &mut self.traj.steps_per_control;
                    *used = (*used).max(self.base << self.level);
                    n = c.step;
                }
                (Some(why), _) => {
                    self.traj.invalid = Some((self.episode.world().time(), why));
                    break;
                }
            }
        }
        self.traj.states = self.states;
        Ok(self.traj)
    }
}
