//! What `sim_robot` shows ROS 2's visualisers (RViz, Foxglove): the robot's URDF on
//! `robot_description`, its frames on `/tf` and `/tf_static`, the scenario's targets as
//! markers on `target_markers` (latched, like the URDF and `/tf_static`: a viewer that comes
//! later still gets them).
//!
//! Frames (REP 105): `world` (the scenario's frame: targets and `pose`) -> `odom` (static,
//! the identity: a simulated robot's odometry is perfect and starts in `world`) -> `core` (the
//! core's pose, every control step) -> `hinge_H` (each servo link in its parent link, from the
//! physics' link poses; so `/tf` needs no `robot_state_publisher`, and a bag shows the robot
//! moving in 3D by itself). Link frames are the URDF's ([`robot::urdf`]).

use msgs::{
    ColorRgba, Header, Marker, MarkerArray, Point, Pose, Quaternion, StringMsg, TfMessage, Time, Transform,
    TransformStamped, Vector3,
};
use robot::body::{Body, ModuleGeometry};
use robot::physics::RobotWorld;
use robot::scenario::Scenario;
use robot::urdf::link_name;

/// The robot's frames: each link's name and its parent link.
pub struct Frames {
    names: Vec<String>,
    /// `parents[h]`: the link that hinge `h`'s servo link (link `h + 1`) hangs from.
    parents: Vec<usize>,
}

fn transform(parent: &str, child: String, stamp: Time, (p, q): ([f64; 3], [f64; 4])) -> TransformStamped {
    TransformStamped {
        header: Header {
            stamp,
            frame_id: parent.into(),
        },
        child_frame_id: child,
        transform: Transform {
            translation: Vector3 {
                x: p[0],
                y: p[1],
                z: p[2],
            },
            rotation: Quaternion {
                x: q[0],
                y: q[1],
                z: q[2],
                w: q[3],
            },
        },
    }
}

impl Frames {
    /// The frames of `body`.
    pub fn new(body: &Body) -> Self {
        let g = ModuleGeometry::of(body);
        Frames {
            names: (0..g.links.len()).map(link_name).collect(),
            parents: g.hinges.iter().map(|h| h.parent_link).collect(),
        }
    }

    /// `/tf` at `stamp`: `odom` -> `core`, and every servo link in its parent link.
    pub fn transforms(&self, world: &RobotWorld, stamp: Time) -> TfMessage {
        let links = world.link_poses();
        let mut transforms = vec![transform("odom", self.names[0].clone(), stamp, links[0])];
        for (h, &parent) in self.parents.iter().enumerate() {
            let pose = robot::math::pose_in(links[parent], links[h + 1]);
            transforms.push(transform(
                &self.names[parent],
                self.names[h + 1].clone(),
                stamp,
                pose,
            ));
        }
        TfMessage { transforms }
    }

    /// `/tf_static`: `world` -> `odom`, the identity.
    pub fn static_transforms() -> TfMessage {
        TfMessage {
            transforms: vec![transform(
                "world",
                "odom".into(),
                Time::default(),
                ([0.0; 3], [0.0, 0.0, 0.0, 1.0]),
            )],
        }
    }
}

/// `robot_description`: the URDF of `body`, as robot `name`.
pub fn description(body: &Body, name: &str) -> StringMsg {
    StringMsg {
        data: robot::urdf::urdf(body, name),
    }
}

/// The targets of `scenario` on the ground of `world`, once `current` of them are reached:
/// one cylinder each (0.2 m across), green when reached, orange while it is the one to reach,
/// grey after it; `ns` `targets`, `id` the target's index.
pub fn markers(scenario: &Scenario, current: usize, stamp: Time) -> MarkerArray {
    let color = |i: usize| match i.cmp(&current) {
        std::cmp::Ordering::Less => [0.1, 0.7, 0.2],
        std::cmp::Ordering::Equal => [1.0, 0.5, 0.0],
        std::cmp::Ordering::Greater => [0.6, 0.6, 0.6],
    };
    let markers = scenario
        .targets
        .iter()
        .enumerate()
        .map(|(i, &[x, y])| {
            let [r, g, b] = color(i);
            Marker {
                header: Header {
                    stamp,
                    frame_id: "world".into(),
                },
                ns: "targets".into(),
                id: i as i32,
                kind: Marker::CYLINDER,
                action: Marker::ADD,
                pose: Pose {
                    position: Point { x, y, z: 0.025 },
                    orientation: Quaternion::default(),
                },
                scale: Vector3 {
                    x: 0.2,
                    y: 0.2,
                    z: 0.05,
                },
                color: ColorRgba { r, g, b, a: 0.9 },
                ..Default::default()
            }
        })
        .collect();
    MarkerArray { markers }
}

