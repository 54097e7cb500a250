//! The paper's whole protocol for one seed, into one run directory, written once: phase 1
//! (started, or resumed where the directory holds a run), the pick, phase 2 on its body, the
//! robot artifact, and the one- and two-target searches and chases. `trainer sweep` runs it
//! per seed; the main job runs it and adds what is its own (the ROS 2 run, plots, summary).
//!
//! [`RunDir`] is the one place that names the files of a run directory. Every step is
//! idempotent: the database resumes where it stopped, a chase already written under the same
//! trial parameters is read back instead of run again, and every file is written whole
//! ([`crate::write_atomic`]), so a protocol run again after a kill ends bit for bit as one
//! that ran through.

use crate::chase::{Chase, ChaseParams};
use crate::error::{Result, TrainerError};
use crate::inspect::{FrontEntry, Pick};
use crate::params::ExperimentParams;
use crate::run::{self, RunOptions};
use crate::store::{DB_FILE, RunStore};
use crate::write_atomic;
use robot::artifact::Artifact;
use robot::scenario::Scenario;
use std::path::{Path, PathBuf};

/// The robot artifact of a run directory.
pub const ROBOT_FILE: &str = "robot.yaml";
/// A sweep seed's last error, while it has not been run again.
pub const FAILED_FILE: &str = "failed.txt";
/// A run's summary (what a report reads of a run without its database).
pub const SUMMARY_FILE: &str = "summary.json";
/// The report of a run directory, where the main job writes it.
pub const REPORT_DIR: &str = "report";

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

    /// The main job's report directory.
    pub fn report(&self) -> PathBuf {
        self.0.join(REPORT_DIR)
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

/// The trials of the protocol's searches and chases.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trials {
    /// Trials of each search and chase (the paper: 30).
    pub trials: usize,
    /// Longest one-target trial (s).
    pub seconds_one: f64,
    /// Longest two-target trial (s).
    pub seconds_two: f64,
}

impl Trials {
    /// The chase parameters for `targets`.
    pub fn params(&self, targets: Targets) -> ChaseParams {
        ChaseParams {
            trials: self.trials,
            seconds: match targets {
                Targets::One => self.seconds_one,
                Targets::Two => self.seconds_two,
            },
            ..Default::default()
        }
    }
}

/// What a protocol ended with.
pub struct Outcome {
    /// The picked phase-1 individual.
    pub pick: u64,
    /// Its entry of the final population.
    pub chosen: FrontEntry,
    /// The artifact, as written to [`RunDir::robot`].
    pub artifact: Artifact,
    /// The one-target and the two-target search and chase.
    pub chases: [Chase; 2],
}

/// Runs the protocol into `dir`. A directory holding a run resumes it, and is refused if
/// `params` are given and differ from its own; one without needs `params`.
pub fn run(
    dir: &RunDir,
    params: Option<&ExperimentParams>,
    trials: &Trials,
    opts: RunOptions,
) -> Result<Outcome> {
    let path = dir.path();
    if dir.has_run() {
        if let Some(p) = params
            && RunStore::open(path)?.params()? != *p
        {
            return Err(TrainerError::Params(format!(
                "{} holds a run of other parameters; move it away, or run it with its own",
                path.display()
            )));
        }
        run::resume(path, opts)?;
    } else {
        let Some(p) = params else {
            return Err(TrainerError::Params(format!(
                "{} holds no run, and no parameters were given to start one",
                path.display()
            )));
        };
        run::start(path, p, opts)?;
    }
    let store = RunStore::open(path)?;
    let (pick, chosen) = Pick::NonSnake.resolve(&store)?;
    let chosen = chosen.expect("a resolved pick has its entry");
    run::learn(path, pick, opts)?;
    write_atomic(
        &dir.robot(),
        &crate::inspect::export(&store, path, Some(pick))?.to_yaml(),
    )?;
    let artifact = Artifact::load(&dir.robot())?;
    let pool = run::pool(opts.threads)?;
    let mut chases = Vec::new();
    for targets in Targets::ALL {
        let params = trials.params(targets);
        let chase = match dir.read_chase(targets)? {
            Some(c) if c.params == params => c,
            _ => {
                let c = pool.install(|| crate::chase::chase(&artifact, &targets.scenario(), &params))?;
                let text = serde_json::to_string_pretty(&c).expect("a chase serialises");
                write_atomic(&dir.chase(targets), &text)?;
                c
            }
        };
        chases.push(chase);
    }
    let chases = chases.try_into().expect("two chases");
    Ok(Outcome {
        pick,
        chosen,
        artifact,
        chases,
    })
}
