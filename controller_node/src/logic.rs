//! The controller node's behaviour apart from DDS: observation checks, the target timeout,
//! `lost_for`, the decision tree and the brains (the same `robot::controller::Controller` the
//! trainer evaluates with), and command clamping.

use msgs::TargetObservation;
use robot::artifact::Artifact;
use robot::controller::{Controller, LostTimer, Observation, TargetObservation as Seen};

/// One control step's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// Hinge position commands (rad), clamped to the servo range.
    pub commands: Vec<f64>,
    /// The active brain, or `stop`.
    pub state: String,
    /// True when this step marked the current target reached.
    pub reached: bool,
}

/// The node's state between steps.
pub struct Logic {
    controller: Controller,
    servo: robot::body::Servo,
    hinges: usize,
    /// Observations older than this (s) count as no target (`observation_timeout`).
    pub timeout: f64,
    latest: Option<(TargetObservation, f64)>,
    lost: LostTimer,
    /// Observations dropped (non-finite or out of range).
    pub ignored: u64,
    /// Samples on the node's inputs (`target`, `/clock`) that did not decode as their type (a
    /// peer sending another type under the type's name, or broken bytes).
    pub undecodable: u64,
    /// Targets reached so far.
    pub reached: u32,
    /// The core's tilt from the latest orientation (rad, [`Logic::orient`]); 0 (upright) until
    /// one arrives.
    tilt: f64,
    reads_tilt: bool,
    /// The jumps of the node's time so far.
    pub jumps: TimeJumps,
}

impl Logic {
    /// A controller for `artifact`; observations older than `timeout` seconds count as no target.
    pub fn new(artifact: &Artifact, timeout: f64) -> robot::Result<Self> {
        Ok(Logic {
            controller: Controller::new(&artifact.body, &artifact.controller)?,
            servo: *artifact.body.servo(),
            hinges: artifact.body.hinge_count(),
            timeout,
            latest: None,
            lost: LostTimer::default(),
            ignored: 0,
            undecodable: 0,
            reached: 0,
            tilt: 0.0,
            jumps: TimeJumps::default(),
            reads_tilt: artifact
                .controller
                .tree
                .thresholds()
                .iter()
                .any(|t| t.kind.starts_with("tilt_")),
        })
    }

    /// Whether the decision tree has conditions on the core's tilt (so it needs the `imu`).
    pub fn reads_tilt(&self) -> bool {
        self.reads_tilt
    }

    /// Takes the core's orientation `[x, y, z, w]` (an IMU's); a non-unit or non-finite one is
    /// dropped (counted in [`Logic::ignored`]). Returns whether it was kept.
    pub fn orient(&mut self, q: [f64; 4]) -> bool {
        let norm = q.iter().map(|v| v * v).sum::<f64>();
        let ok = norm.is_finite() && (norm - 1.0).abs() < 1e-3;
        if ok {
            self.tilt = robot::controller::tilt_of(q);
        } else {
            self.ignored += 1;
        }
        ok
    }

    /// Takes an observation received at `now` (s). A non-finite value, an angle outside
    /// [-pi, pi] or a negative distance drops it (counted in [`Logic::ignored`]); returns
    /// whether it was kept.
    pub fn observe(&mut self, msg: TargetObservation, now: f64) -> bool {
        let ok = !msg.visible
            || (msg.angle.is_finite()
                && msg.distance.is_finite()
                && msg.angle.abs() <= std::f64::consts::PI
                && msg.distance >= 0.0);
        if ok {
            self.latest = Some((msg, now));
        } else {
            self.ignored += 1;
        }
        ok
    }

    /// One control step of `dt` seconds at time `now`.
    pub fn step(&mut self, now: f64, dt: f64) -> Step {
        let fresh = self.latest.as_ref().filter(|(_, t)| now - t <= self.timeout);
        let target = fresh.filter(|(m, _)| m.visible).map(|(m, _)| Seen {
            angle: m.angle,
            distance: m.distance,
        });
        let all_reached = fresh.is_some_and(|(m, _)| m.all_reached);
        let obs = Observation {
            target,
            lost_for: self.lost.update(target.is_some(), dt),
            all_reached,
            tilt: self.tilt,
        };
        let out = self.controller.step(&obs, dt);
        if out.reached {
            self.reached += 1;
        }
        Step {
            commands: out.targets.iter().map(|&v| self.servo.clamp_command(v)).collect(),
            state: out.state.to_string(),
            reached: out.reached,
        }
    }

