//! Standard bodies: the Revolve2 v1 robots shipped in `params/bodies/`, and snakes of any length.

use super::module::ModuleKind;
use super::spec::ModuleSpec;
use super::tree::Body;

/// The Revolve2 v1 gecko (6 hinges, 6 bricks).
pub fn gecko() -> Body {
    Body::from_yaml(include_str!("../../../params/bodies/gecko.yaml")).expect("the shipped gecko is valid")
}

/// A chain of `hinges` hinges off the core's front, each followed by a brick, the hinge axes
/// alternating between vertical and horizontal (Revolve2's snake pattern).
pub fn snake(hinges: usize) -> Body {
    let mut spec: Option<Box<ModuleSpec>> = None;
    for i in (0..hinges).rev() {
        let mut brick = ModuleSpec::new(ModuleKind::Brick);
        brick.front = spec;
        brick.rotation = if i % 2 == 1 { 3 } else { 0 };
        let mut hinge = ModuleSpec::new(ModuleKind::Hinge);
        hinge.rotation = (i % 2) as i64;
        hinge.attachment = Some(Box::new(brick));
        spec = Some(Box::new(hinge));
    }
    let mut core = ModuleSpec::new(ModuleKind::Core);
    core.front = spec;
    Body::from_spec(&core).expect("a straight chain never overlaps")
}
