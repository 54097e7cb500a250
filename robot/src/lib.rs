//! The modular robot shared by the trainer and the ROS nodes.
//!
//! - [`artifact`]: the exported robot (body, brains, tree, provenance) that the node runs;
//! - [`body`]: core, brick and hinge modules, the module tree on its grid, geometry, descriptors;
//! - [`brain`]: the CPG network of the paper's section 3.2;
//! - [`controller`]: the multi-brain decision tree of Fig. 3;
//! - [`physics`]: the robot in rapier3d, with servos, sensors and a guard;
//! - [`scenario`]: targets, start pose and the target sensor;
//! - [`episode`]: the world side of a control step (observe, mark reached, advance), shared by
//!   [`simulate()`] and the simulated-robot node;
//! - [`simulate()`]: the one pure entry point, body + controller + scenario -> [`Trajectory`];
//! - [`fitness`]: rotation (Eq. 5) and follow target (Eq. 6);
//! - [`math`]: angles, turns, tilt, segment distance and path length, one definition each.
//!
//! SI units and radians throughout; the world is z-up, x forward at heading 0, angles
//! counter-clockwise (REP-103).

pub mod artifact;
pub mod body;
pub mod brain;
pub mod controller;
pub mod episode;
mod error;
pub mod fitness;
pub mod math;
pub mod physics;
pub mod scenario;
mod simulate;
pub mod urdf;

pub use error::{Result, RobotError};
pub use simulate::{MAX_DURATION, Sample, Trajectory, simulate};

/// The types most programs need.
pub mod prelude {
    pub use crate::artifact::Artifact;
    pub use crate::body::{Body, Descriptors, ModuleKind, ModuleSpec, MorphologyClass, Slot};
    pub use crate::brain::{Coupling, CpgWeights, Oscillator};
    pub use crate::controller::{Brain, DecisionTree, MultiBrain};
    pub use crate::physics::{PhysicsConfig, Pose2};
    pub use crate::scenario::Scenario;
    pub use crate::{RobotError, Trajectory, simulate};
}
