//! The trainer's errors.

use thiserror::Error;

/// Everything that can go wrong in the trainer library.
#[derive(Debug, Error)]
pub enum TrainerError {
    /// A genome breaks one of NEAT's rules (see [`crate::neat::Genome::validate`]).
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
    /// A robot-side error (a body or brain that does not validate).
    #[error(transparent)]
    Robot(#[from] robot::RobotError),
}

/// The trainer's result type.
pub type Result<T, E = TrainerError> = std::result::Result<T, E>;
