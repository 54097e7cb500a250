//! The trainer's errors.

use thiserror::Error;

/// Everything that can go wrong in the trainer library.
#[derive(Debug, Error)]
pub enum TrainerError {
    /// What the evolution library refuses: a genome that breaks one of NEAT's rules, a NEAT
    /// parameter out of its range (its messages as they are).
    #[error(transparent)]
    Evo(#[from] evo::EvoError),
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
    /// The run database refused a query (SQLite's error is the source).
    #[error("run database {path}: {what}{source}")]
    Database {
        /// The database file.
        path: String,
        /// What was being done, with `: ` after it, or nothing.
        what: String,
        /// SQLite's error.
        #[source]
        source: rusqlite::Error,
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
    /// Phase 2 or the export cannot go on with the run's picks.
    #[error("run {dir}: {problem}")]
    Pick {
        /// The run directory.
        dir: String,
        /// What stands in the way.
        #[source]
        problem: PickError,
    },
    /// A robot-side error (a body or brain that does not validate).
    #[error(transparent)]
    Robot(#[from] robot::RobotError),
}

/// Why phase 2 or the export cannot go on with a pick (a phase-1 individual whose body phase 2
/// learns brains for).
#[derive(Debug, Error, PartialEq)]
pub enum PickError {
    /// Phase 2 needs phase 1 finished.
    #[error("phase 1 is not finished")]
    Phase1Unfinished,
    /// The id is not a phase-1 individual.
    #[error("{0} is not a phase-1 individual of this run")]
    NotPhase1(u64),
    /// The body has no hinges, so no brain to learn.
    #[error("individual {0}'s body has no hinges: there is no brain to learn")]
    NoHinges(u64),
    /// No valid front member has a hinge, so there is no balanced pick.
    #[error("no valid front member has a hinge")]
    NoneHinged,
    /// Phase 2 never ran on this individual.
    #[error("phase 2 was never run on {0}")]
    NeverLearned(u64),
    /// Phase 2 never ran at all.
    #[error("phase 2 has not been run")]
    NotLearned,
    /// Phase 2 ran on several bodies, so the export needs one named.
    #[error("phase 2 ran on several bodies {0:?}")]
    Several(Vec<u64>),
    /// A phase-2 phase stopped before its last generation.
    #[error("phase 2 `{0}` is not finished")]
    Unfinished(crate::phase::PhaseName),
}

/// The trainer's result type.
pub type Result<T, E = TrainerError> = std::result::Result<T, E>;
