//! A body as URDF, for RViz, Foxglove and `robot_state_publisher`, written from the same
//! geometry the physics builds ([`ModuleGeometry`]), so nothing about the robot is said twice.
//!
//! Links: `core` (the core and everything rigidly attached to it) and `hinge_H` for hinge H
//! (its servo and what hangs from it without another hinge), each with the collision and
//! visual boxes of its modules and an inertial element summed from the boxes (mass, centre of
//! mass, inertia tensor by the parallel-axis rule). Joints: `hinge_H`, revolute about the
//! slot frame's y axis, limits from the servo (range, effort, velocity); the joint names are
//! those of `sensor_msgs/JointState` on `joint_states` ([`joint_name`]). Frames: a link's
//! frame is its rigid link's frame in the physics (the core's centre; a servo's joint anchor
//! in the hinge's slot frame), at the zero pose.

use crate::body::Body;
use crate::body::{BoxGeom, Mat3i, ModuleGeometry};
use std::fmt::Write;

/// The name of hinge `h`'s joint: in the URDF and in `joint_states`.
pub fn joint_name(h: usize) -> String {
    format!("hinge_{h}")
}

/// The name of rigid link `link` (0: the core, `h + 1`: hinge `h`'s servo): the URDF's link
/// and, in `/tf`, its frame.
pub fn link_name(link: usize) -> String {
    if link == 0 {
        "core".into()
    } else {
        joint_name(link - 1)
    }
}

type M3 = [[f64; 3]; 3];

fn m(r: &Mat3i) -> M3 {
    r.map(|row| row.map(f64::from))
}

