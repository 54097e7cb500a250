//! The paper's whole protocol for one seed, into one run directory, written once: phase 1
//! (started, or resumed where the directory holds a run), the pick, phase 2 on its body, the
//! robot artifact, the one- and two-target searches and chases, and the run's report
//! (`report/`: fitness plots, Fig. 7, Table 2, the chase table). `trainer sweep` runs it per
//! seed; the main job runs it and adds what is its own (the ROS 2 run, the chases' plots,
//! `summary.md`).
//!
//! [`crate::layout::RunDir`] is the one place that names the files of a run directory. Every step is
//! idempotent: the database resumes where it stopped, a chase already written under the same
//! trial parameters is read back instead of run again, and every file is written whole
//! ([`crate::write_atomic`]), so a protocol run again after a kill ends bit for bit as one
//! that ran through.

use crate::chase::{Chase, ChaseParams};
use crate::error::{Result, TrainerError};
use crate::inspect::{FrontEntry, Pick};
use crate::layout::{RunDir, Targets};
use crate::params::ExperimentParams;
use crate::report::Report;
use crate::run::{self, RunOptions};
use crate::store::RunStore;
use crate::write_atomic;
use robot::artifact::Artifact;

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
    /// The paper's: 30 trials, of at most 300 s for one target and 400 s for two.
    pub const PAPER: Trials = Trials {
        trials: 30,
        seconds_one: 300.0,
        seconds_two: 400.0,
    };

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
    /// The run's report, as written to [`RunDir::report`].
    pub report: Report,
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
    let report = crate::report::report(&[path.to_path_buf()], &dir.report(), None)?;
    Ok(Outcome {
        pick,
        chosen,
        artifact,
        chases,
        report,
    })
}
