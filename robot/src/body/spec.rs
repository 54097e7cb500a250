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

use super::module::{ModuleKind, Slot};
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

    /// The child at `slot`, if any.
    pub fn child(&self, slot: Slot) -> Option<&ModuleSpec> {
        match slot {
            Slot::Front => self.front.as_deref(),
            Slot::Left => self.left.as_deref(),
            Slot::Back => self.back.as_deref(),
            Slot::Right => self.right.as_deref(),
            Slot::Attachment => self.attachment.as_deref(),
        }
    }

    /// Puts `child` at `slot`, replacing what was there.
    pub fn set_child(&mut self, slot: Slot, child: ModuleSpec) {
        let b = Some(Box::new(child));
        match slot {
            Slot::Front => self.front = b,
            Slot::Left => self.left = b,
            Slot::Back => self.back = b,
            Slot::Right => self.right = b,
            Slot::Attachment => self.attachment = b,
        }
    }
}
