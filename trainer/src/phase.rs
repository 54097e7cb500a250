//! The names a run is organised by: the tasks (each one's brain is named after it) and the
//! phases of a run as the database and the generation seeds name them. A leaf: it uses no
//! other module of the crate.

use serde::{Deserialize, Serialize};

/// The tasks a brain is learned for: the paper's two, in objective order, and righting.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    /// Turn on the spot to look around (Eq. 5).
    Rotate,
    /// Walk to the target (Eq. 6).
    Follow,
    /// Get up from lying on its back ([`robot::fitness::righting`]); learned on a trained
    /// robot's body by `trainer extend`.
    Right,
}

impl Task {
    /// The paper's two tasks, in objective order: phase 1's objectives, phase 2's tasks.
    pub const ALL: [Task; 2] = [Task::Rotate, Task::Follow];

    /// Every task.
    pub const EVERY: [Task; 3] = [Task::Rotate, Task::Follow, Task::Right];

    /// The task's name: also its brain's name in the robot artifact.
    pub fn name(self) -> &'static str {
        match self {
            Task::Rotate => robot::controller::ROTATE,
            Task::Follow => robot::controller::FOLLOW,
            Task::Right => robot::controller::RIGHT,
        }
    }

    /// The task named `name`.
    pub fn from_name(name: &str) -> Option<Task> {
        Task::EVERY.into_iter().find(|t| t.name() == name)
    }
}

/// A phase of a run, as the database and the generation seeds name it: `evolve` (phase 1),
/// `learn/PICK/TASK` (phase 2 learning `task` on the body of phase-1 individual `pick`) or
/// `extend/TASK` (one more brain learned on a robot artifact's body: `trainer extend`).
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
    /// One more task's brain on the body of the robot artifact the run extends.
    Extend {
        /// The task learned.
        task: Task,
    },
}

impl std::fmt::Display for PhaseName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PhaseName::Evolve => f.write_str("evolve"),
            PhaseName::Learn { pick, task } => write!(f, "learn/{pick}/{}", task.name()),
            PhaseName::Extend { task } => write!(f, "extend/{}", task.name()),
        }
    }
}

impl std::str::FromStr for PhaseName {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        if s == "evolve" {
            return Ok(PhaseName::Evolve);
        }
        if let Some(task) = s.strip_prefix("extend/").and_then(Task::from_name) {
            return Ok(PhaseName::Extend { task });
        }
        let learn = s.strip_prefix("learn/").and_then(|rest| {
            let (pick, task) = rest.split_once('/')?;
            Some(PhaseName::Learn {
                pick: pick.parse().ok()?,
                task: Task::from_name(task)?,
            })
        });
        learn.ok_or_else(|| {
            format!("unknown phase `{s}` (expected `evolve`, `learn/ID/TASK` or `extend/TASK`)")
        })
    }
}
