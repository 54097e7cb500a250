//! The two objectives of the paper (section 3.6), computed from a recorded trajectory.

use crate::math::{angle_to, forward_level, path_length, turn_between, up_z, wrap_angle};
use crate::simulate::{Sample, Trajectory};
use serde::{Deserialize, Serialize};

/// Eq. 5, the paper's rotation: `sum_t |wrap(o(t) - o(t-1))|` over heading samples `o` (rad,
/// [`sample_headings`]).
/// Rewards any turning, including wobbling back and forth.
pub fn rotation(headings: &[f64]) -> f64 {
    headings.windows(2).map(|w| wrap_angle(w[1] - w[0]).abs()).sum()
}

/// The net variant: `|sum_t wrap(o(t) - o(t-1))|`, the total turn in one direction (rad).
pub fn net_rotation(headings: &[f64]) -> f64 {
    headings
        .windows(2)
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
    let e3 = path_length(path.iter().copied());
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

/// The heading o(t) of Eq. 5 every `period` seconds (the first sample at t = 0): the forward
/// yaw at the start plus the turns about the vertical between samples ([`turn_between`]), not
/// wrapped. For a core that stays level this is its forward yaw (up to 2 pi); a tilted core
/// cannot score rotation from the noise in the yaw of its forward axis.
pub fn sample_headings(traj: &Trajectory, period: f64) -> Vec<f64> {
    accumulate_turns(traj, period, |p, s| turn_between(p.orientation, s.orientation))
}

/// The forward yaw of the first sample taken every `period` seconds, then at each later one
/// the last heading plus `turn(previous sample, this sample)`.
fn accumulate_turns(traj: &Trajectory, period: f64, turn: impl Fn(&Sample, &Sample) -> f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut last: Option<(f64, &Sample)> = None;
    for s in traj.every(period) {
        let h = last.map_or(s.yaw, |(h, p)| h + turn(p, s));
        out.push(h);
        last = Some((h, s));
    }
    out
}

/// The least horizontal length of the forward axis ([`forward_level`]) at which the camera's
/// yaw counts as a heading in [`sample_camera_headings`]: cos 60 degrees, a camera looking at
/// most 60 degrees up or down.
pub const CAMERA_LEVEL: f64 = 0.5;

/// The heading o(t) of Eq. 5 as the camera sees it, every `period` seconds (the first sample at
/// t = 0): the yaw of the core's forward axis (where its camera looks, the paper's "forward
/// orientation") at the start, plus between samples the change of that yaw when the forward
/// axis is at least [`CAMERA_LEVEL`] level at both (else nothing), not wrapped. Unlike
/// [`sample_headings`] a core that wobbles in a cone without turning its camera scores nothing
/// (the turns about the vertical of a wobble add up to 2 pi (1 - cos tilt) per cycle), and
/// unlike the bare yaw a core standing on its face cannot score the flips of an undefined yaw.
pub fn sample_camera_headings(traj: &Trajectory, period: f64) -> Vec<f64> {
    accumulate_turns(traj, period, |p, s| {
        let level = forward_level(p.orientation).min(forward_level(s.orientation));
        if level >= CAMERA_LEVEL {
            wrap_angle(s.yaw - p.yaw)
        } else {
            0.0
        }
    })
}

/// The share of the samples taken every `period` seconds (the first at t = 0) at which the
/// camera sees `target` (m) within `cone` rad of where it looks, with the core upright: the
/// angle between the forward axis's yaw and the bearing of the target from the core, the angle
/// the target sensor reports ([`angle_to`]), is at most `cone`, the forward axis is at least
/// [`CAMERA_LEVEL`] level, and the up axis's world z ([`up_z`]) is at least `min_up` (a core on
/// its back sees the target too, but with its steering mirrored: its left hinges are on the
/// world's right). 0 for a trajectory without samples.
pub fn in_sight(traj: &Trajectory, target: [f64; 2], cone: f64, min_up: f64, period: f64) -> f64 {
    let (mut seen, mut n) = (0usize, 0usize);
    for s in traj.every(period) {
        n += 1;
        let level = forward_level(s.orientation) >= CAMERA_LEVEL && up_z(s.orientation) >= min_up;
        if level && angle_to([s.position[0], s.position[1]], s.yaw, target).abs() <= cone {
            seen += 1;
        }
    }
    if n == 0 { 0.0 } else { seen as f64 / n as f64 }
}

/// The headings `headings` (taken at the samples of [`sample_headings`]) with every turn made
/// while the core was not upright taken out: the turn between samples `i` and `i + 1` counts
/// only when the core's up axis ([`up_z`]) is at least `min` at both, so a robot that rolls
/// over or wags on its back scores no rotation for it. `ups` holds [`up_z`] at the same
/// samples (`sample_ups`).
pub fn upright_headings(headings: &[f64], ups: &[f64], min: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(headings.len());
    let mut h = headings.first().copied().unwrap_or(0.0);
    for (i, &heading) in headings.iter().enumerate() {
        if i > 0 && ups[i - 1] >= min && ups[i] >= min {
            h += heading - headings[i - 1];
        }
        out.push(h);
    }
    out
}

/// [`up_z`] of the core every `period` seconds (the samples of [`sample_headings`]).
pub fn sample_ups(traj: &Trajectory, period: f64) -> Vec<f64> {
    traj.every(period).map(|s| up_z(s.orientation)).collect()
}

/// The righting measure of a robot that starts on its back, from the world z of its core's up
/// axis sampled over the run (`ups`, [`sample_ups`]): `(u_T + mean_t u_t) / 2`, from -1 (on its
/// back throughout) to 1 (upright throughout). The last sample `u_T` rewards being upright at
/// the end, the only thing a righting brain is for; alone it is flat (-1) for every brain that
/// does not flip the robot over, so evolution would have no slope to climb. The mean is that
/// slope: rocking the core onto its side already raises it (a core on its side has u = 0), and
/// a brain that rights the robot sooner and keeps it up scores more than one that gets there at
/// the last moment. Empty `ups` score -1.
pub fn righting(ups: &[f64]) -> f64 {
    let Some(&last) = ups.last() else {
        return -1.0;
    };
    let mean = ups.iter().sum::<f64>() / ups.len() as f64;
    (last + mean) / 2.0
}

/// The first time (s) at which the core has been tilted less than `level` rad from upright for
/// `settle` s without a break, judged at every sample of `traj`; `None` if never.
pub fn upright_after(traj: &Trajectory, level: f64, settle: f64) -> Option<f64> {
    let min_up = level.cos();
    let mut since = None;
    for s in &traj.samples {
        if up_z(s.orientation) > min_up {
            let t0 = *since.get_or_insert(s.time);
            if s.time - t0 >= settle {
                return Some(s.time);
            }
        } else {
            since = None;
        }
    }
    None
}

/// Ground positions of a trajectory taken every `period` seconds (the first sample at t = 0).
pub fn sample_path(traj: &Trajectory, period: f64) -> Vec<[f64; 2]> {
    traj.every(period)
        .map(|s| [s.position[0], s.position[1]])
        .collect()
}

#[cfg(test)]
mod tests {
    //! Eqs. 5 and 6 worked by hand.
    use super::*;

    use std::f64::consts::FRAC_PI_2;
    use std::f64::consts::PI;

    #[test]
    fn righting_averages_the_last_up_and_the_mean_up() {
        // Last 1, mean (-1 - 1 + 0 + 1) / 4 = -0.25: (1 - 0.25) / 2.
        assert_eq!(righting(&[-1.0, -1.0, 0.0, 1.0]), 0.375);
        assert_eq!(righting(&[-1.0; 5]), -1.0);
        assert_eq!(righting(&[1.0; 5]), 1.0);
        // On its side the whole time: the slope's first step.
        assert_eq!(righting(&[-1.0, 0.0, 0.0, 0.0]), -0.125);
        assert_eq!(righting(&[]), -1.0);
    }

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
    fn turns_made_on_its_back_do_not_count_when_upright_is_asked() {
        // Headings 0, 0.5, 1.5, 1.0, 1.25 with the core upright (1), tilted (0.4), on its back
        // (-0.9), upright, upright. Gate 0: the turns 0->1 (0.5) and 3->4 (0.25) count, the two
        // around the sample on its back do not -> 0, 0.5, 0.5, 0.5, 0.75; Eq. 5 gives 0.75.
        let headings = [0.0, 0.5, 1.5, 1.0, 1.25];
        let ups = [1.0, 0.4, -0.9, 1.0, 1.0];
        let kept = upright_headings(&headings, &ups, 0.0);
        assert_eq!(kept, vec![0.0, 0.5, 0.5, 0.5, 0.75]);
        assert_eq!(rotation(&kept), 0.75);
        assert_eq!(rotation(&headings), 0.5 + 1.0 + 0.5 + 0.25);
        // Gate 0.5: the tilted sample drops the turn 1->2 as well, and the one before it.
        assert_eq!(
            upright_headings(&headings, &ups, 0.5),
            vec![0.0; 4].into_iter().chain([0.25]).collect::<Vec<_>>()
        );
        // Gate -1: everything counts, the headings come back as they were.
        assert_eq!(upright_headings(&headings, &ups, -1.0), headings.to_vec());
        assert!(upright_headings(&[], &[], 0.0).is_empty());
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

    fn quat(axis: [f64; 3], angle: f64) -> [f64; 4] {
        let (s, c) = (angle / 2.0).sin_cos();
        [axis[0] * s, axis[1] * s, axis[2] * s, c]
    }

    fn mul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        [
            a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
            a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
            a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
            a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
        ]
    }

    /// Yaw of the rotated x axis projected on the ground, as `RobotWorld::forward_yaw`.
    fn forward_yaw(q: [f64; 4]) -> f64 {
        let [fx, fy] = crate::math::forward_xy(q);
        fy.atan2(fx)
    }

    const X: [f64; 3] = [1.0, 0.0, 0.0];
    const Y: [f64; 3] = [0.0, 1.0, 0.0];
    const Z: [f64; 3] = [0.0, 0.0, 1.0];

    #[test]
    fn a_turn_about_the_vertical_is_the_yaw_difference_whatever_the_tilt() {
        for tilt in [0.0, 0.5, -1.2] {
            for (a, b) in [(0.3, 1.1), (3.0, -3.0), (-0.2, -2.9)] {
                let qa = mul(quat(Z, a), quat(Y, tilt));
                let qb = mul(quat(Z, b), quat(Y, tilt));
                let turn = turn_between(qa, qb);
                assert!((turn - wrap_angle(b - a)).abs() < 1e-12, "{tilt} {a} {b}: {turn}");
            }
        }
    }

    #[test]
    fn a_core_standing_on_its_face_and_trembling_does_not_turn() {
        // Forward axis straight up (pitch -90 deg), then tremors of 0.02 rad about the core's
        // y and z (horizontal now) and 0.005 rad about its x (now vertical: a real small turn).
        let up = mul(quat(Z, 0.7), quat(Y, -FRAC_PI_2));
        let qs: Vec<[f64; 4]> = (0..40)
            .map(|k| {
                let s = if k % 2 == 0 { 1.0 } else { -1.0 };
                mul(
                    up,
                    mul(quat(X, 0.005 * s), mul(quat(Y, 0.02 * s), quat(Z, 0.02 * s))),
                )
            })
            .collect();
        let yaw_jump = qs
            .windows(2)
            .map(|w| wrap_angle(forward_yaw(w[1]) - forward_yaw(w[0])).abs())
            .fold(0.0, f64::max);
        let turn = qs
            .windows(2)
            .map(|w| turn_between(w[0], w[1]).abs())
            .fold(0.0, f64::max);
        // The forward axis' yaw jumps by more than 2 rad between tremors: Eq. 5 on it would
        // count tens of radians of "rotation"; the turn about the vertical is the 0.01 rad
        // swing about the core's x (up to second-order terms of the tilts).
        assert!(yaw_jump > 2.0, "{yaw_jump}");
        assert!((turn - 0.01).abs() < 1e-3, "{turn}");
    }

    #[test]
    fn headings_accumulate_the_turns_between_samples() {
        // 0.25 rad per 0.1 s about the vertical with the core pitched 0.5 rad, sampled every
        // 0.2 s: headings 0, 0.5, 1.0, ... not wrapped, so 20 samples turn 9.5 rad.
        let qs = (0..40).map(|k| mul(quat(Z, 0.25 * k as f64), quat(Y, 0.5)));
        let traj = trajectory(qs, 0.1);
        let h = sample_headings(&traj, 0.2);
        assert_eq!(h.len(), 20);
        for (k, h) in h.iter().enumerate() {
            assert!((h - 0.5 * k as f64).abs() < 1e-9, "{k}: {h}");
        }
        assert!((rotation(&h) - 9.5).abs() < 1e-9 && (net_rotation(&h) - 9.5).abs() < 1e-9);
    }

    fn trajectory(qs: impl Iterator<Item = [f64; 4]>, dt: f64) -> Trajectory {
        let samples = qs
            .enumerate()
            .map(|(k, q)| Sample {
                time: dt * k as f64,
                position: [0.0; 3],
                orientation: q,
                yaw: forward_yaw(q),
                state: 0,
                target: 0,
                commands: Vec::new(),
                joints: Vec::new(),
            })
            .collect();
        Trajectory {
            samples,
            states: vec!["rotate".into()],
            reached: Vec::new(),
            invalid: None,
            steps_per_control: 1,
        }
    }

    #[test]
    fn the_target_is_in_sight_while_the_level_upright_camera_looks_within_the_cone() {
        // The core stays at the origin. Level yaws 0, 0.3, 0.6, 0.9, -0.7 and 3.0 rad, then
        // yaw 0 with the camera pitched 70 degrees up, then yaw 0.1 on its back (rolled pi
        // about its forward axis: the camera level, the up axis down). Towards (5, 0) with a
        // 0.8 rad cone the first three and -0.7 see it (4 of 8; 0.9 is past the cone, the
        // steep camera sees nothing, the core on its back counts only when min_up allows it);
        // towards (-5, 0) only 3.0 does (pi - 3.0 = 0.14 rad).
        let yaws = [0.0, 0.3, 0.6, 0.9, -0.7, 3.0];
        let qs = yaws
            .iter()
            .map(|&y| quat(Z, y))
            .chain([quat(Y, -70f64.to_radians()), mul(quat(Z, 0.1), quat(X, PI))]);
        let traj = trajectory(qs, 0.2);
        assert!((in_sight(&traj, [5.0, 0.0], 0.8, 0.0, 0.2) - 4.0 / 8.0).abs() < 1e-12);
        assert!((in_sight(&traj, [5.0, 0.0], 0.8, -1.0, 0.2) - 5.0 / 8.0).abs() < 1e-12);
        assert!((in_sight(&traj, [-5.0, 0.0], 0.8, 0.0, 0.2) - 1.0 / 8.0).abs() < 1e-12);
        // Sampled every 0.4 s: yaws 0, 0.6, -0.7 and the steep camera, 3 of 4.
        assert!((in_sight(&traj, [5.0, 0.0], 0.8, 0.0, 0.4) - 0.75).abs() < 1e-12);
    }

    #[test]
    fn a_core_wobbling_in_a_cone_turns_about_the_vertical_but_not_its_camera() {
        // Tilted 0.5 rad about a horizontal axis that circles once every 2 s, without spin:
        // q = Rz(phi) Ry(0.5) Rz(-phi). Its angular velocity has a world z of
        // (1 - cos 0.5) dphi/dt, so 10 cycles add up 20 pi (1 - cos 0.5) = 7.69 rad of turns
        // about the vertical, while the forward axis only nods about a fixed mean yaw.
        let wobble = |k: usize| {
            let phi = std::f64::consts::TAU * k as f64 / 20.0;
            mul(quat(Z, phi), mul(quat(Y, 0.5), quat(Z, -phi)))
        };
        let traj = trajectory((0..=200).map(wobble), 0.1);
        let twist = sample_headings(&traj, 0.1);
        let expected = 20.0 * PI * (1.0 - 0.5f64.cos());
        // Sampled 20 times a cycle, each step's twist is that of a finite rotation: 0.03794 rad
        // against the continuous 0.03845 (1.3 % less).
        assert!(
            (net_rotation(&twist) - 0.987 * expected).abs() < 0.002 * expected,
            "{twist:?}"
        );
        let camera = sample_camera_headings(&traj, 0.1);
        assert_eq!(camera.len(), 201);
        assert!(net_rotation(&camera) < 1e-9, "{}", net_rotation(&camera));
        // Its yaw only nods, by at most 0.063 rad each way (worked out numerically).
        let nod = camera.iter().fold(0.0f64, |m, h| m.max(h.abs()));
        assert!((nod - 0.0632).abs() < 1e-3, "{nod}");
    }

    #[test]
    fn the_camera_heading_counts_level_turns_and_skips_a_camera_looking_up() {
        // Level turns of 0.1 rad per sample count in full; then, pitched 70 degrees up (the
        // forward axis 0.34 level, below CAMERA_LEVEL), 1 rad per sample counts nothing; level
        // again, 0.1 rad per sample counts again. The step into and out of the steep pose
        // counts nothing either.
        let steep = -70f64.to_radians();
        let qs = (0..30).map(|k| match k {
            0..10 => quat(Z, 0.1 * k as f64),
            10..20 => mul(quat(Z, 0.9 + (k - 9) as f64), quat(Y, steep)),
            _ => quat(Z, 5.0 + 0.1 * (k - 20) as f64),
        });
        let h = sample_camera_headings(&trajectory(qs, 0.2), 0.2);
        assert!((forward_level(mul(quat(Z, 1.0), quat(Y, steep))) - 70f64.to_radians().cos()).abs() < 1e-12);
        for (k, h) in h.iter().enumerate() {
            let want = match k {
                0..10 => 0.1 * k as f64,
                10..21 => 0.9,
                _ => 0.9 + 0.1 * (k - 20) as f64,
            };
            assert!((h - want).abs() < 1e-9, "{k}: {h}, want {want}");
        }
    }
}
