//! The brain CPPN (HyperNEAT, paper section 3.3): every CPG weight of a body from one genome.
//!
//! The substrate is the body's hinges: each hinge `i` at grid cell `c_i` (core frame, integers)
//! holds three CPG nodes, `x_i`, `y_i` and the output neuron. The CPPN is queried with
//! `[1, source cell, target cell, flag]` (8 inputs), where the flag is `1` when the target is
//! an x node, `-1` for a y node and `0` for an output node, and its single output is the weight:
//!
//! ```text
//! w_yx_i   = weight_scale * cppn(c_i, c_i,  1)    y_i -> x_i
//! w_xy_i   = weight_scale * cppn(c_i, c_i, -1)    x_i -> y_i
//! w_out_i  = output_scale * cppn(c_i, c_i,  0)    x_i -> output_i
//! w_{j->i} = weight_scale * cppn(c_j, c_i,  1)    x_j -> x_i, for neighbouring hinges j, i
//! ```
//!
//! Biases are 0 (the paper's Eqs. 1-2 have none). The same genome gives every body its own
//! weights, and a hinge at the same cell with the same neighbours gets the same weights in
//! every body: the geometry of the body, not its module order, decides.

use crate::error::{Result, TrainerError};
use evo::neat::{Cppn, Genome};
use robot::body::Body;
use robot::brain::{Coupling, CpgWeights, Oscillator};
use serde::{Deserialize, Serialize};

/// Inputs of the brain CPPN: bias, source x y z, target x y z, flag.
pub const BRAIN_INPUTS: usize = 8;
/// Outputs of the brain CPPN: the weight.
pub const BRAIN_OUTPUTS: usize = 1;

/// Scales from the CPPN's output (in [-1, 1] with the default sine output) to CPG weights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BrainEncoding {
    /// Scale of the oscillator and coupling weights (1/s): a weight of 1 is an oscillation
    /// of 1 rad/s. Revolve2 uses the CPPN output as it is: 1.
    pub weight_scale: f64,
    /// Scale of the output neurons' gains: `tanh(2 x)` with `|x| <= 1` can reach 96 % of the
    /// servo range, where a gain of 1 reaches 76 %.
    pub output_scale: f64,
}

impl Default for BrainEncoding {
    fn default() -> Self {
        BrainEncoding {
            weight_scale: 1.0,
            output_scale: 2.0,
        }
    }
}

impl BrainEncoding {
    /// Checks the parameters; the error names the field.
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("weight_scale", self.weight_scale),
            ("output_scale", self.output_scale),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(TrainerError::InvalidParams {
                    name: format!("brain.{name}"),
                    problem: format!("must be a finite number > 0, found {v}"),
                });
            }
        }
        Ok(())
    }

    /// The CPG weights `genome` gives `body`, in the body's hinge order, with the couplings of
    /// every neighbouring pair (see [`Body::hinge_neighbours`]) in both directions.
    ///
    /// # Panics
    /// When the genome is not a brain genome ([`BRAIN_INPUTS`] inputs, [`BRAIN_OUTPUTS`] output).
    pub fn develop(&self, genome: &Genome, body: &Body) -> CpgWeights {
        assert!(
            genome.inputs() == BRAIN_INPUTS && genome.outputs() == BRAIN_OUTPUTS,
            "not a brain genome"
        );
        let mut cppn = Cppn::new(genome);
        let cells: Vec<[f64; 3]> = body
            .hinges()
            .iter()
            .map(|&m| body.modules()[m].cell.map(f64::from))
            .collect();
        let mut query = |from: usize, to: usize, flag: f64| {
            let (s, t) = (cells[from], cells[to]);
            cppn.eval(&[1.0, s[0], s[1], s[2], t[0], t[1], t[2], flag])[0]
        };
        let oscillators = (0..cells.len())
            .map(|i| Oscillator {
                w_yx: self.weight_scale * query(i, i, 1.0),
                w_xy: self.weight_scale * query(i, i, -1.0),
                w_out: self.output_scale * query(i, i, 0.0),
                bias_x: 0.0,
                bias_y: 0.0,
            })
            .collect();
        let mut couplings = Vec::new();
        for (a, b) in body.hinge_neighbours() {
            for (from, to) in [(a, b), (b, a)] {
                couplings.push(Coupling {
                    from,
                    to,
                    weight: self.weight_scale * query(from, to, 1.0),
                });
            }
        }
        CpgWeights {
            oscillators,
            couplings,
        }
    }
}
