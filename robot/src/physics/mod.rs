//! The robot in rapier3d: a multibody built from a body, servo-driven hinges, flat ground,
//! sensors and the guard that turns a blown-up simulation into an explicit invalid result.

mod world;

pub use world::{
    CHECKPOINT_STEPS, Colliders, Invalid, MAX_CAMERA_TILT, PhysicsConfig, Pose2, REVISIONS, Refine,
    RobotWorld, WorldState,
};