#[cfg(test)]
mod tests {
    use super::*;
    use robot::physics::{PhysicsConfig, RobotWorld};
    use robot::scenario::Scenario;

    fn gecko() -> Body {
        robot::body::standard::gecko()
    }

    fn quat([x, y, z, w]: [f64; 4]) -> [[f64; 3]; 3] {
        [
            [
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y - z * w),
                2.0 * (x * z + y * w),
            ],
            [
                2.0 * (x * y + z * w),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z - x * w),
            ],
            [
                2.0 * (x * z - y * w),
                2.0 * (y * z + x * w),
                1.0 - 2.0 * (x * x + y * y),
            ],
        ]
    }

    fn parts(t: &TransformStamped) -> ([f64; 3], [f64; 4]) {
        let (v, q) = (t.transform.translation, t.transform.rotation);
        ([v.x, v.y, v.z], [q.x, q.y, q.z, q.w])
    }

    #[test]
    fn at_the_start_each_link_sits_where_the_urdf_joint_puts_it() {
        let body = gecko();
        let g = ModuleGeometry::of(&body);
        let world = RobotWorld::new(&body, Scenario::one_target().start, &PhysicsConfig::default());
        let tf = Frames::new(&body).transforms(&world, Time::default());
        assert_eq!(tf.transforms.len(), body.hinge_count() + 1);
        assert_eq!(
            (
                tf.transforms[0].header.frame_id.as_str(),
                tf.transforms[0].child_frame_id.as_str()
            ),
            ("odom", "core")
        );
        for (h, hinge) in g.hinges.iter().enumerate() {
            let t = &tf.transforms[h + 1];
            assert_eq!(t.child_frame_id, robot::urdf::joint_name(h));
            assert_eq!(t.header.frame_id, link_name(hinge.parent_link));
            // The URDF's joint origin: the child's frame in the parent's, at the zero pose.
            let (po, pr) = &g.links[hinge.parent_link];
            let (co, cr) = &g.links[h + 1];
            let (p, q) = parts(t);
            let r = quat(q);
            for i in 0..3 {
                let want: f64 = (0..3).map(|k| f64::from(pr[k][i]) * (co[k] - po[k])).sum();
                assert!((p[i] - want).abs() < 1e-5, "hinge {h}: {p:?}");
                for j in 0..3 {
                    let want: f64 = (0..3).map(|k| f64::from(pr[k][i] * cr[k][j])).sum();
                    assert!((r[i][j] - want).abs() < 1e-5, "hinge {h}: {r:?}");
                }
            }
        }
    }

    #[test]
    fn a_turned_hinge_turns_its_link_by_the_joint_angle() {
        let body = gecko();
        let mut world = RobotWorld::new(&body, Scenario::one_target().start, &PhysicsConfig::default());
        let frames = Frames::new(&body);
        let before = frames.transforms(&world, Time::default());
        world.command(&vec![0.5; body.hinge_count()]);
        for _ in 0..30 {
            world.step();
        }
        let after = frames.transforms(&world, Time::default());
        for h in 0..body.hinge_count() {
            let (_, q0) = parts(&before.transforms[h + 1]);
            let (_, q1) = parts(&after.transforms[h + 1]);
            // The turn from the zero pose, q0^-1 q1, has the joint's angle.
            let w = q0[3] * q1[3] + q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2];
            let turn = 2.0 * w.abs().min(1.0).acos();
            let angle = world.joint_angles()[h];
            assert!(angle.abs() > 0.2, "hinge {h} moved: {angle}");
            assert!((turn - angle.abs()).abs() < 1e-3, "hinge {h}: {turn} vs {angle}");
        }
    }

    #[test]
    fn markers_colour_targets_by_progress() {
        let scenario = Scenario::two_targets();
        let m = markers(&scenario, 1, Time::default());
        assert_eq!(m.markers.len(), 2);
        let [a, b] = [&m.markers[0], &m.markers[1]];
        assert_eq!((a.id, b.id, a.ns.as_str()), (0, 1, "targets"));
        assert_eq!((a.pose.position.x, a.pose.position.y), (0.0, 3.0));
        assert_eq!((b.pose.position.x, b.pose.position.y), (3.0, 0.0));
        assert!(a.color.g > a.color.r, "reached: green");
        assert!(b.color.r > b.color.g, "current: orange");
        assert_eq!(Frames::static_transforms().transforms[0].child_frame_id, "odom");
    }
}
