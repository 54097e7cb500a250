//! The module tree: every module with its parent, slot, rotation, grid cell and orientation.

use super::module::{ModuleKind, Servo, Slot};
use super::rotation::{Mat3i, mat_mul, rot_x, rot_z};
use super::spec::ModuleSpec;
use crate::error::{Result, RobotError};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// One module of a built body.
#[derive(Debug, Clone, PartialEq)]
pub struct Module {
    /// What the module is.
    pub kind: ModuleKind,
    /// Quarter turns about the attachment axis (0..=3).
    pub rotation: u8,
    /// Parent module index and the parent's slot; `None` for the core.
    pub parent: Option<(usize, Slot)>,
    /// Children as (slot, module index), in canonical slot order.
    pub children: Vec<(Slot, usize)>,
    /// Integer grid cell in the core frame (core at the origin, x front, y left, z up).
    pub cell: [i32; 3],
    /// Orientation of the module's slot frame in the core frame (x along the attachment axis).
    pub orientation: Mat3i,
    /// Path from the core, e.g. `core.left.attachment`; used in error messages.
    pub path: String,
    /// Index among the hinges (depth-first order), for hinges.
    pub hinge_index: Option<usize>,
}

/// A validated robot body: a tree of modules rooted at the core, at most one module per grid cell.
///
/// Modules are stored depth-first (pre-order) with children in canonical slot order
/// (core: front, left, back, right; brick: front, left, right), so module 0 is the core and
/// hinge indices (the CPG order) are the order in which hinges appear in that walk.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "BodyFile", into = "BodyFile")]
pub struct Body {
    modules: Vec<Module>,
    servo: Servo,
}

/// The serialised form of a body: the module tree plus optional servo figures.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct BodyFile {
    /// The module tree, rooted at the core.
    core: CoreSpec,
    /// Servo figures shared by all hinges (RoboGen defaults when absent).
    #[serde(default)]
    servo: Servo,
}

/// The core written without its `type` key.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct CoreSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    front: Option<Box<ModuleSpec>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    left: Option<Box<ModuleSpec>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    back: Option<Box<ModuleSpec>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    right: Option<Box<ModuleSpec>>,
}

impl TryFrom<BodyFile> for Body {
    type Error = RobotError;
    fn try_from(f: BodyFile) -> Result<Self> {
        let spec = ModuleSpec {
            front: f.core.front,
            left: f.core.left,
            back: f.core.back,
            right: f.core.right,
            ..ModuleSpec::new(ModuleKind::Core)
        };
        Body::from_spec_with_servo(&spec, f.servo)
    }
}

impl From<Body> for BodyFile {
    fn from(b: Body) -> Self {
        let spec = b.to_spec();
        BodyFile {
            core: CoreSpec {
                front: spec.front,
                left: spec.left,
                back: spec.back,
                right: spec.right,
            },
            servo: b.servo,
        }
    }
}

const ALL_SLOTS: [Slot; 5] = [Slot::Front, Slot::Left, Slot::Back, Slot::Right, Slot::Attachment];

impl Body {
    /// Builds a body from a module tree with the default RoboGen servo.
    pub fn from_spec(spec: &ModuleSpec) -> Result<Self> {
        Self::from_spec_with_servo(spec, Servo::default())
    }

    /// Builds a body from a module tree and servo figures, validating everything.
    pub fn from_spec_with_servo(spec: &ModuleSpec, servo: Servo) -> Result<Self> {
        if spec.kind != ModuleKind::Core {
            return Err(invalid(
                "core",
                format!("the root must be the core, found a {}", spec.kind.name()),
            ));
        }
        for (name, v) in [
            ("range", servo.range),
            ("effort", servo.effort),
            ("velocity", servo.velocity),
            ("armature", servo.armature),
            ("kp", servo.kp),
            ("kd", servo.kd),
        ] {
            if !v.is_finite() || v < 0.0 {
                return Err(invalid(
                    "servo",
                    format!("`{name}` must be a finite number >= 0, found {v}"),
                ));
            }
        }
        let mut body = Body {
            modules: Vec::new(),
            servo,
        };
        let mut cells: HashMap<[i32; 3], usize> = HashMap::new();
        body.add(
            spec,
            None,
            [0, 0, 0],
            CORE_ORIENTATION,
            "core".to_string(),
            &mut cells,
        )?;
        let mut n = 0;
        for m in &mut body.modules {
            if m.kind == ModuleKind::Hinge {
                m.hinge_index = Some(n);
                n += 1;
            }
        }
        Ok(body)
    }

