//! The brain: a central pattern generator per hinge (paper section 3.2).

mod cpg;

pub use cpg::{Coupling, Cpg, CpgWeights, Oscillator, Side, steering_gain};
