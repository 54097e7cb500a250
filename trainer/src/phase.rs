//! The names a run is organised by: the tasks (each one's brain is named after it) and the
//! phases of a run as the database and the generation seeds name them. A leaf: it uses no
//! other module of the crate.

use serde::{Deserialize, Serialize};

/// A task's name: also its brain's name in the robot artifact and the last part of its phase's
/// name. The built-in tasks are the paper's two, [`Task::rotate`] and [`Task::follow`], and
/// [`Task::right`]; the parameters may declare more (`tasks:`, [`crate::task::TaskSpec`]).
/// Ordered with the built-in three first, in their order (rotate, follow, right), then by name.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Task(String);

impl Ord for Task {
    fn cmp(&self, other: &Task) -> std::cmp::Ordering {
        let rank = |t: &Task| {
            let built_in = [
                robot::controller::ROTATE,
                robot::controller::FOLLOW,
                robot::controller::RIGHT,
            ];
            built_in.iter().position(|n| *n == t.0).unwrap_or(built_in.len())
        };
        (rank(self), &self.0).cmp(&(rank(other), &other.0))
    }
}

impl PartialOrd for Task {
    fn partial_cmp(&self, other: &Task) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Task {
    /// Turn on the spot to look around (Eq. 5).
    pub fn rotate() -> Task {
        Task(robot::controller::ROTATE.into())
    }

    /// Walk to the target (Eq. 6).
    pub fn follow() -> Task {
        Task(robot::controller::FOLLOW.into())
    }

    /// Get up from lying on its back ([`robot::fitness::righting`]).
    pub fn right() -> Task {
        Task(robot::controller::RIGHT.into())
    }

    /// The paper's two tasks, in objective order: phase 2's default tasks.
    pub fn paper() -> Vec<Task> {
        vec![Task::rotate(), Task::follow()]
    }

    /// The built-in tasks: the paper's two and `right`.
    pub fn built_in() -> [Task; 3] {
        [Task::rotate(), Task::follow(), Task::right()]
    }

    /// The task named `name`: a lower-case letter, then lower-case letters, digits and `_`
    /// (at most 64), and not a name the tree or the phases reserve (`any`, `stop`, `evolve`).
    pub fn new(name: &str) -> std::result::Result<Task, String> {
        let mut chars = name.chars();
        let well_formed = chars.next().is_some_and(|c| c.is_ascii_lowercase())
            && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
            && name.len() <= 64;
        if !well_formed {
            return Err(format!(
                "`{name}` is not a task name (a lower-case letter, then lower-case letters, digits \
                 and `_`, at most 64)"
            ));
        }
        if [robot::controller::ANY, robot::controller::STOP, "evolve"].contains(&name) {
            return Err(format!("`{name}` is reserved and cannot name a task"));
        }
        Ok(Task(name.into()))
    }

    /// The task's name: also its brain's name in the robot artifact.
    pub fn name(&self) -> &str {
        &self.0
    }
}

impl TryFrom<String> for Task {
    type Error = String;

    fn try_from(name: String) -> std::result::Result<Task, String> {
        Task::new(&name)
    }
}

impl From<Task> for String {
    fn from(task: Task) -> String {
        task.0
    }
}

impl std::fmt::Display for Task {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// A phase of a run, as the database and the generation seeds name it: `evolve` (phase 1),
/// `learn/PICK/TASK` (phase 2 learning `task` on the body of phase-1 individual `pick`) or
/// `extend/TASK` (one more brain learned on a robot artifact's body: `trainer extend`).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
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
        if let Some(task) = s.strip_prefix("extend/").and_then(|t| Task::new(t).ok()) {
            return Ok(PhaseName::Extend { task });
        }
        let learn = s.strip_prefix("learn/").and_then(|rest| {
            let (pick, task) = rest.split_once('/')?;
            Some(PhaseName::Learn {
                pick: pick.parse().ok()?,
                task: Task::new(task).ok()?,
            })
        });
        learn.ok_or_else(|| {
            format!("unknown phase `{s}` (expected `evolve`, `learn/ID/TASK` or `extend/TASK`)")
        })
    }
}