    fn add(
        &mut self,
        spec: &ModuleSpec,
        parent: Option<(usize, Slot)>,
        cell: [i32; 3],
        orientation: Mat3i,
        path: String,
        cells: &mut HashMap<[i32; 3], usize>,
    ) -> Result<usize> {
        if parent.is_some() && spec.kind == ModuleKind::Core {
            return Err(invalid(&path, "a body has exactly one core, at the root".into()));
        }
        if !(0..=3).contains(&spec.rotation) {
            return Err(invalid(
                &path,
                format!("rotation must be 0..=3 quarter turns, found {}", spec.rotation),
            ));
        }
        if let Some(&other) = cells.get(&cell) {
            return Err(invalid(
                &path,
                format!(
                    "overlaps `{}`: both occupy grid cell ({}, {}, {})",
                    self.modules[other].path, cell[0], cell[1], cell[2]
                ),
            ));
        }
        for slot in ALL_SLOTS {
            if spec.child(slot).is_some() && !spec.kind.slots().contains(&slot) {
                let have: Vec<_> = spec.kind.slots().iter().map(|s| s.name()).collect();
                return Err(invalid(
                    &path,
                    format!(
                        "a {} has no slot `{}` (its slots: {})",
                        spec.kind.name(),
                        slot.name(),
                        have.join(", ")
                    ),
                ));
            }
        }
        let index = self.modules.len();
        cells.insert(cell, index);
        self.modules.push(Module {
            kind: spec.kind,
            rotation: spec.rotation as u8,
            parent,
            children: Vec::new(),
            cell,
            orientation,
            path: path.clone(),
            hinge_index: None,
        });
        for &slot in spec.kind.slots() {
            let Some(child) = spec.child(slot) else {
                continue;
            };
            let (child_cell, child_orientation) =
                child_frame(cell, &orientation, slot, child.rotation.clamp(0, 3) as u8);
            let child_path = format!("{path}.{}", slot.name());
            let ci = self.add(
                child,
                Some((index, slot)),
                child_cell,
                child_orientation,
                child_path,
                cells,
            )?;
            self.modules[index].children.push((slot, ci));
        }
        Ok(index)
    }

    /// The module tree in file form.
    pub fn to_spec(&self) -> ModuleSpec {
        self.spec_of(0)
    }

    fn spec_of(&self, i: usize) -> ModuleSpec {
        let m = &self.modules[i];
        let mut s = ModuleSpec::new(m.kind);
        s.rotation = m.rotation as i64;
        for &(slot, c) in &m.children {
            s.set_child(slot, self.spec_of(c));
        }
        s
    }

    /// Parses a body from YAML (see [`ModuleSpec`] for the format, under a top-level `core:` key).
    pub fn from_yaml(text: &str) -> Result<Self> {
        yaml_guard::from_str(text).map_err(|source| RobotError::Yaml { what: "body", source })
    }

    /// Writes the body as YAML.
    pub fn to_yaml(&self) -> String {
        serde_yaml::to_string(self).expect("a body always serialises")
    }

    /// All modules, depth-first; index 0 is the core.
    pub fn modules(&self) -> &[Module] {
        &self.modules
    }

    /// Module indices of the hinges, in CPG order.
    pub fn hinges(&self) -> Vec<usize> {
        (0..self.modules.len())
            .filter(|&i| self.modules[i].kind == ModuleKind::Hinge)
            .collect()
    }

    /// Number of hinges.
    pub fn hinge_count(&self) -> usize {
        self.modules
            .iter()
            .filter(|m| m.kind == ModuleKind::Hinge)
            .count()
    }

    /// The servo figures shared by every hinge.
    pub fn servo(&self) -> &Servo {
        &self.servo
    }

    /// Pairs of hinges (by hinge index, `a < b`) whose grid cells are within Manhattan distance 2.
    ///
    /// This is the CPG neighbourhood: a true distance rule, unlike Revolve2's ancestor-only rule.
    pub fn hinge_neighbours(&self) -> Vec<(usize, usize)> {
        let hinges = self.hinges();
        let mut pairs = Vec::new();
        for (a, &ia) in hinges.iter().enumerate() {
            for (b, &ib) in hinges.iter().enumerate().skip(a + 1) {
                let (ca, cb) = (self.modules[ia].cell, self.modules[ib].cell);
                let d: i32 = (0..3).map(|k| (ca[k] - cb[k]).abs()).sum();
                if d <= 2 {
                    pairs.push((a, b));
                }
            }
        }
        pairs
    }
}

/// The orientation of the core's frame: the identity.
pub const CORE_ORIENTATION: Mat3i = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

/// Where a child lands on the grid: its cell and orientation, from its parent's cell and
/// orientation ([`Module::cell`], [`Module::orientation`]; the core is at the origin with
/// [`CORE_ORIENTATION`]), the parent's slot and the child's rotation in quarter turns.
/// This is the rule [`Body::from_spec`] builds with; body decoders use it to grow bodies.
pub fn child_frame(cell: [i32; 3], orientation: &Mat3i, slot: Slot, rotation: u8) -> ([i32; 3], Mat3i) {
    let slot_frame = mat_mul(orientation, &rot_z(slot.quarter_turns()));
    let d = mat_vec(&slot_frame, [1, 0, 0]);
    let child_cell = [cell[0] + d[0], cell[1] + d[1], cell[2] + d[2]];
    (child_cell, mat_mul(&slot_frame, &rot_x(rotation)))
}

fn mat_vec(m: &Mat3i, v: [i32; 3]) -> [i32; 3] {
    let mut out = [0; 3];
    for (r, o) in out.iter_mut().enumerate() {
        *o = (0..3).map(|c| m[r][c] * v[c]).sum();
    }
    out
}

fn invalid(path: &str, problem: String) -> RobotError {
    RobotError::InvalidBody {
        path: path.to_string(),
        problem,
    }
}
