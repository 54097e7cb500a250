//! Morphology descriptors and an automatic morphology class.
//!
//! Definitions (all on the integer grid of the module tree, core at the origin):
//! - `extent`: bounding box of the occupied cells, in cells, along x, y, z.
//! - `proportion`: shorter / longer side of the footprint (x-y extent), in (0, 1].
//! - `branching`: fraction of non-core modules that carry two or more children
//!   (only bricks can; 0 for chains).
//! - `limbs`: number of leaf modules (no children); `core_arms`: children of the core.
//! - `max_depth`: longest path from the core to a leaf, in modules.
//! - `symmetry`: the larger of the two ground-plane mirror symmetries (y -> -y and x -> -x):
//!   the fraction of non-core cells whose mirror image is also occupied.
//! - `radial_symmetry`: the smaller of those two: high only for shapes symmetric both ways,
//!   like a four-armed "beyblade".
//! - `coverage`: modules / cells of the bounding box.

use super::module::ModuleKind;
use super::tree::Body;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;

/// Numbers that describe a body's shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Descriptors {
    /// All modules, the core included.
    pub modules: usize,
    /// Bricks.
    pub bricks: usize,
    /// Active hinges.
    pub hinges: usize,
    /// Bounding box of the occupied cells along x, y, z (cells).
    pub extent: [u32; 3],
    /// Shorter over longer footprint side, in (0, 1].
    pub proportion: f64,
    /// Fraction of non-core modules with two or more children.
    pub branching: f64,
    /// Leaf modules.
    pub limbs: usize,
    /// Children of the core.
    pub core_arms: usize,
    /// Longest core-to-leaf path (modules, the core not counted).
    pub max_depth: usize,
    /// Best ground-plane mirror symmetry, in [0, 1].
    pub symmetry: f64,
    /// Worse of the two ground-plane mirror symmetries, in [0, 1].
    pub radial_symmetry: f64,
    /// Modules over bounding-box cells, in (0, 1].
    pub coverage: f64,
}

/// A coarse morphology class, for filtering and colouring (the paper's Fig. 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MorphologyClass {
    /// Just the core.
    CoreOnly,
    /// A single chain through the core: no module branches and the core has at most two arms.
    Snake,
    /// Three or four arms radiating from the core, mirror-symmetric both ways (the paper's "beyblade").
    Beyblade,
    /// Anything else.
    Other,
}

impl MorphologyClass {
    /// Every class, in the order plots and tables list them.
    pub const ALL: [MorphologyClass; 4] = [
        MorphologyClass::Snake,
        MorphologyClass::Beyblade,
        MorphologyClass::Other,
        MorphologyClass::CoreOnly,
    ];

    /// The class's name, as stored and printed: `snake`, `beyblade`, `other`, `core_only`.
    pub fn name(self) -> &'static str {
        match self {
            MorphologyClass::CoreOnly => "core_only",
            MorphologyClass::Snake => "snake",
            MorphologyClass::Beyblade => "beyblade",
            MorphologyClass::Other => "other",
        }
    }
}

impl std::fmt::Display for MorphologyClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for MorphologyClass {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| format!("`{s}` is not a morphology class (snake, beyblade, other, core_only)"))
    }
}

impl Descriptors {
    /// Computes the descriptors of `body`.
    pub fn of(body: &Body) -> Self {
        let ms = body.modules();
        let cells: HashSet<[i32; 3]> = ms.iter().map(|m| m.cell).collect();
        let mut lo = [i32::MAX; 3];
        let mut hi = [i32::MIN; 3];
        for c in &cells {
            for k in 0..3 {
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
        let extent = [0, 1, 2].map(|k| (hi[k] - lo[k] + 1) as u32);
        let (a, b) = (extent[0].min(extent[1]), extent[0].max(extent[1]));
        let non_core = ms.len() - 1;
        let branching_modules = ms[1..].iter().filter(|m| m.children.len() >= 2).count();
        let mirror = |f: fn([i32; 3]) -> [i32; 3]| {
            if non_core == 0 {
                return 1.0;
            }
            ms[1..].iter().filter(|m| cells.contains(&f(m.cell))).count() as f64 / non_core as f64
        };
        let (sy, sx) = (mirror(|c| [c[0], -c[1], c[2]]), mirror(|c| [-c[0], c[1], c[2]]));
        let mut depth = vec![0usize; ms.len()];
        for (i, m) in ms.iter().enumerate() {
            if let Some((p, _)) = m.parent {
                depth[i] = depth[p] + 1;
            }
        }
        let volume: u32 = extent.iter().product();
        Descriptors {
            modules: ms.len(),
            bricks: ms.iter().filter(|m| m.kind == ModuleKind::Brick).count(),
            hinges: body.hinge_count(),
            extent,
            proportion: a as f64 / b as f64,
            branching: if non_core == 0 {
                0.0
            } else {
                branching_modules as f64 / non_core as f64
            },
            limbs: ms[1..].iter().filter(|m| m.children.is_empty()).count(),
            core_arms: ms[0].children.len(),
            max_depth: depth.into_iter().max().unwrap_or(0),
            symmetry: sy.max(sx),
            radial_symmetry: sy.min(sx),
            coverage: ms.len() as f64 / volume as f64,
        }
    }

    /// The class of the body these descriptors describe.
    pub fn class(&self) -> MorphologyClass {
        if self.modules == 1 {
            MorphologyClass::CoreOnly
        } else if self.branching == 0.0 && self.core_arms <= 2 {
            MorphologyClass::Snake
        } else if self.core_arms >= 3 && self.radial_symmetry >= 0.75 {
            MorphologyClass::Beyblade
        } else {
            MorphologyClass::Other
        }
    }
}
