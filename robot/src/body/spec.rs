//! The body file format: a nested tree of modules in YAML, under a top-level `core:` key
//! (optionally beside a `servo:` block overriding the RoboGen servo figures).
//!
//! ```yaml
//! core:
//!   left:
//!     type: hinge
//!     rotation: 1        # quarter turns about the attachment axis, 0..=3
//!     attachment:
//!       type: brick
//!       front: { type: hinge }
//! ```
//!
//! Slot names: the core has `front`, `left`, `back`, `right`; a brick `front`, `left`, `right`;
//! a hinge only `attachment`. Unknown keys are errors with the line and column; a slot that the
//! module kind does not have is an error naming the module path.

use super::module::ModuleKind;
use serde::{Deserialize, Serialize};

/// One module and its children, as written in a body file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModuleSpec {
    /// `core`, `brick` or `hinge`.
    #[serde(rename = "type")]
    pub kind: ModuleKind,
    /// Quarter turns about the attachment axis (0..=3). Meaningless on the core.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub rotation: i64,
    /// Child at the front slot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub front: Option<Box<ModuleSpec>>,
    /// Child at the left slot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub left: Option<Box<ModuleSpec>>,
    /// Child at the back slot (core only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub back: Option<Box<ModuleSpec>>,
    /// Child at the right slot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub right: Option<Box<ModuleSpec>>,
    /// Child at the end of a hinge.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attachment: Option<Box<ModuleSpec>>,
}

fn is_zero(v: &i64) -> bool {
    *v == 0
}

impl ModuleSpec {
    /// A module of `kind` with no children and no rotation.
    pub fn new(kind: ModuleKind) -> Self {
        ModuleSpec {
            kind,
            rotation: 0,
            front: None,
            left: None,
            back: None,
            right: None,
            attachment: None,
        }
    }
}
