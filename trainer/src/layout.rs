//! The layout of a run directory: [`RunDir`] names every file the protocol and the tools
//! keep in it, and [`Targets`] the protocol's two searches and chases. A leaf above the
//! database and the chase: the protocol, the reports and the sweeps all read it.

use crate::chase::Chase;
use crate::error::{Result, TrainerError};
use crate::store::DB_FILE;
use robot::scenario::Scenario;
use std::path::{Path, PathBuf};

/// The robot artifact of a run directory.
pub const ROBOT_FILE: &str = "robot.yaml";
/// A sweep seed's last error, while it has not been run again.
pub const FAILED_FILE: &str = "failed.txt";
/// A run's summary (what a report reads of a run without its database).
pub const SUMMARY_FILE: &str = "summary.json";
/// The report of a run directory, where the protocol writes it.
pub const REPORT_DIR: &str = "report";
/// A report's chase table: the last file a report writes, so the protocol's last file.
pub const CHASE_TABLE_FILE: &str = "chase.md";

/// A run directory and the name of every file the protocol and the tools keep in it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunDir(PathBuf);

impl RunDir {
    /// The run directory at `path` (nothing is created).
    pub fn new(path: impl Into<PathBuf>) -> RunDir {
        RunDir(path.into())
    }

    /// The directory.
    pub fn path(&self) -> &Path {
        &self.0
    }

    /// The run database.
    pub fn db(&self) -> PathBuf {
        self.0.join(DB_FILE)
    }

    /// Whether the directory holds a run database.
    pub fn has_run(&self) -> bool {
        self.db().exists()
    }

    /// The robot artifact.
    pub fn robot(&self) -> PathBuf {
        self.0.join(ROBOT_FILE)
    }

    /// The search and chase for `targets`: `chase_one.json`, `chase_two.json`.
    pub fn chase(&self, targets: Targets) -> PathBuf {
        self.0.join(format!("chase_{}.json", targets.name()))
    }

    /// The last error of a sweep seed.
    pub fn failed(&self) -> PathBuf {
        self.0.join(FAILED_FILE)
    }

    /// The run's summary, in an archive.
    pub fn summary(&self) -> PathBuf {
        self.0.join(SUMMARY_FILE)
    }

    /// The run's report directory.
    pub fn report(&self) -> PathBuf {
        self.0.join(REPORT_DIR)
    }

    /// Whether the protocol has written its last file (the report's chase table).
    pub fn done(&self) -> bool {
        self.report().join(CHASE_TABLE_FILE).is_file()
    }

    /// The search and chase for `targets`, if it has been run: a file that is there but does
    /// not read as a [`Chase`] (empty, truncated, a directory) is an error naming it.
    pub fn read_chase(&self, targets: Targets) -> Result<Option<Chase>> {
        Ok(self.chase_file(targets)?.map(|(_, chase)| chase))
    }

    /// The text of the search and chase for `targets`, checked as [`RunDir::read_chase`] checks
    /// it, for copying it as it is.
    pub fn chase_text(&self, targets: Targets) -> Result<Option<String>> {
        Ok(self.chase_file(targets)?.map(|(text, _)| text))
    }

    fn chase_file(&self, targets: Targets) -> Result<Option<(String, Chase)>> {
        let path = self.chase(targets);
        if !path.exists() {
            return Ok(None);
        }
        let text = std::fs::read_to_string(&path).map_err(|e| TrainerError::Io {
            what: format!("cannot read {}", path.display()),
            source: e,
        })?;
        let chase = serde_json::from_str(&text)
            .map_err(|e| TrainerError::Params(format!("{}: not a search and chase: {e}", path.display())))?;
        Ok(Some((text, chase)))
    }
}

/// The two searches and chases of the protocol.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Targets {
    /// One target at (0, 5) m (Fig. 8a).
    One,
    /// Two targets, (0, 3) m then (3, 0) m (Fig. 8b).
    Two,
}

impl Targets {
    /// Both, in the order the protocol runs them.
    pub const ALL: [Targets; 2] = [Targets::One, Targets::Two];

    /// The name in file names and on the command line: `one`, `two`.
    pub fn name(self) -> &'static str {
        match self {
            Targets::One => "one",
            Targets::Two => "two",
        }
    }

    /// The scenario as a report names it.
    pub fn title(self) -> &'static str {
        match self {
            Targets::One => "One target at (0, 5) m",
            Targets::Two => "Two targets, (0, 3) m then (3, 0) m",
        }
    }

    /// What the paper's robot did in this search and chase (section 4.3).
    pub fn paper(self) -> &'static str {
        match self {
            Targets::One => "30 of 30, MAE 0.6 m",
            Targets::Two => "27 of 30 both, MAE 0.9 m",
        }
    }

    /// The scenario.
    pub fn scenario(self) -> Scenario {
        match self {
            Targets::One => Scenario::one_target(),
            Targets::Two => Scenario::two_targets(),
        }
    }
}
