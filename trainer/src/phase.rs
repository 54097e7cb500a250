//! The names a run is organised by: the tasks (each one's brain is named after it) and the
//! phases of a run as the database and the generation seeds name them. A leaf: it uses no
//! other module of the crate.

use serde::{Deserialize, Serialize};

/// The paper's two tasks, in objective order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    /// Turn on the spot to look around (Eq. 5).
    Rotate,
    /// Walk to the target (Eq. 6).
    Follow,
}

impl Task {
    /// Both tasks, in objective order.
    pub const ALL: [Task; 2] = [Task::Rotate, Task::Follow];

    /// The task's name: also its brain's name in the robot artifact.
    pub fn name(self) -> &'static str {
        match self {
            Task::Rotate => robot::controller::ROTATE,
            Task::Follow => robot::controller::FOLLOW,
        }
    }

    /// The task named `name`.
    pub fn from_name(name: &str) -> Option<Task> {
        Task::ALL.into_iter().find(|t| t.name() == name)
    }
}

/// A phase of a run, as the database and the generation seeds name it: `evolve` (phase 1) or
/// `learn/PICK/TASK` (phase 2 learning `task` on the body of phase-1 individual `pick`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PhaseName {
    /// Phase 1: bodies and brains for both objectives.
    Evolve,
    /// Phase 2: one task's brain on a fixed body.
    Learn {
        /// The phase-1 individual whose body is used.
        pick: u64,
        /// The task learned.
        task: Task,
    },
}

impl std::fmt::Display for PhaseName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PhaseName::Evolve => f.write_str("evolve"),
            PhaseName::Learn { pick, task } => write!(f, "learn/{pick}/{}", task.name()),
        }
    }
}

impl std::str::FromStr for PhaseName {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        if s == "evolve" {
            return Ok(PhaseName::Evolve);
        }
        let learn = s.strip_prefix("learn/").and_then(|rest| {
            let (pick, task) = rest.split_once('/')?;
            Some(PhaseName::Learn {
                pick: pick.parse().ok()?,
                task: Task::from_name(task)?,
            })
        });
        learn.ok_or_else(|| format!("unknown phase `{s}` (expected `evolve` or `learn/ID/TASK`)"))
    }
}
