//! Module geometry in the core frame at the zero pose (all hinge angles 0).
//!
//! Every rotation in a body is a multiple of a quarter turn, so orientations are integer
//! matrices and positions are exact sums of the module offsets: no trigonometry, no drift.

use super::module::*;
use super::rotation::{Mat3i, mat_mul, rot_z};
use super::tree::Body;

fn apply(m: &Mat3i, v: [f64; 3]) -> [f64; 3] {
    let mut out = [0.0; 3];
    for (r, o) in out.iter_mut().enumerate() {
        *o = (0..3).map(|c| m[r][c] as f64 * v[c]).sum();
    }
    out
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn along(m: &Mat3i, p: [f64; 3], dist: f64) -> [f64; 3] {
    add(p, apply(m, [dist, 0.0, 0.0]))
}

fn half(s: [f64; 3]) -> [f64; 3] {
    [s[0] / 2.0, s[1] / 2.0, s[2] / 2.0]
}

/// A collision and mass box in the core frame.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxGeom {
    /// Index of the module the box belongs to.
    pub module: usize,
    /// Index of the rigid link that carries it (0 = core link, `h + 1` = servo of hinge `h`).
    pub link: usize,
    /// Centre in the core frame (m).
    pub center: [f64; 3],
    /// Orientation in the core frame.
    pub orientation: Mat3i,
    /// Half lengths along the box's own axes (m).
    pub half_size: [f64; 3],
    /// Mass (kg).
    pub mass: f64,
}

impl BoxGeom {
    /// Half extents along the core frame's axes (the box's axis-aligned bounding box).
    pub fn aabb_half_extents(&self) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (r, o) in out.iter_mut().enumerate() {
            *o = (0..3)
                .map(|c| (self.orientation[r][c] as f64).abs() * self.half_size[c])
                .sum();
        }
        out
    }
}

/// A hinge joint in the core frame.
#[derive(Debug, Clone, PartialEq)]
pub struct HingeGeom {
    /// Module index of the hinge.
    pub module: usize,
    /// Link on the frame side (the parent's rigid group).
    pub parent_link: usize,
    /// Point on the joint axis (m).
    pub anchor: [f64; 3],
    /// Unit joint axis; a positive angle turns the servo about it by the right-hand rule.
    pub axis: [f64; 3],
    /// The hinge's slot frame (x along the attachment axis, y the joint axis).
    pub orientation: Mat3i,
}

/// Boxes, joints and link frames of a whole body at the zero pose, in the core frame.
#[derive(Debug, Clone, PartialEq)]
pub struct ModuleGeometry {
    /// Every box, module by module.
    pub boxes: Vec<BoxGeom>,
    /// One entry per hinge, in hinge (CPG) order.
    pub hinges: Vec<HingeGeom>,
    /// Origin and orientation of every rigid link: link 0 is the core (centre, identity), link
    /// `h + 1` sits on hinge `h`'s joint anchor with the hinge's slot-frame orientation.
    pub links: Vec<([f64; 3], Mat3i)>,
}

impl ModuleGeometry {
    /// Computes the geometry of `body`.
    pub fn of(body: &Body) -> Self {
        let mut g = ModuleGeometry {
            boxes: Vec::new(),
            hinges: Vec::new(),
            links: vec![([0.0; 3], rot_z(0))],
        };
        // Links are numbered by hinge index, so allocate them first.
        g.links.resize(body.hinge_count() + 1, ([0.0; 3], rot_z(0)));
        let mut hinges: Vec<Option<HingeGeom>> = vec![None; body.hinge_count()];
        g.visit(body, 0, [0.0; 3], 0, &mut hinges);
        g.hinges = hinges
            .into_iter()
            .map(|h| h.expect("every hinge visited"))
            .collect();
        g
    }

    /// Lowest z of any box at the zero pose (m), relative to the core centre.
    pub fn min_z(&self) -> f64 {
        self.boxes
            .iter()
            .map(|b| b.center[2] - b.aabb_half_extents()[2])
            .fold(f64::INFINITY, f64::min)
    }