fn t(a: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

fn mul(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn apply(a: &M3, v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|k| a[i][k] * v[k]).sum())
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Roll, pitch, yaw (URDF's fixed-axis x-y-z) of a rotation matrix.
fn rpy(r: &M3) -> [f64; 3] {
    let pitch = (-r[2][0]).clamp(-1.0, 1.0).asin();
    if r[2][0].abs() < 1.0 - 1e-12 {
        [r[2][1].atan2(r[2][2]), pitch, r[1][0].atan2(r[0][0])]
    } else {
        // Gimbal lock: yaw 0, the whole turn about x.
        [(-r[1][2]).atan2(r[1][1]), pitch, 0.0]
    }
}

/// `x y z` with values that read back exactly.
fn v(a: [f64; 3]) -> String {
    // Zeros without a sign, so that the text does not depend on rounding noise.
    let z = |x: f64| if x == 0.0 { 0.0 } else { x };
    format!("{} {} {}", z(a[0]), z(a[1]), z(a[2]))
}

/// The boxes' mass, centre of mass and inertia about it, in the frame of the link at `origin`
/// whose world-to-link rotation is `back`.
fn inertial(boxes: &[&BoxGeom], back: &[[f64; 3]; 3], origin: [f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]) {
    let mass: f64 = boxes.iter().map(|b| b.mass).sum();
    let centre = |b: &BoxGeom| apply(back, sub(b.center, origin));
    let com = if mass > 0.0 {
        let mut c = [0.0; 3];
        for b in boxes {
            let p = centre(b);
            (0..3).for_each(|i| c[i] += b.mass * p[i] / mass);
        }
        c
    } else {
        [0.0; 3]
    };
    let mut inertia = [[0.0; 3]; 3];
    for b in boxes {
        let [x, y, z] = b.half_size.map(|h| 2.0 * h);
        let own = [
            [b.mass * (y * y + z * z) / 12.0, 0.0, 0.0],
            [0.0, b.mass * (x * x + z * z) / 12.0, 0.0],
            [0.0, 0.0, b.mass * (x * x + y * y) / 12.0],
        ];
        let r = mul(back, &m(&b.orientation));
        let turned = mul(&mul(&r, &own), &t(&r));
        let d = sub(centre(b), com);
        let d2 = d.iter().map(|x| x * x).sum::<f64>();
        for i in 0..3 {
            for j in 0..3 {
                let delta = if i == j { 1.0 } else { 0.0 };
                inertia[i][j] += turned[i][j] + b.mass * (d2 * delta - d[i] * d[j]);
            }
        }
    }
    (mass, com, inertia)
}

/// The URDF of `body`, as a robot named `name`.
pub fn urdf(body: &Body, name: &str) -> String {
    let g = ModuleGeometry::of(body);
    let servo = body.servo();
    let mut s = String::new();
    let _ = writeln!(s, r#"<?xml version="1.0"?>"#);
    let _ = writeln!(s, r#"<robot name="{}">"#, escape(name));
    for (link, (origin, orientation)) in g.links.iter().enumerate() {
        let frame = m(orientation);
        let back = t(&frame);
        let boxes: Vec<_> = g.boxes.iter().filter(|b| b.link == link).collect();
        let _ = writeln!(s, r#"  <link name="{}">"#, link_name(link));
        let centre = |b: &BoxGeom| apply(&back, sub(b.center, *origin));
        let (mass, com, inertia) = inertial(&boxes, &back, *origin);
        let _ = writeln!(s, "    <inertial>");
        let _ = writeln!(s, r#"      <origin xyz="{}" rpy="0 0 0"/>"#, v(com));
        let _ = writeln!(s, r#"      <mass value="{mass}"/>"#);
        let _ = writeln!(
            s,
            r#"      <inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/>"#,
            inertia[0][0], inertia[0][1], inertia[0][2], inertia[1][1], inertia[1][2], inertia[2][2]
        );
        let _ = writeln!(s, "    </inertial>");
        for b in &boxes {
            let pose = format!(
                r#"<origin xyz="{}" rpy="{}"/>"#,
                v(centre(b)),
                v(rpy(&mul(&back, &m(&b.orientation))))
            );
            let size = v(b.half_size.map(|h| 2.0 * h));
            for tag in ["visual", "collision"] {
                let _ = writeln!(
                    s,
                    "    <{tag}>\n      {pose}\n      <geometry><box size=\"{size}\"/></geometry>\n    </{tag}>"
                );
            }
        }
        let _ = writeln!(s, "  </link>");
    }
    for (h, hinge) in g.hinges.iter().enumerate() {
        let (parent_origin, parent_frame) = &g.links[hinge.parent_link];
        let (child_origin, child_frame) = &g.links[h + 1];
        let back = t(&m(parent_frame));
        let _ = writeln!(s, r#"  <joint name="{}" type="revolute">"#, joint_name(h));
        let _ = writeln!(s, r#"    <parent link="{}"/>"#, link_name(hinge.parent_link));
        let _ = writeln!(s, r#"    <child link="{}"/>"#, link_name(h + 1));
        let _ = writeln!(
            s,
            r#"    <origin xyz="{}" rpy="{}"/>"#,
            v(apply(&back, sub(*child_origin, *parent_origin))),
            v(rpy(&mul(&back, &m(child_frame))))
        );
        // The joint axis in the child (servo) frame: the slot frame's y axis.
        let axis = apply(&t(&m(child_frame)), hinge.axis);
        let _ = writeln!(s, r#"    <axis xyz="{}"/>"#, v(axis.map(|a| a.round())));
        let _ = writeln!(
            s,
            r#"    <limit lower="{}" upper="{}" effort="{}" velocity="{}"/>"#,
            -servo.range, servo.range, servo.effort, servo.velocity
        );
        let _ = writeln!(s, "  </joint>");
    }
    let _ = writeln!(s, "</robot>");
    s
}

/// ros2_control's parameter file (`controller_manager --params-file`) for a
/// `forward_position_controller` (`forward_command_controller/ForwardCommandController`,
/// position interface) of `body`'s hinges: its `joints` are the URDF's joint names in hinge
/// order, the order of `controller_node`'s `joint_commands`, so the node can drive
/// `/forward_position_controller/commands` directly.
pub fn ros2_control_parameters(body: &Body) -> String {
    let joints: Vec<String> = (0..body.hinge_count()).map(joint_name).collect();
    format!(
        "# ros2_control for a multibrain robot: remap the controller node's joint_commands to\n\
         # /forward_position_controller/commands; the joint order is the node's command order.\n\
         controller_manager:\n  ros__parameters:\n    update_rate: 60\n    \
         forward_position_controller:\n      type: forward_command_controller/ForwardCommandController\n    \
         joint_state_broadcaster:\n      type: joint_state_broadcaster/JointStateBroadcaster\n\
         forward_position_controller:\n  ros__parameters:\n    joints: [{}]\n    interface_name: position\n",
        joints.join(", ")
    )
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_of_quarter_turns_rebuilds_the_matrix() {
        // R = Rz(yaw) Ry(pitch) Rx(roll), URDF's convention.
        let from = |[r, p, y]: [f64; 3]| -> M3 {
            let (sr, cr, sp, cp, sy, cy) = (r.sin(), r.cos(), p.sin(), p.cos(), y.sin(), y.cos());
            [
                [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                [-sp, cp * sr, cp * cr],
            ]
        };
        let q = std::f64::consts::FRAC_PI_2;
        for a in [-2.0, -1.0, 0.0, 1.0, 2.0] {
            for b in [-1.0, 0.0, 1.0] {
                for c in [-1.0, 0.0, 1.0, 2.0] {
                    let r = from([a * q, b * q, c * q]);
                    let back = from(rpy(&r));
                    for i in 0..3 {
                        for j in 0..3 {
                            assert!(
                                (r[i][j] - back[i][j]).abs() < 1e-9,
                                "{a} {b} {c}: {r:?} vs {back:?}"
                            );
                        }
                    }
                }
            }
        }
    }
}
