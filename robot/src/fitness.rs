//! The two objectives of the paper (section 3.6), computed from a recorded trajectory.

use crate::simulate::Trajectory;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Wraps an angle into (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI { w - 2.0 * PI } else { w }
}

/// Eq. 5, the paper's rotation: `sum_t |wrap(o(t) - o(t-1))|` over yaw samples `o` (rad).
/// Rewards any turning, including wobbling back and forth.
pub fn rotation(yaws: &[f64]) -> f64 {
    yaws.windows(2).map(|w| wrap_angle(w[1] - w[0]).abs()).sum()
}

/// The net variant: `|sum_t wrap(o(t) - o(t-1))|`, the total turn in one direction (rad).
pub fn net_rotation(yaws: &[f64]) -> f64 {
    yaws.windows(2)
        .map(|w| wrap_angle(w[1] - w[0]))
        .sum::<f64>()
        .abs()
}

/// Parameters of Eq. 6.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FollowParams {
    /// Penalty weight on the end point's distance from the ideal line (paper: 0.01).
    pub p1: f64,
    /// Keeps the ratio finite for a robot that does not move (m).
    pub epsilon: f64,
    /// Eq. 6 as printed rewards walking *away* from the target (e1 < 0 makes both factors
    /// negative and the product positive). With this on, the first factor uses |e1| so that
    /// retreating scores below standing still. Off reproduces the paper literally.
    pub penalise_retreat: bool,
}

impl Default for FollowParams {
    fn default() -> Self {
        FollowParams {
            p1: 0.01,
            epsilon: 1e-6,
            penalise_retreat: true,
        }
    }
}

/// The terms of Eq. 6, for inspection.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FollowTerms {
    /// Signed distance travelled along the start-to-target line (m).
    pub e1: f64,
    /// Distance of the end point from that line (m).
    pub e2: f64,
    /// Path length (m).
    pub e3: f64,
    /// Angle between the ideal and the travelled direction, in [0, pi] (rad).
    pub delta: f64,
    /// The fitness value.
    pub value: f64,
}

/// Eq. 6, follow target: `e1 / (e3 + eps) * (e1 / (delta + 1) - p1 * e2)` for a path of ground
/// points `path` (m) and a `target` (m). The path length `e3` sums the distances between
/// consecutive points, so it depends on how densely the path is sampled.
pub fn follow_target(path: &[[f64; 2]], target: [f64; 2], params: &FollowParams) -> FollowTerms {
    let (Some(&p0), Some(&p1)) = (path.first(), path.last()) else {
        return FollowTerms {
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            delta: 0.0,
            value: 0.0,
        };
    };
    let ideal = [target[0] - p0[0], target[1] - p0[1]];
    let len = ideal[0].hypot(ideal[1]);
    let u = if len > 0.0 {
        [ideal[0] / len, ideal[1] / len]
    } else {
        [1.0, 0.0]
    };
    let moved = [p1[0] - p0[0], p1[1] - p0[1]];
    let e1 = moved[0] * u[0] + moved[1] * u[1];
    let e2 = (moved[0] * u[1] - moved[1] * u[0]).abs();
    let e3: f64 = path
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum();
    let delta = if moved == [0.0, 0.0] {
        0.0
    } else {
        wrap_angle(moved[1].atan2(moved[0]) - u[1].atan2(u[0])).abs()
    };
    let straight = if params.penalise_retreat {
        e1.abs()
    } else {
        e1
    };
    let value = straight / (e3 + params.epsilon) * (e1 / (delta + 1.0) - params.p1 * e2);
    FollowTerms {
        e1,
        e2,
        e3,
        delta,
        value,
    }
}

/// Yaw samples of a trajectory taken every `period` seconds (the first sample at t = 0).
pub fn sample_yaws(traj: &Trajectory, period: f64) -> Vec<f64> {
    sample(traj, period).map(|s| s.yaw).collect()
}

/// Ground positions of a trajectory taken every `period` seconds (the first sample at t = 0).
pub fn sample_path(traj: &Trajectory, period: f64) -> Vec<[f64; 2]> {
    sample(traj, period)
        .map(|s| [s.position[0], s.position[1]])
        .collect()
}

fn sample(traj: &Trajectory, period: f64) -> impl Iterator<Item = &crate::simulate::Sample> {
    let mut next = 0.0;
    let eps = 1e-9;
    traj.samples.iter().filter(move |s| {
        if s.time + eps >= next {
            next += period;
            true
        } else {
            false
        }
    })
}
