//! Where the robot starts, where its targets are, and how well it sees them.

use crate::controller::{LostTimer, Observation, TargetObservation};
use crate::error::{Result, RobotError};
use crate::physics::Pose2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// How far (rad) [`Scenario::on_its_back`] turns a pose from lying flat on its back, in roll
/// and in pitch each (20 degrees).
pub const ON_ITS_BACK_SPREAD: f64 = 0.35;

/// The target sensor (the core's camera in a real robot).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensorModel {
    /// Full horizontal field of view (rad); a target outside it is not visible. 2·pi sees all round.
    pub field_of_view: f64,
    /// Largest distance at which a target is visible (m).
    pub range: f64,
    /// Standard deviation of the Gaussian noise added to the angle (rad).
    pub angle_noise: f64,
    /// Standard deviation of the Gaussian noise added to the distance (m).
    pub distance_noise: f64,
}

impl Default for SensorModel {
    /// Sees every target all round, without noise.
    fn default() -> Self {
        SensorModel {
            field_of_view: TAU,
            range: f64::INFINITY,
            angle_noise: 0.0,
            distance_noise: 0.0,
        }
    }
}

/// A search-and-chase scenario: targets visited in order from a start pose.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Target positions on the ground (m), taken one after another.
    pub targets: Vec<[f64; 2]>,
    /// Start pose of the core.
    #[serde(default)]
    pub start: Pose2,
    /// The target sensor.
    #[serde(default)]
    pub sensor: SensorModel,
    /// Seed of the sensor noise.
    #[serde(default)]
    pub seed: u64,
}

impl Scenario {
    /// The paper's first scenario: one target at (0, 5) m, start at the origin facing +x.
    pub fn one_target() -> Self {
        Scenario {
            targets: vec![[0.0, 5.0]],
            start: Pose2::default(),
            sensor: SensorModel::default(),
            seed: 0,
        }
    }

    /// The paper's second scenario: targets at (0, 3) m then (3, 0) m.
    pub fn two_targets() -> Self {
        Scenario {
            targets: vec![[0.0, 3.0], [3.0, 0.0]],
            ..Self::one_target()
        }
    }

    /// The righting task's start, pose `seed`: no target, the robot on its back at the origin
    /// (rolled pi about its forward axis), rolled a further and pitched by up to
    /// [`ON_ITS_BACK_SPREAD`] rad each way and turned to any heading, all drawn uniformly from a
    /// ChaCha8 stream seeded with `seed`, and placed with its lowest box on the ground (from
    /// where it settles). Pose 0 is drawn like the others.
    pub fn on_its_back(seed: u64) -> Self {
        Self::on_its_back_within(seed, ON_ITS_BACK_SPREAD)
    }

    /// [`Scenario::on_its_back`] with roll and pitch turned by up to `spread` rad each way
    /// (finite, at least 0).
    pub fn on_its_back_within(seed: u64, spread: f64) -> Self {
        Self::lying(seed, std::f64::consts::PI, spread)
    }

    /// The robot lying rolled `roll` rad about its forward axis (pi: on its back, pi/2 on its
    /// side), with roll and pitch further turned by up to `spread` rad each way (finite, at
    /// least 0) and any heading, drawn as [`Scenario::on_its_back`] draws them from `seed`; no
    /// targets.
    pub fn lying(seed: u64, roll: f64, spread: f64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let spread = rand_distr::Uniform::new_inclusive(-spread, spread).expect("a finite spread");
        let (turn, pitch) = (spread.sample(&mut rng), spread.sample(&mut rng));
        let heading = rand_distr::Uniform::new(0.0, TAU)
            .expect("a finite range")
            .sample(&mut rng);
        Scenario {
            targets: Vec::new(),
            start: Pose2 {
                heading,
                roll: roll + turn,
                pitch,
                ..Pose2::default()
            },
            ..Self::one_target()
        }
    }

    /// `one` ([`Scenario::one_target`]), `two` ([`Scenario::two_targets`]), or else the path of a
    /// scenario YAML file, read and validated.
    pub fn named(name: &str) -> Result<Self> {
        match name {
            "one" => Ok(Self::one_target()),
            "two" => Ok(Self::two_targets()),
            path => {
                let text = yaml_guard::read(std::path::Path::new(path)).map_err(|source| RobotError::Io {
                    path: path.to_string(),
                    source,
                })?;
                Self::from_yaml(&text)
            }
        }
    }

    /// A scenario from the YAML text of a scenario file, validated.
    pub fn from_yaml(text: &str) -> Result<Self> {
        let s: Scenario = yaml_guard::from_str(text).map_err(|source| RobotError::Yaml {
            what: "scenario",
            source,
        })?;
        s.validate()?;
        Ok(s)
    }

    /// Checks every number.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(RobotError::InvalidScenario(m));
        for (i, t) in self.targets.iter().enumerate() {
            if !(t[0].is_finite() && t[1].is_finite()) {
                return bad(format!("targets[{i}] = {t:?} is not a finite point"));
            }
        }
        let s = &self.start;
        if ![s.x, s.y, s.heading, s.roll, s.pitch]
            .iter()
            .all(|v| v.is_finite())
        {
            return bad(format!("start = {s:?} is not finite"));
        }
        let m = &self.sensor;
        if m.field_of_view.is_nan() || m.field_of_view <= 0.0 || m.range.is_nan() || m.range <= 0.0 {
            return bad("sensor.field_of_view and sensor.range must be > 0".into());
        }
        if !(m.angle_noise >= 0.0
            && m.angle_noise.is_finite()
            && m.distance_noise >= 0.0
            && m.distance_noise.is_finite())
        {
            return bad("sensor noise must be finite and >= 0".into());
        }
        Ok(())
    }
}

/// Turns true target geometry into what the robot observes, step by step.
#[derive(Debug, Clone)]
pub struct Observer {
    sensor: SensorModel,
    rng: ChaCha8Rng,
    lost: LostTimer,
}

impl Observer {
    /// A fresh observer for `scenario`.
    pub fn new(scenario: &Scenario) -> Self {
        Observer {
            sensor: scenario.sensor,
            rng: ChaCha8Rng::seed_from_u64(scenario.seed),
            lost: LostTimer::default(),
        }
    }

    /// The observation for one control step of `dt` s; `truth` is the exact angle and distance
    /// to the current target, `None` when the robot cannot see it (its camera is not level,
    /// [`crate::physics::RobotWorld::observe`]) or every target has been reached (`all_reached`);
    /// `tilt` is the core's, exact (the IMU's orientation).
    pub fn observe(
        &mut self,
        truth: Option<TargetObservation>,
        all_reached: bool,
        tilt: f64,
        dt: f64,
    ) -> Observation {
        // Two draws every step, used or not, so the noise sequence does not depend on visibility.
        let na: f64 = StandardNormal.sample(&mut self.rng);
        let nd: f64 = StandardNormal.sample(&mut self.rng);
        let visible = truth
            .filter(|t| t.angle.abs() <= self.sensor.field_of_view / 2.0 && t.distance <= self.sensor.range);
        let target = visible.map(|t| TargetObservation {
            angle: crate::math::wrap_angle(t.angle + self.sensor.angle_noise * na),
            distance: (t.distance + self.sensor.distance_noise * nd).max(0.0),
        });
        Observation {
            lost_for: self.lost.update(target.is_some(), dt),
            target,
            all_reached,
            tilt,
        }
    }
}
