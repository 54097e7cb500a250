//! Evolution for multibrain: the library behind the `trainer` CLI.
//!
//! - [`neat`]: NEAT genomes for CPPNs (genes, innovation numbers, mutation, crossover, evaluation);
//! - [`encoding`]: body CPPN -> body, brain CPPN (HyperNEAT) -> CPG weights;
//! - [`selection`]: NSGA-II and tournaments.
//!
//! Every random draw takes an explicitly passed RNG.

pub mod encoding;
mod error;
pub mod neat;
pub mod selection;

pub use error::{Result, TrainerError};
pub mod bench;
pub mod chase;
pub mod evaluate;
pub mod evolution;
pub mod inspect;
pub mod params;
pub mod render;
pub mod report;
pub mod run;
pub mod store;
