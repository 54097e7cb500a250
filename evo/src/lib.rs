//! The evolution library of multibrain, apart from any robot, database or plot:
//!
//! - [`neat`]: NEAT genomes for CPPNs (genes, innovation numbers, MultiNEAT's mutation and
//!   crossover, feed-forward evaluation);
//! - [`selection`]: NSGA-II (checked against pymoo) and tournaments, for any number of
//!   maximised objectives;
//! - [`cma`]: CMA-ES, the direct search of a real vector for one maximised score.
//!
//! Every random draw takes an explicitly passed RNG, so a seeded caller is deterministic.

pub mod cma;
pub mod neat;
pub mod selection;

use thiserror::Error;

/// What the evolution library refuses.
#[derive(Debug, Error)]
pub enum EvoError {
    /// A genome breaks one of NEAT's rules (see [`neat::Genome::validate`]).
    #[error("invalid genome: {0}")]
    InvalidGenome(String),
    /// A parameter is out of its range; `name` is the parameter's path, e.g. `neat.max_weight`.
    #[error("invalid parameter `{name}`: {problem}")]
    InvalidParams {
        /// The parameter's path.
        name: String,
        /// What is wrong with it.
        problem: String,
    },
}

/// The library's result type.
pub type Result<T> = std::result::Result<T, EvoError>;
