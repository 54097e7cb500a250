//! The one error type of the `robot` library.

/// Everything that can go wrong when loading or building a robot.
///
/// Each variant names the place in the input (a module path such as `core.left.attachment`,
/// a weight index, a YAML line) so that a user can fix the file.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    /// The YAML text could not be parsed into the expected structure.
    #[error("{what}: {source}")]
    Yaml {
        /// What was being read (for example `body`).
        what: &'static str,
        /// The parser's error, with line and column.
        #[source]
        source: serde_yaml::Error,
    },
    /// A body that cannot be built: wrong slot, bad rotation, two modules in one cell.
    #[error("invalid body at {path}: {problem}")]
    InvalidBody {
        /// Module path from the core, for example `core.left.attachment.front`.
        path: String,
        /// What is wrong there.
        problem: String,
    },
    /// A brain (CPG weights) that does not fit its body or holds a non-finite number.
    #[error("invalid brain{}: {problem}", name.as_ref().map(|n| format!(" `{n}`")).unwrap_or_default())]
    InvalidBrain {
        /// The brain's name in the controller, when it has one.
        name: Option<String>,
        /// What is wrong, with the field that holds it.
        problem: String,
    },
    /// A decision tree or scenario that refers to something that does not exist.
    #[error("invalid controller: {0}")]
    InvalidController(String),
    /// A file that cannot be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A scenario with impossible values.
    #[error("invalid scenario: {0}")]
    InvalidScenario(String),
    /// Physics settings no simulation can run.
    #[error("invalid physics: {0}")]
    InvalidPhysics(String),
    /// An artifact of an unknown format, or whose parts do not agree.
    #[error("invalid robot artifact: {0}")]
    InvalidArtifact(String),
}

/// Shorthand for results of this library.
pub type Result<T, E = RobotError> = std::result::Result<T, E>;
