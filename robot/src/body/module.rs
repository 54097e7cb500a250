//! Module kinds, their slots and the RoboGen / Revolve2 v1 dimensions.
//!
//! All lengths in metres, masses in kilograms, angles in radians. Sizes are full box lengths.
//! Source: Revolve2 1.2.4 `modular_robot/body/v1` (see `shared/reference/revolve2/FACTS.md`).

use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};

/// The three building blocks of a robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModuleKind {
    /// The core: controller board, battery and camera; the root of every body.
    Core,
    /// A passive brick with three slots.
    Brick,
    /// An active hinge: a frame on the parent and a servo carrying the child, joined by a revolute joint.
    Hinge,
}

impl ModuleKind {
    /// The slots this kind offers to children, in canonical order.
    pub fn slots(self) -> &'static [Slot] {
        match self {
            ModuleKind::Core => &[Slot::Front, Slot::Left, Slot::Back, Slot::Right],
            ModuleKind::Brick => &[Slot::Front, Slot::Left, Slot::Right],
            ModuleKind::Hinge => &[Slot::Attachment],
        }
    }

    /// Name as written in body files.
    pub fn name(self) -> &'static str {
        match self {
            ModuleKind::Core => "core",
            ModuleKind::Brick => "brick",
            ModuleKind::Hinge => "hinge",
        }
    }
}

/// Where a child is attached on its parent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Slot {
    /// Along the parent's +x.
    Front,
    /// Along the parent's +y.
    Left,
    /// Along the parent's -x (core only).
    Back,
    /// Along the parent's -y.
    Right,
    /// The single slot at the end of a hinge's servo.
    Attachment,
}

impl Slot {
    /// Yaw of the slot about the parent's +z, in radians (front 0, left pi/2, back pi, right 3pi/2).
    pub fn yaw(self) -> f64 {
        match self {
            Slot::Front | Slot::Attachment => 0.0,
            Slot::Left => FRAC_PI_2,
            Slot::Back => PI,
            Slot::Right => 3.0 * FRAC_PI_2,
        }
    }

    /// Yaw of the slot in quarter turns about the parent's +z (front 0, left 1, back 2, right 3).
    pub fn quarter_turns(self) -> u8 {
        match self {
            Slot::Front | Slot::Attachment => 0,
            Slot::Left => 1,
            Slot::Back => 2,
            Slot::Right => 3,
        }
    }

    /// Name as written in body files.
    pub fn name(self) -> &'static str {
        match self {
            Slot::Front => "front",
            Slot::Left => "left",
            Slot::Back => "back",
            Slot::Right => "right",
            Slot::Attachment => "attachment",
        }
    }
}

/// Core box, full lengths (m).
pub const CORE_SIZE: [f64; 3] = [0.089, 0.089, 0.0603];
/// Core mass (kg).
pub const CORE_MASS: f64 = 0.250;
/// Distance from the core centre to each of its slots (m).
pub const CORE_CHILD_OFFSET: f64 = 0.0445;

/// Brick box, full lengths (m).
pub const BRICK_SIZE: [f64; 3] = [0.06288625, 0.06288625, 0.0603];
/// Brick mass (kg).
pub const BRICK_MASS: f64 = 0.030;
/// Distance from the brick centre to each of its slots (m).
pub const BRICK_CHILD_OFFSET: f64 = 0.031443;

/// Hinge frame box (on the parent's rigid body), full lengths (m).
pub const HINGE_FRAME_SIZE: [f64; 3] = [0.018, 0.053, 0.0165891];
/// Hinge frame mass (kg).
pub const HINGE_FRAME_MASS: f64 = 0.011;
/// First servo box (on the child's rigid body), full lengths (m).
pub const SERVO1_SIZE: [f64; 3] = [0.0583, 0.0512, 0.020];
/// First servo box mass (kg).
pub const SERVO1_MASS: f64 = 0.058;
/// Second servo box (the attachment plate), full lengths (m).
pub const SERVO2_SIZE: [f64; 3] = [0.002, 0.053, 0.053];
/// Second servo box mass (kg).
pub const SERVO2_MASS: f64 = 0.020;
/// Revolve2's `frame_offset` (m): the frame spans half of it before the servo starts.
pub const HINGE_FRAME_OFFSET: f64 = 0.04525;
/// Revolve2's `servo_offset` (m), from `frame_offset / 2` to the servo body origin.
pub const HINGE_SERVO_OFFSET: f64 = 0.0299;
/// Revolve2's `joint_offset` (m), from `frame_offset / 2` to the joint axis.
pub const HINGE_JOINT_OFFSET: f64 = 0.0119;
/// From the servo body origin to the child slot (m): `servo1.x / 2 + servo2.x`.
pub const HINGE_CHILD_OFFSET: f64 = 0.03115;

/// The servo of an active hinge.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Servo {
    /// Joint range: the angle is kept in `[-range, range]` (rad).
    pub range: f64,
    /// Largest torque the servo delivers (N·m).
    pub effort: f64,
    /// Largest speed of the servo's set-point (rad/s).
    pub velocity: f64,
    /// Reflected rotor inertia added to the joint (kg·m²).
    pub armature: f64,
    /// Position gain of the PD servo loop (N·m/rad).
    pub kp: f64,
    /// Velocity gain of the PD servo loop (N·m·s/rad).
    pub kd: f64,
}

impl Servo {
    /// A position command as the servo takes it: clamped to `[-range, range]`, and 0 (neutral)
    /// when it is not a finite number.
    pub fn clamp_command(&self, command: f64) -> f64 {
        if command.is_finite() {
            command.clamp(-self.range, self.range)
        } else {
            0.0
        }
    }
}

impl Default for Servo {
    /// The RoboGen servo as modelled by Revolve2 v1.
    fn default() -> Self {
        Servo {
            range: std::f64::consts::FRAC_PI_3, // Revolve2 writes 1.047197551

            effort: 0.948013269,
            velocity: 6.338968228,
            armature: 0.002,
            kp: 5.0,
            kd: 0.05,
        }
    }
}
