//! The robot's body: modules, the module tree on its grid, geometry and descriptors.

mod descriptors;
mod geometry;
mod module;
mod spec;
pub mod standard;
mod tree;

pub use descriptors::{Descriptors, MorphologyClass};
pub use geometry::{BoxGeom, HingeGeom, Mat3i, ModuleGeometry};
pub use module::*;
pub use spec::ModuleSpec;
pub use tree::{Body, CORE_ORIENTATION, Module, child_frame};
