//! Genotype to phenotype: the body CPPN grows a body, the brain CPPN (HyperNEAT) gives its
//! CPG weights. Both are NEAT genomes; the output activations follow Revolve2 (tanh for the
//! body, sine for the brain).

mod body;
mod brain;

pub use body::{BODY_INPUTS, BODY_OUTPUTS, BodyEncoding};
pub use brain::{BRAIN_INPUTS, BRAIN_OUTPUTS, BrainEncoding};

use evo::neat::Activation;

/// Output activation of body CPPNs (Revolve2 v1: tanh).
pub const BODY_OUTPUT_ACTIVATION: Activation = Activation::Tanh;
/// Output activation of brain CPPNs (Revolve2: signed sine, used directly as the weight).
pub const BRAIN_OUTPUT_ACTIVATION: Activation = Activation::Sine;
