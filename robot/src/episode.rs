//! The world side of a control loop, written once: [`crate::simulate()`] drives it with the
//! in-process controller, the `sim_robot` node with commands that arrive over DDS.
//!
//! One control step is: [`Episode::observe`] (what the target sensor reports), the controller
//! decides (elsewhere), [`Episode::reached`] if it marked the target reached, then
//! [`Episode::advance`] with its commands (clamped, NaN -> 0; one control period of physics;
//! the guard). Both drivers keep this order, so their trajectories are equal bit for bit.

use crate::body::Body;
use crate::controller::Observation;
use crate::physics::{Invalid, PhysicsConfig, RobotWorld, WorldState};
use crate::scenario::{Observer, Scenario};

/// A robot in a scenario: its world, its target sensor and the scenario's current target.
pub struct Episode {
    scenario: Scenario,
    world: RobotWorld,
    observer: Observer,
    target: usize,
    period: f64,
}

/// What [`Episode::snapshot`] keeps: enough to go back to that control step.
#[derive(Clone)]
pub struct EpisodeState {
    world: WorldState,
    observer: Observer,
    target: usize,
}

impl Episode {
    /// `body` at `scenario.start`, nothing observed yet.
    pub fn new(body: &Body, scenario: &Scenario, physics: &PhysicsConfig) -> Self {
        Episode {
            scenario: scenario.clone(),
            world: RobotWorld::new(body, scenario.start, physics),
            observer: Observer::new(scenario),
            target: 0,
            period: physics.control_period,
        }
    }

    /// What the sensor reports this control step (noise drawn whether the target is seen or
    /// not, so call it exactly once per step).
    pub fn observe(&mut self) -> Observation {
        let targets = &self.scenario.targets;
        let truth = targets.get(self.target).and_then(|&t| self.world.observe(t));
        let tilt = crate::controller::tilt_of(self.world.core_pose().1);
        self.observer
            .observe(truth, self.target >= targets.len(), tilt, self.period)
    }

    /// The controller marked the current target reached: the next one becomes current. Returns
    /// the time (s) when there was a target left to reach, else `None`.
    pub fn reached(&mut self) -> Option<f64> {
        (self.target < self.scenario.targets.len()).then(|| {
            self.target += 1;
            self.world.time()
        })
    }

    /// Commands the hinges and advances one control period; `Some` when the guard trips.
    pub fn advance(&mut self, commands: &[f64]) -> Option<Invalid> {
        self.world.command(commands);
        self.world.step();
        self.world.check()
    }

    /// The robot's world (poses, joint angles, time).
    pub fn world(&self) -> &RobotWorld {
        &self.world
    }

    /// The physics steps per control period from now on.
    pub fn set_steps_per_control(&mut self, steps: u32) {
        self.world.set_steps_per_control(steps);
    }

    /// Index of the current target (the number of targets once all are reached).
    pub fn target(&self) -> usize {
        self.target
    }

    /// True once every target of a scenario with targets has been reached.
    pub fn done(&self) -> bool {
        !self.scenario.targets.is_empty() && self.target >= self.scenario.targets.len()
    }

    /// The scenario being run.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// A copy of everything that changes, to go back to with [`Episode::restore`].
    pub fn snapshot(&self) -> EpisodeState {
        EpisodeState {
            world: self.world.snapshot(),
            observer: self.observer.clone(),
            target: self.target,
        }
    }

    /// Goes back to `state` (see [`RobotWorld::restore`]).
    pub fn restore(&mut self, state: &EpisodeState) {
        self.world.restore(&state.world);
        self.observer = state.observer.clone();
        self.target = state.target;
    }
}
