//! The one pure entry point: a body, a controller and a scenario in, a trajectory out.

use crate::body::Body;
use crate::controller::{Controller, MultiBrain};
use crate::error::Result;
use crate::physics::{Invalid, PhysicsConfig, RobotWorld};
use crate::scenario::{Observer, Scenario};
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
    /// Physics steps per control period of the run that produced these samples (larger than
    /// configured when the guard tripped and the run was repeated finer).
    pub steps_per_control: u32,
}

impl Trajectory {
    /// True when the run completed without tripping the guard.
    pub fn is_valid(&self) -> bool {
        self.invalid.is_none()
    }

    /// Ground-plane distance between the first and the last core position (m).
    pub fn displacement(&self) -> f64 {
        match (self.samples.first(), self.samples.last()) {
            (Some(a), Some(b)) => (b.position[0] - a.position[0]).hypot(b.position[1] - a.position[1]),
            _ => 0.0,
        }
    }
}

/// Simulates `body` driven by `controller` in `scenario` for `duration` seconds.
///
/// Deterministic: the same inputs give a bit-identical trajectory, whatever thread or process
/// runs it. Each control step: observe the current target, step the decision tree and the
/// active brain, command the hinges, advance the physics one control period, check the guard.
/// When the guard trips, the whole run is repeated with a twice finer physics step, up to
/// `physics.refinements` times; if the last try still trips, the trajectory says so in
/// [`Trajectory::invalid`] and ends where it tripped.
pub fn simulate(
    body: &Body,
    controller: &MultiBrain,
    scenario: &Scenario,
    duration: f64,
    physics: &PhysicsConfig,
) -> Result<Trajectory> {
    scenario.validate()?;
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(crate::RobotError::InvalidScenario(format!(
            "duration {duration} s must be finite and >= 0"
        )));
    }
    if !(physics.control_period > 0.0 && physics.control_period.is_finite()) || physics.steps_per_control == 0
    {
        return Err(crate::RobotError::InvalidScenario(
            "control_period must be > 0 and steps_per_control >= 1".into(),
        ));
    }
    let mut config = physics.clone();
    loop {
        let traj = simulate_once(body, controller, scenario, duration, &config)?;
        if traj.is_valid() || config.steps_per_control >= physics.steps_per_control << physics.refinements {
            return Ok(traj);
        }
        config.steps_per_control *= 2;
    }
}

fn simulate_once(
    body: &Body,
    controller: &MultiBrain,
    scenario: &Scenario,
    duration: f64,
    physics: &PhysicsConfig,
) -> Result<Trajectory> {
    let mut ctl = Controller::new(body, controller)?;
    let mut world = RobotWorld::new(body, scenario.start, physics);
    let mut observer = Observer::new(scenario);
    let mut states: Vec<String> = vec![ctl.state().to_string()];
    let steps = (duration / physics.control_period).round() as usize;
    let mut traj = Trajectory {
        samples: Vec::with_capacity(steps + 1),
        states: Vec::new(),
        reached: Vec::new(),
        invalid: None,
        steps_per_control: physics.steps_per_control,
    };
    let mut target = 0usize;
    let record = |world: &RobotWorld, state: u16, target: usize, commands: &[f64]| {
        let (position, orientation) = world.core_pose();
        Sample {
            time: world.time(),
            position,
            orientation,
            yaw: world.forward_yaw(),
            state,
            target: target as u16,
            commands: commands.to_vec(),
            joints: world.joint_angles().to_vec(),
        }
    };
    traj.samples
        .push(record(&world, 0, 0, &vec![0.0; body.hinge_count()]));
    for _ in 0..steps {
        let truth = scenario.targets.get(target).and_then(|&t| world.observe(t));
        let obs = observer.observe(truth, target >= scenario.targets.len(), physics.control_period);
        let out = ctl.step(&obs, physics.control_period);
        let state = match states.iter().position(|s| s == out.state) {
            Some(i) => i,
            None => {
                states.push(out.state.to_string());
                states.len() - 1
            }
        };
        if out.reached && target < scenario.targets.len() {
            traj.reached.push(world.time());
            target += 1;
        }
        world.command(out.targets);
        let commands = out.targets.to_vec();
        world.step();
        if let Some(why) = world.check() {
            traj.invalid = Some((world.time(), why));
            break;
        }
        traj.samples.push(record(&world, state as u16, target, &commands));
    }
    traj.states = states;
    Ok(traj)
}
