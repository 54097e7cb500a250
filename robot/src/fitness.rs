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
    let straight = if params.penalise_retreat { e1.abs() } else { e1 };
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

#[cfg(test)]
mod tests {
    //! Eqs. 5 and 6 worked by hand.
    use super::*;

    fn line(from: [f64; 2], to: [f64; 2], n: usize) -> Vec<[f64; 2]> {
        (0..=n)
            .map(|k| {
                let t = k as f64 / n as f64;
                [from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1])]
            })
            .collect()
    }

    #[test]
    fn wrap_is_into_minus_pi_pi() {
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert!((wrap_angle(0.1 - 4.0 * PI) - 0.1).abs() < 1e-12);
    }

    #[test]
    fn a_spin_in_place_scores_its_total_turn() {
        // Two full turns in 0.25 rad steps: 8 pi both ways, across the +-pi seam.
        let yaws: Vec<f64> = (0..=(8.0 * PI / 0.25) as usize)
            .map(|k| wrap_angle(k as f64 * 0.25))
            .collect();
        let turned = (yaws.len() - 1) as f64 * 0.25;
        assert!((rotation(&yaws) - turned).abs() < 1e-9);
        assert!((net_rotation(&yaws) - turned).abs() < 1e-9);
        // Clockwise is the same amount.
        let cw: Vec<f64> = yaws.iter().map(|y| -y).collect();
        assert!((net_rotation(&cw) - turned).abs() < 1e-9);
    }

    #[test]
    fn a_wobble_scores_in_eq5_but_not_net() {
        // 0 -> 0.5 -> 0 -> 0.5 -> 0: Eq. 5 sums 4 x 0.5 = 2, the net turn is 0.
        let yaws = [0.0, 0.5, 0.0, 0.5, 0.0];
        assert!((rotation(&yaws) - 2.0).abs() < 1e-15);
        assert!(net_rotation(&yaws).abs() < 1e-15);
    }

    #[test]
    fn a_straight_walk_to_the_target() {
        // 2 m straight towards a target 5 m away: e1 = 2, e2 = 0, e3 = 2, delta = 0
        // -> 2 / 2 * (2 / 1 - 0) = 2.
        let f = follow_target(
            &line([0.0, 0.0], [0.0, 2.0], 10),
            [0.0, 5.0],
            &FollowParams::default(),
        );
        assert!(
            (f.e1 - 2.0).abs() < 1e-12
                && f.e2.abs() < 1e-12
                && (f.e3 - 2.0).abs() < 1e-12
                && f.delta.abs() < 1e-12
        );
        assert!((f.value - 2.0 * 2.0 / (2.0 + 1e-6)).abs() < 1e-12);
    }

    #[test]
    fn a_walk_at_45_degrees_off() {
        // From the origin to (1, 1) with the target at (0, 5): e1 = 1, e2 = 1, e3 = sqrt 2,
        // delta = pi/4 -> 1 / sqrt2 * (1 / (1 + pi/4) - 0.01).
        let f = follow_target(
            &line([0.0, 0.0], [1.0, 1.0], 4),
            [0.0, 5.0],
            &FollowParams::default(),
        );
        let expected = 1.0 / (2f64.sqrt() + 1e-6) * (1.0 / (1.0 + PI / 4.0) - 0.01);
        assert!((f.delta - PI / 4.0).abs() < 1e-12 && (f.e2 - 1.0).abs() < 1e-12);
        assert!((f.value - expected).abs() < 1e-12);
    }

    #[test]
    fn a_walk_away_from_the_target() {
        // 1 m straight away: e1 = -1, e2 = 0, e3 = 1, delta = pi.
        let path = line([0.0, 0.0], [0.0, -1.0], 5);
        let literal = follow_target(
            &path,
            [0.0, 5.0],
            &FollowParams {
                penalise_retreat: false,
                ..Default::default()
            },
        );
        let fixed = follow_target(&path, [0.0, 5.0], &FollowParams::default());
        let r = 1.0 / (1.0 + 1e-6) * (1.0 / (PI + 1.0));
        // As printed, Eq. 6 rewards the retreat (-1 * -x > 0); with |e1| it is penalised.
        assert!((literal.value - r).abs() < 1e-12);
        assert!((fixed.value + r).abs() < 1e-12);
    }

    #[test]
    fn a_detour_costs_through_the_path_length() {
        // Out 1 m sideways and back, then 2 m to the target: e1 = 2, e3 = 4 -> half of the
        // straight walk's score.
        let mut path = line([0.0, 0.0], [1.0, 0.0], 2);
        path.extend(line([1.0, 0.0], [0.0, 0.0], 2).into_iter().skip(1));
        path.extend(line([0.0, 0.0], [0.0, 2.0], 4).into_iter().skip(1));
        let f = follow_target(&path, [0.0, 5.0], &FollowParams::default());
        assert!((f.e3 - 4.0).abs() < 1e-12);
        assert!((f.value - 2.0 / (4.0 + 1e-6) * 2.0).abs() < 1e-12);
    }

    #[test]
    fn standing_still_scores_zero() {
        let f = follow_target(&[[0.0, 0.0]; 5], [0.0, 5.0], &FollowParams::default());
        assert_eq!(f.value, 0.0);
        assert_eq!(rotation(&[0.3; 5]), 0.0);
    }
}