    /// Lowest z of any box at the zero pose (m), relative to the core centre, once the robot is
    /// rolled by `roll` about its forward axis (x) and then pitched by `pitch` about y.
    pub fn min_z_tilted(&self, roll: f64, pitch: f64) -> f64 {
        // The z row of R_y(pitch) R_x(roll).
        let row = [-pitch.sin(), pitch.cos() * roll.sin(), pitch.cos() * roll.cos()];
        let dot = |v: [f64; 3]| row[0] * v[0] + row[1] * v[1] + row[2] * v[2];
        self.boxes
            .iter()
            .map(|b| {
                let h = b.aabb_half_extents();
                dot(b.center) - (row[0].abs() * h[0] + row[1].abs() * h[1] + row[2].abs() * h[2])
            })
            .fold(f64::INFINITY, f64::min)
    }

    fn visit(
        &mut self,
        body: &Body,
        i: usize,
        slot_point: [f64; 3],
        link: usize,
        hinges: &mut [Option<HingeGeom>],
    ) {
        let m = &body.modules()[i];
        let r = m.orientation;
        let mut child_link = link;
        // Where each child slot's frame starts, given the child's slot.
        let child_point: Box<dyn Fn(Slot) -> [f64; 3]>;
        match m.kind {
            ModuleKind::Core => {
                self.boxes.push(BoxGeom {
                    module: i,
                    link,
                    center: slot_point,
                    orientation: r,
                    half_size: half(CORE_SIZE),
                    mass: CORE_MASS,
                });
                child_point = Box::new(move |s| {
                    along(
                        &mat_mul(&r, &rot_z(s.quarter_turns())),
                        slot_point,
                        CORE_CHILD_OFFSET,
                    )
                });
            }
            ModuleKind::Brick => {
                let c = along(&r, slot_point, BRICK_SIZE[0] / 2.0);
                self.boxes.push(BoxGeom {
                    module: i,
                    link,
                    center: c,
                    orientation: r,
                    half_size: half(BRICK_SIZE),
                    mass: BRICK_MASS,
                });
                child_point =
                    Box::new(move |s| along(&mat_mul(&r, &rot_z(s.quarter_turns())), c, BRICK_CHILD_OFFSET));
            }
            ModuleKind::Hinge => {
                let servo_origin;
                (child_link, servo_origin) = self.hinge(i, m, slot_point, link, hinges);
                child_point = Box::new(move |_| along(&r, servo_origin, HINGE_CHILD_OFFSET));
            }
        }
        for &(slot, c) in &m.children {
            let p = child_point(slot);
            self.visit(body, c, p, child_link, hinges);
        }
    }

    /// A hinge module's boxes (its frame on `link`, its two servo boxes on its own link) and
    /// joint; its link and the servo's origin, where its child attaches.
    fn hinge(
        &mut self,
        i: usize,
        m: &crate::body::Module,
        slot_point: [f64; 3],
        link: usize,
        hinges: &mut [Option<HingeGeom>],
    ) -> (usize, [f64; 3]) {
        let r = m.orientation;
        let h = m.hinge_index.expect("hinges are numbered");
        let child_link = h + 1;
        self.boxes.push(BoxGeom {
            module: i,
            link,
            center: along(&r, slot_point, HINGE_FRAME_SIZE[0] / 2.0),
            orientation: r,
            half_size: half(HINGE_FRAME_SIZE),
            mass: HINGE_FRAME_MASS,
        });
        let servo_origin = along(&r, slot_point, HINGE_FRAME_OFFSET / 2.0 + HINGE_SERVO_OFFSET);
        self.boxes.push(BoxGeom {
            module: i,
            link: child_link,
            center: servo_origin,
            orientation: r,
            half_size: half(SERVO1_SIZE),
            mass: SERVO1_MASS,
        });
        self.boxes.push(BoxGeom {
            module: i,
            link: child_link,
            center: along(&r, servo_origin, (SERVO1_SIZE[0] + SERVO2_SIZE[0]) / 2.0),
            orientation: r,
            half_size: half(SERVO2_SIZE),
            mass: SERVO2_MASS,
        });
        let anchor = along(&r, slot_point, HINGE_FRAME_OFFSET / 2.0 + HINGE_JOINT_OFFSET);
        hinges[h] = Some(HingeGeom {
            module: i,
            parent_link: link,
            anchor,
            axis: apply(&r, [0.0, 1.0, 0.0]),
            orientation: r,
        });
        self.links[child_link] = (anchor, r);
        (child_link, servo_origin)
    }
}
