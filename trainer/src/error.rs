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
    /// A parameter file that does not parse (syntax, unknown key, wrong type), with its location.
    #[error("bad parameters: {0}")]
    Params(String),
    /// A file or directory operation failed; `what` says which and why it mattered.
    #[error("{what}: {source}")]
    Io {
        /// What was being done.
        what: String,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The run database failed (open, read, write, or a run directory that is not a run).
    #[error("run database {path}: {problem}")]
    Store {
        /// The database file.
        path: String,
        /// What went wrong.
        problem: String,
    },
    /// A sweep that cannot go on: a directory holding another sweep's parameters, a seed
    /// list that does not parse, seeds whose protocol failed.
    #[error("sweep {dir}: {problem}")]
    Sweep {
        /// The sweep directory.
        dir: String,
        /// What is wrong.
        problem: String,
    },
    /// Slurm's tools are missing, or refused or failed a job.
    #[error("slurm: {0}")]
    Slurm(String),
    /// A robot-side error (a body or brain that does not validate).
    #[error(transparent)]
    Robot(#[from] robot::RobotError),
}

/// The trainer's result type.
pub type Result<T, E = TrainerError> = std::result::Result<T, E>;
