//! Angles, orientation and ground geometry used wherever trajectories are measured: the
//! physics (sensor angles), the scenario (sensor noise), fitness (Eqs. 5 and 6) and the
//! trainer's search-and-chase evaluation. One definition each.

use std::f64::consts::PI;

/// Wraps an angle into (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI { w - 2.0 * PI } else { w }
}

/// The turn about the vertical (rad, in (-pi, pi], positive counter-clockwise) that takes the
/// orientation `a` to `b` (quaternions `[x, y, z, w]`): the twist about the world z axis of
/// `b * a^-1`. Unlike the difference of two forward-axis yaws it is meaningful whatever the
/// core's tilt: a core standing on its face has a forward yaw that flips by pi with every
/// tremor, but it hardly turns.
pub fn turn_between(a: [f64; 4], b: [f64; 4]) -> f64 {
    // z and w of b * conj(a).
    let z = b[3] * -a[2] + b[2] * a[3] + b[0] * -a[1] - b[1] * -a[0];
    let w = b[3] * a[3] + b[0] * a[0] + b[1] * a[1] + b[2] * a[2];
    wrap_angle(2.0 * z.atan2(w))
}

/// World z of the up axis (local +z) of a body with orientation `[x, y, z, w]`: the z of
/// R e_z, 1 - 2 (x^2 + y^2), the cosine of its tilt. Negative: upside down, on its back.
pub fn up_z(orientation: [f64; 4]) -> f64 {
    let [x, y, _, _] = orientation;
    1.0 - 2.0 * (x * x + y * y)
}

/// The horizontal length of the forward axis (local +x) of a body with orientation
/// `[x, y, z, w]`: 1 when the camera looks level, 0 when it looks straight up or down, where its
/// yaw means nothing.
pub fn forward_level(orientation: [f64; 4]) -> f64 {
    let [fx, fy] = forward_xy(orientation);
    fx.hypot(fy)
}

/// The signed angle (rad, in (-pi, pi], positive left) from a camera at ground point `from`
/// looking along yaw `yaw` to the ground point `target`: what the target sensor reports.
pub fn angle_to(from: [f64; 2], yaw: f64, target: [f64; 2]) -> f64 {
    wrap_angle((target[1] - from[1]).atan2(target[0] - from[0]) - yaw)
}

/// The world x and y of the forward axis (local +x) of a body with orientation `[x, y, z, w]`.
pub(crate) fn forward_xy(orientation: [f64; 4]) -> [f64; 2] {
    let [x, y, z, w] = orientation;
    [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + z * w)]
}

/// The pose of `child` in the frame of `parent`, both given in one frame as a position and a
/// quaternion `[x, y, z, w]`: `parent^-1 * child` (what `/tf` carries from parent to child).
pub fn pose_in(parent: ([f64; 3], [f64; 4]), child: ([f64; 3], [f64; 4])) -> ([f64; 3], [f64; 4]) {
    let (p, [x, y, z, w]) = parent;
    let inv = [-x, -y, -z, w];
    let d = [child.0[0] - p[0], child.0[1] - p[1], child.0[2] - p[2]];
    (rotate(inv, d), quat_mul(inv, child.1))
}

/// The product `a * b` of two quaternions `[x, y, z, w]`.
fn quat_mul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let ([ax, ay, az, aw], [bx, by, bz, bw]) = (a, b);
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// `v` turned by the unit quaternion `q`: `q v q^-1`.
fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let [x, y, z, _] = quat_mul(quat_mul(q, [v[0], v[1], v[2], 0.0]), [-q[0], -q[1], -q[2], q[3]]);
    [x, y, z]
}

/// Distance (m) from the ground point `p` to the segment from `a` to `b`.
pub fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

/// Length (m) of the polyline through `points`: the sum of the distances between consecutive
/// points, so it depends on how densely a path is sampled.
pub fn path_length(points: impl IntoIterator<Item = [f64; 2]>) -> f64 {
    let mut it = points.into_iter();
    let Some(mut last) = it.next() else { return 0.0 };
    let mut sum = 0.0;
    for p in it {
        sum += (p[0] - last[0]).hypot(p[1] - last[1]);
        last = p;
    }
    sum
}

#[cfg(test)]
mod tests {
    //! Worked by hand.
    use super::*;

    #[test]
    fn segment_distance_and_path_length_by_hand() {
        // (1, 2) is 2 m off the x axis segment [0, 3], and sqrt(5) from (0, 0) - (0, 0)... the
        // projection onto a segment clamps at its ends.
        assert_eq!(segment_distance([1.0, 2.0], [0.0, 0.0], [3.0, 0.0]), 2.0);
        assert_eq!(segment_distance([5.0, 4.0], [0.0, 0.0], [2.0, 0.0]), 5.0);
        assert_eq!(segment_distance([3.0, 4.0], [0.0, 0.0], [0.0, 0.0]), 5.0);
        assert_eq!(path_length([[0.0, 0.0], [3.0, 4.0], [3.0, 0.0]]), 9.0);
        assert_eq!(path_length([[1.0, 1.0]]), 0.0);
        assert_eq!(path_length(std::iter::empty()), 0.0);
    }

    #[test]
    fn a_child_pose_in_its_parent_by_hand() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12);
        // Parent at (1, 2, 0) turned a quarter left about z; a child at (1, 3, 0.5) turned the
        // same is 1 m ahead of it (its x) and 0.5 m up, unturned.
        let parent = ([1.0, 2.0, 0.0], [0.0, 0.0, h, h]);
        let (t, q) = pose_in(parent, ([1.0, 3.0, 0.5], [0.0, 0.0, h, h]));
        assert!(close(&t, &[1.0, 0.0, 0.5]), "{t:?}");
        assert!(close(&q, &[0.0, 0.0, 0.0, 1.0]), "{q:?}");
        // An unturned child at the parent's origin is turned a quarter right in it.
        let (t, q) = pose_in(parent, ([1.0, 2.0, 0.0], [0.0, 0.0, 0.0, 1.0]));
        assert!(
            close(&t, &[0.0; 3]) && close(&q, &[0.0, 0.0, -h, h]),
            "{t:?} {q:?}"
        );
        // A half turn about x: the child 1 m along world y lies along the parent's -y.
        let (t, _) = pose_in(
            ([0.0; 3], [1.0, 0.0, 0.0, 0.0]),
            ([0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]),
        );
        assert!(close(&t, &[0.0, -1.0, 0.0]), "{t:?}");
    }
}
