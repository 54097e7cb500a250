//! NEAT (Stanley and Miikkulainen 2002) for CPPNs, with MultiNEAT's operators: genomes,
//! innovation numbers, mutation, crossover and feed-forward evaluation.

mod activation;
mod cppn;
mod crossover;
mod genome;
mod innovation;
mod mutation;

pub use activation::Activation;
pub use cppn::Cppn;
pub use genome::{ConnectionGene, Genome, NodeGene, NodeKind};
pub use innovation::InnovationTracker;
pub use mutation::{MAX_DRAWS, Mutation, NeatParams};
