//! The robot's body: modules, the module tree on its grid, geometry and descriptors.

mod descriptors;
mod geometry;
mod module;
mod rotation;
mod spec;
pub mod standard;
mod tree;

pub use descriptors::{Descriptors, MorphologyClass};
pub use geometry::{BoxGeom, HingeGeom, ModuleGeometry};
pub use module::*;
pub use rotation::Mat3i;
pub use spec::ModuleSpec;
pub use tree::{Body, CORE_ORIENTATION, Module, child_frame};