    /// Sets one of the decision tree's thresholds from the next step on; false when the tree
    /// has none of that name ([`robot::controller::DecisionTree::set_threshold`]).
    pub fn set_threshold(&mut self, name: &str, value: f64) -> bool {
        self.controller.set_threshold(name, value)
    }

    /// Commands that put every hinge at neutral (sent on shutdown).
    pub fn neutral(&self) -> Vec<f64> {
        vec![0.0; self.hinges]
    }
}

/// A jump of the node's time forward by more than this at once (s) is logged as one; every
/// step back is.
pub const JUMP_AHEAD: f64 = 1.0;

/// The jumps of the node's time (`/clock` with `use_sim_time`, the observations' stamps in
/// lockstep): back, or forward by more than [`JUMP_AHEAD`] at once.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TimeJumps {
    last: Option<f64>,
    /// Jumps seen so far.
    pub count: u64,
}

impl TimeJumps {
    /// Time `t` (s) seen; the time it jumped from, when it is a jump.
    pub fn seen(&mut self, t: f64) -> Option<f64> {
        let from = self.last.filter(|&last| t < last || t > last + JUMP_AHEAD);
        self.last = Some(t);
        self.count += u64::from(from.is_some());
        from
    }

    /// The log line of a jump from `from` to `to` (s).
    pub fn line(from: f64, to: f64) -> String {
        let way = if to < from { "back" } else { "forward" };
        format!("controller_node: time jumped {way} from {from:.3} s to {to:.3} s; stepping on from there")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use msgs::Header;

    #[test]
    fn a_time_jump_is_a_step_back_or_more_than_a_second_ahead() {
        let mut jumps = TimeJumps::default();
        let dt = 1.0 / 60.0;
        assert_eq!(jumps.seen(10.0), None);
        assert_eq!(jumps.seen(10.0), None, "time standing still is no jump");
        assert_eq!(jumps.seen(10.0 + dt), None);
        assert_eq!(jumps.seen(10.5), None, "half a second ahead at once is none");
        assert_eq!(jumps.seen(2f64.powi(31) - 1.0), Some(10.5));
        assert_eq!(jumps.seen(20.0), Some(2f64.powi(31) - 1.0));
        assert_eq!(jumps.seen(20.0 + dt), None);
        assert_eq!(jumps.count, 2);
        assert_eq!(
            TimeJumps::line(2147483647.0, 20.0),
            "controller_node: time jumped back from 2147483647.000 s to 20.000 s; stepping on from there"
        );
    }

    fn artifact() -> Artifact {
        Artifact::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../params/robots/quick.yaml"
        )))
        .unwrap()
    }

    fn seen(angle: f64, distance: f64) -> TargetObservation {
        TargetObservation {
            header: Header::default(),
            visible: true,
            angle,
            distance,
            all_reached: false,
        }
    }

    #[test]
    fn a_stale_target_sends_the_robot_back_to_searching() {
        let mut l = Logic::new(&artifact(), 0.5).unwrap();
        let dt = 1.0 / 60.0;
        assert!(l.observe(seen(0.05, 3.0), 0.0));
        assert_eq!(l.step(0.0, dt).state, "follow", "target ahead: follow");
        // No observation any more: after the 0.5 s timeout the target counts as lost, and
        // Fig. 3's tree leaves `follow` after 1 s lost.
        let mut t = 0.0;
        let mut state = String::new();
        while t < 2.0 && state != "rotate" {
            t += dt;
            state = l.step(t, dt).state;
        }
        assert_eq!(state, "rotate");
        assert!(
            (1.4..1.6).contains(&t),
            "back to searching at {t} s (0.5 s timeout + 1 s lost)"
        );
    }

    #[test]
    fn bad_observations_are_counted_and_commands_stay_in_range() {
        let mut l = Logic::new(&artifact(), 0.5).unwrap();
        for bad in [
            seen(f64::NAN, 1.0),
            seen(0.1, f64::INFINITY),
            seen(4.0, 1.0),
            seen(0.1, -1.0),
        ] {
            assert!(!l.observe(bad, 0.0));
        }
        assert_eq!(l.ignored, 4);
        // Invisible targets may carry anything: nothing is read from them.
        assert!(l.observe(
            TargetObservation {
                visible: false,
                angle: f64::NAN,
                ..seen(0.0, 0.0)
            },
            0.0
        ));
        let range = std::f64::consts::FRAC_PI_3;
        for k in 0..600 {
            let s = l.step(k as f64 / 60.0, 1.0 / 60.0);
            assert!(s.commands.iter().all(|c| c.abs() <= range));
        }
        assert_eq!(l.neutral(), vec![0.0; 9]);
    }
}
