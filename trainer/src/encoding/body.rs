//! The body CPPN (paper section 3.3): grows a body breadth-first from the core.
//!
//! Revolve2 v1's `develop` (FACTS.md section 5), which the paper's Revolve used: inputs
//! `[1, x, y, z, chain length]` for a free grid cell (core frame, integers; chain length is the
//! number of modules from the core, so the core's children have 1); outputs
//! `[empty, brick, hinge, rotation 0, rotation 1]`. The module type is the largest of the first
//! three outputs, the rotation (quarter turns about the attachment axis) the larger of the last
//! two; ties go to the first. Revolve2 takes the smallest instead: that is the same search
//! space under a sign flip of the output weights, and "largest wins" is what a reader expects.
//!
//! Growth: a first-in first-out queue of free slots, starting with the core's (front, left,
//! back, right); a brick queues front, left, right; a hinge its attachment. A slot whose cell
//! already holds a module is skipped without querying; a cell answered "empty" stays free for
//! a later query from another slot (Revolve2 marks it taken; nothing in the paper asks for
//! that). Growth stops when the body has `max_modules` modules, core included.

use crate::error::{Result, TrainerError};
use evo::neat::Cppn;
use evo::neat::Genome;
use robot::body::{Body, CORE_ORIENTATION, Mat3i, ModuleKind, ModuleSpec, child_frame};
use robot::prelude::Slot;
use serde::{Deserialize, Serialize};
use std::collections::{HashSet, VecDeque};

/// Inputs of the body CPPN: bias, x, y, z, chain length.
pub const BODY_INPUTS: usize = 5;
/// Outputs of the body CPPN: empty, brick, hinge, rotation 0, rotation 1.
pub const BODY_OUTPUTS: usize = 5;

/// Parameters of body development.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BodyEncoding {
    /// Most modules in a body, core included (Revolve2 v1: 10).
    pub max_modules: usize,
}

impl Default for BodyEncoding {
    fn default() -> Self {
        BodyEncoding { max_modules: 10 }
    }
}

impl BodyEncoding {
    /// Checks the parameters; the error names the field.
    pub fn validate(&self) -> Result<()> {
        // The physics costs grow with the square of the hinges: far past any useful robot.
        if !(1..=1000).contains(&self.max_modules) {
            return Err(TrainerError::InvalidParams {
                name: "body.max_modules".into(),
                problem: format!("must be 1 (the core) to 1000, found {}", self.max_modules),
            });
        }
        Ok(())
    }

    /// Grows the body that `genome` encodes.
    ///
    /// # Panics
    /// When the genome is not a body genome ([`BODY_INPUTS`] inputs, [`BODY_OUTPUTS`] outputs).
    pub fn develop(&self, genome: &Genome) -> Body {
        assert!(
            genome.inputs() == BODY_INPUTS && genome.outputs() == BODY_OUTPUTS,
            "not a body genome"
        );
        let mut cppn = Cppn::new(genome);
        // The grown tree: kind, rotation, children as (slot, node).
        struct Node {
            kind: ModuleKind,
            rotation: u8,
            children: Vec<(Slot, usize)>,
        }
        let mut nodes = vec![Node {
            kind: ModuleKind::Core,
            rotation: 0,
            children: Vec::new(),
        }];
        let mut taken: HashSet<[i32; 3]> = HashSet::from([[0, 0, 0]]);
        // Free slots: (parent node, slot, parent cell, parent orientation, parent chain length).
        let mut queue: VecDeque<(usize, Slot, [i32; 3], Mat3i, usize)> = ModuleKind::Core
            .slots()
            .iter()
            .map(|&s| (0, s, [0, 0, 0], CORE_ORIENTATION, 0))
            .collect();
        while nodes.len() < self.max_modules {
            let Some((parent, slot, cell, orientation, chain)) = queue.pop_front() else {
                break;
            };
            let (target, _) = child_frame(cell, &orientation, slot, 0);
            if taken.contains(&target) {
                continue;
            }
            let [x, y, z] = target.map(f64::from);
            let out = cppn.eval(&[1.0, x, y, z, (chain + 1) as f64]);
            let kind = match argmax(&out[0..3]) {
                0 => continue,
                1 => ModuleKind::Brick,
                _ => ModuleKind::Hinge,
            };
            let rotation = argmax(&out[3..5]) as u8;
            let (target, child_orientation) = child_frame(cell, &orientation, slot, rotation);
            taken.insert(target);
            let index = nodes.len();
            nodes.push(Node {
                kind,
                rotation,
                children: Vec::new(),
            });
            nodes[parent].children.push((slot, index));
            for &s in kind.slots() {
                queue.push_back((index, s, target, child_orientation, chain + 1));
            }
        }
        fn spec(nodes: &[Node], i: usize) -> ModuleSpec {
            let mut s = ModuleSpec::new(nodes[i].kind);
            s.rotation = nodes[i].rotation.into();
            for &(slot, c) in &nodes[i].children {
                s.set_child(slot, spec(nodes, c));
            }
            s
        }
        Body::from_spec(&spec(&nodes, 0)).expect("a grown body takes every cell once")
    }
}

/// Index of the largest value; the first on a tie.
fn argmax(v: &[f64]) -> usize {
    let mut best = 0;
    for (i, &x) in v.iter().enumerate() {
        if x > v[best] {
            best = i;
        }
    }
    best
}
