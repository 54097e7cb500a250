//! Seed sweeps: the paper's whole protocol once per seed, each seed an ordinary run directory.
//!
//! A sweep directory holds `params.yaml` (the experiment; each seed replaces its `seed`),
//! `sweep.yaml` ([`SweepSpec`]: seeds, trials, trial lengths) and per seed `seed-NN/`, a run
//! directory ([`RunDir`]) that [`crate::protocol::run`] fills: `run.db` (phase 1 and
//! phase 2), `robot.yaml` (the artifact), `chase_one.json` and `chase_two.json` (the search
//! and chase for one target and for two, [`crate::chase::Chase`]) and `report/`. A seed is
//! done when its report is written (the protocol's last step). Every step of [`run_seed`] is
//! idempotent: a seed run again resumes its database where it stopped and skips the files
//! already written, so a killed, preempted or requeued seed ends bit for bit like one that
//! ran through.
//!
//! On one machine [`run_local`] runs several seeds at once, the cores divided between them; on
//! Slurm [`submit`] writes `sweep.sbatch`, a job array with one task per unfinished seed (the
//! array index is the seed, so `logs/seed-NN.log` is its log), each task running [`run_seed`]
//! (`trainer sweep task`). [`status`] reads every seed's state from its files and database and
//! asks `sacct` and `squeue` about the jobs submitted from the directory. Slurm schedules;
//! nothing here does.

use crate::error::{Result, TrainerError};
use crate::layout::{RunDir, Targets};
use crate::params::ExperimentParams;
use crate::phase::{PhaseName, Task};
use crate::protocol::Trials;
use crate::run::RunOptions;
use crate::store::{DB_FILE, RunStore};
use crate::write_atomic;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::str::FromStr;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The experiment of every seed, in the sweep directory.
pub const PARAMS_FILE: &str = "params.yaml";
/// The [`SweepSpec`], in the sweep directory.
pub const SPEC_FILE: &str = "sweep.yaml";
/// The Slurm batch script [`submit`] writes.
pub const SBATCH_FILE: &str = "sweep.sbatch";
/// The Slurm jobs submitted from the directory: one line `JOBID SEEDS` per submission.
pub const JOBS_FILE: &str = "slurm_jobs.txt";
/// The largest seed a Slurm array index can carry (Slurm's default `MaxArraySize` is 1001).
pub const MAX_ARRAY_SEED: u64 = 1000;

/// A list of seeds, written `1-30`, `1,4,9` or `1-3,10`; kept sorted and without repeats.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Seeds(pub Vec<u64>);

impl FromStr for Seeds {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let mut seeds = Vec::new();
        for part in s.split(',').map(str::trim) {
            let num = |t: &str| {
                t.trim()
                    .parse::<u64>()
                    .map_err(|_| format!("`{t}` in `{s}` is not a seed (a whole number)"))
            };
            match part.split_once('-') {
                Some((a, b)) => {
                    let (a, b) = (num(a)?, num(b)?);
                    if a > b {
                        return Err(format!("`{part}`: a range goes from low to high"));
                    }
                    if b - a >= 100_000 {
                        return Err(format!("`{part}`: more than 100,000 seeds"));
                    }
                    seeds.extend(a..=b);
                }
                None => seeds.push(num(part)?),
            }
        }
        seeds.sort_unstable();
        seeds.dedup();
        Ok(Seeds(seeds))
    }
}

impl fmt::Display for Seeds {
    /// Ranges joined by commas (`1-3,7`): also Slurm's `--array` syntax.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut first = true;
        let mut i = 0;
        while i < self.0.len() {
            let mut j = i;
            while j + 1 < self.0.len() && self.0[j + 1] == self.0[j] + 1 {
                j += 1;
            }
            let sep = if first { "" } else { "," };
            first = false;
            if j == i {
                write!(f, "{sep}{}", self.0[i])?;
            } else {
                write!(f, "{sep}{}-{}", self.0[i], self.0[j])?;
            }
            i = j + 1;
        }
        Ok(())
    }
}

/// What a sweep runs besides the experiment: its seeds and the search-and-chase trials.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// The seeds, one run each.
    pub seeds: Seeds,
    /// Trials of each search and chase (the paper: 30).
    pub trials: usize,
    /// Longest one-target trial (s; the paper's Fig. 8a: 300 here).
    pub seconds_one: f64,
    /// Longest two-target trial (s).
    pub seconds_two: f64,
}

impl SweepSpec {
    /// The trials of each seed's searches and chases.
    pub fn trials(&self) -> Trials {
        Trials {
            trials: self.trials,
            seconds_one: self.seconds_one,
            seconds_two: self.seconds_two,
        }
    }
}

/// What a sweep command asks for; `None` keeps a stored sweep's value, or takes the default
/// of a new one (the quick preset, 30 trials, 300 s and 400 s; seeds have no default).
#[derive(Debug, Clone, Default)]
pub struct Request {
    /// The experiment.
    pub params: Option<ExperimentParams>,
    /// Seeds (added to a stored sweep's).
    pub seeds: Option<Seeds>,
    /// Trials of each search and chase.
    pub trials: Option<usize>,
    /// Longest one-target trial (s).
    pub seconds_one: Option<f64>,
    /// Longest two-target trial (s).
    pub seconds_two: Option<f64>,
}

/// A sweep directory, its experiment and its spec.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The sweep directory.
    pub dir: PathBuf,
    /// The experiment of every seed (its `seed` is replaced by each seed's).
    pub params: ExperimentParams,
    /// Seeds and trials.
    pub spec: SweepSpec,
}

impl Sweep {
    fn err(dir: &Path, problem: impl Into<String>) -> TrainerError {
        TrainerError::Sweep {
            dir: dir.display().to_string(),
            problem: problem.into(),
        }
    }

    /// True when `dir` holds a sweep.
    pub fn is_sweep(dir: &Path) -> bool {
        dir.join(SPEC_FILE).is_file()
    }

    /// Opens the sweep in `dir`.
    pub fn open(dir: &Path) -> Result<Sweep> {
        let spec_path = dir.join(SPEC_FILE);
        let text = yaml_guard::read(&spec_path).map_err(|e| TrainerError::Io {
            what: format!(
                "{} is not a sweep (cannot read {})",
                dir.display(),
                spec_path.display()
            ),
            source: e,
        })?;
        let spec: SweepSpec = yaml_guard::from_str(&text)
            .map_err(|e| Self::err(dir, format!("{}: {e}", spec_path.display())))?;
        let params = ExperimentParams::load(&dir.join(PARAMS_FILE))?;
        Ok(Sweep {
            dir: dir.to_path_buf(),
            params,
            spec,
        })
    }

    /// Creates the sweep in `dir`, or opens the one there: then what `request` gives must be
    /// what is stored, except seeds, which are added.
    pub fn prepare(dir: &Path, request: Request) -> Result<Sweep> {
        if !Self::is_sweep(dir) {
            let spec = SweepSpec {
                seeds: request
                    .seeds
                    .ok_or_else(|| Self::err(dir, "a new sweep needs its seeds (--seeds 1-30, say)"))?,
                trials: request.trials.unwrap_or(Trials::PAPER.trials),
                seconds_one: request.seconds_one.unwrap_or(Trials::PAPER.seconds_one),
                seconds_two: request.seconds_two.unwrap_or(Trials::PAPER.seconds_two),
            };
            spec_valid(dir, &spec)?;
            let params = match request.params {
                Some(p) => p,
                None => ExperimentParams::from_yaml(crate::params::QUICK)?,
            };
            params.validate()?;
            std::fs::create_dir_all(dir).map_err(|e| TrainerError::Io {
                what: format!("cannot create sweep directory {}", dir.display()),
                source: e,
            })?;
            write_atomic(&dir.join(PARAMS_FILE), &params.to_yaml())?;
            let sweep = Sweep {
                dir: dir.to_path_buf(),
                params,
                spec,
            };
            sweep.write_spec()?;
            return Ok(sweep);
        }
        let mut sweep = Self::open(dir)?;
        let seed = sweep.params.seed;
        if let Some(p) = request.params
            && (ExperimentParams { seed, ..p }) != sweep.params
        {
            return Err(Self::err(
                dir,
                format!(
                    "it holds a sweep of other parameters ({}); continue it without --params, or choose another --out",
                    dir.join(PARAMS_FILE).display()
                ),
            ));
        }
        let stored = &sweep.spec;
        let clash = request.trials.is_some_and(|t| t != stored.trials)
            || request.seconds_one.is_some_and(|t| t != stored.seconds_one)
            || request.seconds_two.is_some_and(|t| t != stored.seconds_two);
        if clash {
            return Err(Self::err(
                dir,
                format!(
                    "it holds a sweep of {} trials of at most {} s (one target) and {} s (two); continue it with those, or choose another --out",
                    stored.trials, stored.seconds_one, stored.seconds_two
                ),
            ));
        }
        if let Some(more) = request.seeds {
            let mut seeds = sweep.spec.seeds.0.clone();
            seeds.extend(more.0);
            seeds.sort_unstable();
            seeds.dedup();
            if seeds != sweep.spec.seeds.0 {
                sweep.spec.seeds = Seeds(seeds);
                sweep.write_spec()?;
            }
        }
        Ok(sweep)
    }

    fn write_spec(&self) -> Result<()> {
        let text = serde_yaml::to_string(&self.spec).expect("a spec serialises");
        write_atomic(&self.dir.join(SPEC_FILE), &text)
    }

    /// The run directory of `seed`.
    pub fn seed_dir(&self, seed: u64) -> PathBuf {
        self.dir.join(format!("seed-{seed:02}"))
    }

    /// The Slurm log of `seed`'s array task.
    pub fn log(&self, seed: u64) -> PathBuf {
        self.dir.join("logs").join(format!("seed-{seed:02}.log"))
    }

    /// The run directories of the seeds that have a run database, in seed order.
    pub fn runs(&self) -> Vec<PathBuf> {
        self.spec
            .seeds
            .0
            .iter()
            .map(|&s| self.seed_dir(s))
            .filter(|d| d.join(DB_FILE).is_file())
            .collect()
    }

    /// True when every step of `seed` is done.
    pub fn done(&self, seed: u64) -> bool {
        RunDir::new(self.seed_dir(seed)).done()
    }
}

fn spec_valid(dir: &Path, spec: &SweepSpec) -> Result<()> {
    let bad = |p: &str| Err(Sweep::err(dir, p));
    if spec.seeds.0.is_empty() {
        return bad("no seeds (--seeds 1-30, say)");
    }
    if spec.trials == 0 || spec.trials > 100_000 {
        return bad("--trials must be 1 to 100,000");
    }
    for s in [spec.seconds_one, spec.seconds_two] {
        if !(s.is_finite() && s > 0.0 && s <= robot::MAX_DURATION) {
            return bad(&format!(
                "trial lengths must be more than 0 and at most {} s",
                robot::MAX_DURATION
            ));
        }
    }
    Ok(())
}

/// Runs the whole protocol of `seed` in its directory, continuing whatever is there: phase 1,
/// the pick (the main job's: the balanced non-snake), phase 2, the artifact, the two searches
/// and chases. On an error the seed's `failed.txt` says what it was; a seed another sweep is
/// running is refused ([`crate::store::SEED_LOCK_FILE`]) and its `failed.txt` left as it is.
pub fn run_seed(sweep: &Sweep, seed: u64, opts: RunOptions) -> Result<()> {
    let dir = sweep.seed_dir(seed);
    // Another sweep running this seed: leave its run and its record alone (issue 45, defect 2).
    let _lock = crate::store::RunLock::acquire_file(&dir, crate::store::SEED_LOCK_FILE)?;
    let failed = RunDir::new(&dir).failed();
    let _ = std::fs::remove_file(&failed);
    let result = protocol(sweep, seed, &dir, opts);
    if let Err(e) = &result {
        let _ = std::fs::create_dir_all(&dir);
        let _ = write_atomic(&failed, &format!("{e}\n"));
    }
    result
}

/// Removes the `failed.txt` of a done seed that no sweep is running: an attempt the seed's
/// finished run has outlived (a build before `seed.lock` could leave one in a seed another
/// sweep finished, and `sweep status` said FAILED for ever).
fn clear_stale_failure(sweep: &Sweep, seed: u64) {
    let dir = sweep.seed_dir(seed);
    let failed = RunDir::new(&dir).failed();
    if sweep.done(seed)
        && failed.exists()
        && let Ok(_lock) = crate::store::RunLock::acquire_file(&dir, crate::store::SEED_LOCK_FILE)
    {
        let _ = std::fs::remove_file(&failed);
    }
}

fn protocol(sweep: &Sweep, seed: u64, dir: &Path, opts: RunOptions) -> Result<()> {
    let params = ExperimentParams {
        seed,
        ..sweep.params.clone()
    };
    let run_dir = RunDir::new(dir);
    // A seed's directory may have been put there (a checkpoint carried from elsewhere).
    if run_dir.has_run() && RunStore::open(dir)?.params()? != params {
        return Err(Sweep::err(
            dir,
            format!(
                "it holds a run of other parameters than the sweep's for seed {seed} ({}); \
                 move it away",
                sweep.dir.join(PARAMS_FILE).display()
            ),
        ));
    }
    crate::protocol::run(&run_dir, Some(&params), &sweep.spec.trials(), opts)?;
    Ok(())
}

/// Where a seed stands.
#[derive(Debug, Clone, PartialEq)]
pub enum Stage {
    /// No run database yet.
    NotStarted,
    /// Phase 1; `generation` is the last one stored.
    Evolve {
        /// Last stored generation.
        generation: Option<u32>,
        /// The phase's last generation.
        of: u32,
    },
    /// Phase 2 of `task`.
    Learn {
        /// The task being learned.
        task: Task,
        /// Last stored generation.
        generation: Option<u32>,
        /// The phase's last generation.
        of: u32,
    },
    /// A search and chase, the artifact written.
    Chase(Targets),
    /// The run's report, every search and chase done.
    Report,
    /// Every step done.
    Done,
    /// Its files cannot be read (the error).
    Unreadable(String),
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let g = |g: &Option<u32>| g.map_or("-".to_string(), |g| g.to_string());
        match self {
            Stage::NotStarted => write!(f, "not started"),
            Stage::Evolve { generation, of } => write!(f, "phase 1, generation {}/{of}", g(generation)),
            Stage::Learn { task, generation, of } => {
                write!(f, "phase 2 {}, generation {}/{of}", task.name(), g(generation))
            }
            Stage::Chase(Targets::One) => write!(f, "search and chase, one target"),
            Stage::Chase(Targets::Two) => write!(f, "search and chase, two targets"),
            Stage::Report => write!(f, "report"),
            Stage::Done => write!(f, "done"),
            Stage::Unreadable(e) => write!(f, "unreadable: {e}"),
        }
    }
}

/// One seed's state: its stage, the time left by its rate so far, its last error, and what
/// Slurm says of its array task.
#[derive(Debug, Clone)]
pub struct SeedStatus {
    /// The seed.
    pub seed: u64,
    /// Where it stands.
    pub stage: Stage,
    /// Seconds of phases 1 and 2 left: each phase's evaluations to come at that phase's
    /// rate so far, or, for a phase not begun, at that phase's rate over the sweep's done
    /// seeds whose run databases are there, else at the rate of all the seed's generations
    /// so far (the searches and chases not counted); `None` for a done seed.
    pub eta: Option<f64>,
    /// The error its last run ended with (`failed.txt`).
    pub failed: Option<String>,
    /// The state of its newest Slurm array task, where `sacct` or `squeue` answered.
    pub slurm: Option<String>,
}

/// The stage of `seed` and its phases' efforts (phase 1, then each task of phase 2): none
/// begun for a seed not started, none at all for a done seed whose database is gone or
/// cannot be read.
fn stage(sweep: &Sweep, seed: u64) -> Result<(Stage, Vec<Effort>)> {
    read_stage(sweep, seed).or_else(|e| match sweep.done(seed) {
        true => Ok((Stage::Done, Vec::new())),
        false => Err(e),
    })
}

/// [`stage`], failing where the run database cannot be read.
fn read_stage(sweep: &Sweep, seed: u64) -> Result<(Stage, Vec<Effort>)> {
    let dir = sweep.seed_dir(seed);
    let done = sweep.done(seed);
    let planned =
        |s: &crate::params::PhaseParams| (s.population + s.generations as usize * s.offspring) as u64;
    if !dir.join(DB_FILE).is_file() {
        if done {
            return Ok((Stage::Done, Vec::new()));
        }
        let p = &sweep.params;
        let phases = std::iter::once(&p.evolve).chain(p.learn.tasks.iter().map(|_| &p.learn));
        let fresh = phases.map(|phase| Effort {
            planned: planned(phase),
            evaluations: 0,
            seconds: 0.0,
        });
        return Ok((Stage::NotStarted, fresh.collect()));
    }
    let store = RunStore::open(&dir)?;
    let p = store.params()?;
    let (evaluations, seconds) = store.effort(&PhaseName::Evolve)?;
    let mut phases = vec![Effort {
        planned: planned(&p.evolve),
        evaluations,
        seconds,
    }];
    let picks = store.learn_picks()?;
    let mut stage = None;
    let last = store.last_generation(&PhaseName::Evolve)?;
    if last.is_none_or(|g| g < p.evolve.generations) {
        stage = Some(Stage::Evolve {
            generation: last,
            of: p.evolve.generations,
        });
    }
    for task in &p.learn.tasks {
        let (evaluations, seconds, last) = match picks.first() {
            Some(&pick) => {
                let phase = PhaseName::Learn {
                    pick,
                    task: task.clone(),
                };
                let (evaluations, seconds) = store.effort(&phase)?;
                (evaluations, seconds, store.last_generation(&phase)?)
            }
            None => (0, 0.0, None),
        };
        phases.push(Effort {
            planned: planned(&p.learn),
            evaluations,
            seconds,
        });
        if stage.is_none() && last.is_none_or(|g| g < p.learn.generations) {
            stage = Some(Stage::Learn {
                task: task.clone(),
                generation: last,
                of: p.learn.generations,
            });
        }
    }
    let stage = match stage {
        _ if done => Stage::Done,
        Some(stage) => stage,
        None => {
            let run = RunDir::new(dir);
            match Targets::ALL.into_iter().find(|t| !run.chase(*t).is_file()) {
                Some(targets) => Stage::Chase(targets),
                None => Stage::Report,
            }
        }
    };
    Ok((stage, phases))
}

/// Each phase's seconds per evaluation over `done`, the efforts of the sweep's done seeds
/// whose run databases are there (the seeds that went before, under the same parameters
/// and threads).
fn done_rates(done: &[&[Effort]]) -> Vec<Option<f64>> {
    let phases = done.iter().map(|p| p.len()).max().unwrap_or(0);
    (0..phases)
        .map(|i| {
            let (e, s) = done
                .iter()
                .filter_map(|p| p.get(i))
                .fold((0, 0.0), |(e, s), p| (e + p.evaluations, s + p.seconds));
            (e > 0).then(|| s / e as f64)
        })
        .collect()
}

/// The seconds a seed has left ([`seconds_left`] at the done seeds' `rates`); `None` once
/// it is done.
fn eta(stage: &Stage, phases: &[Effort], rates: &[Option<f64>]) -> Option<f64> {
    if *stage == Stage::Done {
        return None;
    }
    seconds_left(phases, rates)
}

/// One phase's evaluations: planned, done, and the seconds the done ones took.
#[derive(Debug)]
struct Effort {
    planned: u64,
    evaluations: u64,
    seconds: f64,
}

/// The seconds `phases` have left: each phase's evaluations to come at its own rate so far
/// (a follow task, scored twice, costs about twice a rotate task's), or, where it has none,
/// at `rates[i]` (the same phase's rate in the seeds done before) or else at the rate of all
/// the phases' evaluations so far; `None` where some phase has no rate at all, or there are
/// no phases (a seed that could not be read).
fn seconds_left(phases: &[Effort], rates: &[Option<f64>]) -> Option<f64> {
    let (done, seconds) = phases
        .iter()
        .fold((0, 0.0), |(e, s), p| (e + p.evaluations, s + p.seconds));
    let mean = (done > 0).then(|| seconds / done as f64);
    let left = |(i, p): (usize, &Effort)| {
        let rate = if p.evaluations > 0 {
            Some(p.seconds / p.evaluations as f64)
        } else {
            rates.get(i).copied().flatten().or(mean)
        };
        rate.map(|r| r * p.planned.saturating_sub(p.evaluations) as f64)
    };
    if phases.is_empty() {
        return None;
    }
    phases.iter().enumerate().map(left).sum()
}

/// Every seed's state, with Slurm's word on the jobs submitted from the directory.
pub fn status(sweep: &Sweep) -> Result<Vec<SeedStatus>> {
    let slurm = slurm_states(&sweep.dir);
    let seeds = &sweep.spec.seeds.0;
    let stages: Vec<(Stage, Vec<Effort>)> = seeds
        .iter()
        .map(|&seed| stage(sweep, seed).unwrap_or_else(|e| (Stage::Unreadable(e.to_string()), Vec::new())))
        .collect();
    let done: Vec<&[Effort]> = stages
        .iter()
        .filter(|(stage, _)| *stage == Stage::Done)
        .map(|(_, phases)| phases.as_slice())
        .collect();
    let rates = done_rates(&done);
    seeds
        .iter()
        .zip(&stages)
        .map(|(&seed, (stage, phases))| {
            let eta = eta(stage, phases, &rates);
            let stage = stage.clone();
            let failed = std::fs::read_to_string(RunDir::new(sweep.seed_dir(seed)).failed())
                .ok()
                .map(|s| s.trim().to_string());
            Ok(SeedStatus {
                seed,
                stage,
                eta,
                failed,
                slurm: slurm.get(&seed).cloned(),
            })
        })
        .collect::<Result<_>>()
}

/// The status as lines for a person: one per seed, then where to look for failures.
pub fn status_lines(sweep: &Sweep, seeds: &[SeedStatus]) -> Vec<String> {
    let mut lines = Vec::new();
    for s in seeds {
        let mut line = format!("seed {:>3}  {}", s.seed, s.stage);
        if let Some(eta) = s.eta {
            line += &format!(", ETA {}", crate::progress::human(eta));
        }
        if let Some(state) = &s.slurm {
            line += &format!("  [slurm: {state}]");
        }
        if let Some(e) = &s.failed {
            line += &format!("  FAILED: {e}");
        }
        let task_failed = s.slurm.as_deref().is_some_and(|st| {
            !matches!(
                st,
                "PENDING" | "RUNNING" | "COMPLETED" | "REQUEUED" | "COMPLETING"
            )
        });
        if (s.failed.is_some() || task_failed) && sweep.log(s.seed).is_file() {
            line += &format!(" (log {})", sweep.log(s.seed).display());
        }
        lines.push(line);
    }
    let done = seeds.iter().filter(|s| s.stage == Stage::Done).count();
    let mut last = format!("{done} of {} seeds done", seeds.len());
    let open = seeds.iter().filter(|s| s.stage != Stage::Done);
    if let Some(left) = open.map(|s| s.eta).sum::<Option<f64>>()
        && done < seeds.len()
    {
        last += &format!(
            "; the rest need about {} of phases 1 and 2, one seed after another",
            crate::progress::human(left)
        );
    }
    lines.push(last);
    lines
}

/// What a sweep run on this machine reports as it goes ([`run_local`]); its `Display` is the
/// line `trainer sweep` prints.
#[derive(Debug, Clone, PartialEq)]
pub enum SweepEvent {
    /// Every seed of the sweep in `dir` is done: nothing to run.
    AllDone {
        /// The sweep directory.
        dir: PathBuf,
    },
    /// The seeds about to run, how many at once, and each one's threads.
    Plan {
        /// The sweep directory.
        dir: PathBuf,
        /// The unfinished seeds.
        seeds: Seeds,
        /// Seeds at once.
        jobs: usize,
        /// Threads per seed.
        threads: usize,
    },
    /// A seed moved on to `stage`; `eta`: seconds left in it, when known.
    Stage {
        /// The seed.
        seed: u64,
        /// Where it is now.
        stage: Stage,
        /// Seconds left in the stage.
        eta: Option<f64>,
    },
    /// A seed is done, after `seconds` here.
    Done {
        /// The seed.
        seed: u64,
        /// Wall seconds it took in this run.
        seconds: f64,
    },
    /// A seed failed.
    Failed {
        /// The seed.
        seed: u64,
        /// Its error.
        error: String,
    },
}

impl fmt::Display for SweepEvent {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SweepEvent::AllDone { dir } => write!(f, "every seed of {} is done", dir.display()),
            SweepEvent::Plan {
                dir,
                seeds,
                jobs,
                threads,
            } => write!(
                f,
                "{}: {} seeds to run ({seeds}), {jobs} at a time, {threads} threads each",
                dir.display(),
                seeds.0.len()
            ),
            SweepEvent::Stage { seed, stage, eta } => {
                let eta = eta.map_or(String::new(), |e| format!(", ETA {}", crate::progress::human(e)));
                write!(f, "seed {seed:>3}  {stage}{eta}")
            }
            SweepEvent::Done { seed, seconds } => {
                write!(f, "seed {seed:>3}  done in {}", crate::progress::human(*seconds))
            }
            SweepEvent::Failed { seed, error } => write!(f, "seed {seed:>3}  FAILED: {error}"),
        }
    }
}

/// Runs every unfinished seed on this machine, `jobs` at a time, the `threads` (0: every
/// core) divided between them, telling `on` of each seed's moves (none told: no monitoring).
/// Every seed is tried; the error names those that failed.
pub fn run_local(
    sweep: &Sweep,
    jobs: usize,
    threads: usize,
    on: Option<&(dyn Fn(&SweepEvent) + Sync)>,
) -> Result<()> {
    let tell = |e: SweepEvent| {
        if let Some(on) = on {
            on(&e)
        }
    };
    let pending = pending_seeds(sweep);
    if pending.is_empty() {
        tell(SweepEvent::AllDone {
            dir: sweep.dir.clone(),
        });
        return Ok(());
    }
    let cores = match threads {
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
        n => n,
    };
    let jobs = jobs.clamp(1, pending.len());
    let per_seed = (cores / jobs).max(1);
    tell(SweepEvent::Plan {
        dir: sweep.dir.clone(),
        seeds: Seeds(pending.clone()),
        jobs,
        threads: per_seed,
    });
    let (next, finished) = (AtomicUsize::new(0), AtomicUsize::new(0));
    let failures = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            scope.spawn(|| {
                while let Some(&seed) = pending.get(next.fetch_add(1, Ordering::SeqCst)) {
                    let t0 = Instant::now();
                    match run_seed(sweep, seed, RunOptions::silent(per_seed)) {
                        Ok(()) => tell(SweepEvent::Done {
                            seed,
                            seconds: t0.elapsed().as_secs_f64(),
                        }),
                        Err(e) => {
                            tell(SweepEvent::Failed {
                                seed,
                                error: e.to_string(),
                            });
                            failures.lock().expect("no panics hold it").push(seed);
                        }
                    }
                }
                finished.fetch_add(1, Ordering::SeqCst);
            });
        }
        if let Some(on) = on {
            scope.spawn(|| monitor(sweep, &pending, on, || finished.load(Ordering::SeqCst) == jobs));
        }
    });
    let failed = failures.into_inner().expect("no panics hold it");
    match failed.is_empty() {
        true => Ok(()),
        false => Err(failures_error(sweep, failed, pending.len())),
    }
}

/// The seeds of `sweep` not yet done, each cleared first of a failure its finished run outlived.
fn pending_seeds(sweep: &Sweep) -> Vec<u64> {
    let seeds = &sweep.spec.seeds.0;
    seeds.iter().for_each(|&s| clear_stale_failure(sweep, s));
    seeds.iter().copied().filter(|&s| !sweep.done(s)).collect()
}

/// The error that names the `failed` seeds (of `tried`) and the files holding their errors.
fn failures_error(sweep: &Sweep, mut failed: Vec<u64>, tried: usize) -> TrainerError {
    failed.sort_unstable();
    let files: Vec<String> = failed
        .iter()
        .map(|&s| RunDir::new(sweep.seed_dir(s)).failed().display().to_string())
        .collect();
    Sweep::err(
        &sweep.dir,
        format!(
            "{} of {tried} seeds failed: {} (their errors: {})",
            failed.len(),
            Seeds(failed),
            files.join(", ")
        ),
    )
}

/// Tells `on` of a seed's stage whenever it changes, until `over`.
fn monitor(sweep: &Sweep, seeds: &[u64], on: &(dyn Fn(&SweepEvent) + Sync), over: impl Fn() -> bool) {
    let mut shown: BTreeMap<u64, Stage> = BTreeMap::new();
    let mut done: BTreeMap<u64, Vec<Effort>> = BTreeMap::new();
    while !over() {
        for &seed in seeds {
            let Ok((now, phases)) = stage(sweep, seed) else {
                continue;
            };
            if matches!(now, Stage::NotStarted | Stage::Done) || shown.get(&seed) == Some(&now) {
                continue;
            }
            for &s in &sweep.spec.seeds.0 {
                if sweep.done(s) && !done.contains_key(&s) {
                    done.extend(stage(sweep, s).ok().map(|(_, phases)| (s, phases)));
                }
            }
            let before: Vec<&[Effort]> = done.values().map(Vec::as_slice).collect();
            let eta = eta(&now, &phases, &done_rates(&before));
            shown.insert(seed, now.clone());
            on(&SweepEvent::Stage {
                seed,
                stage: now,
                eta,
            });
        }
        for _ in 0..20 {
            if over() {
                break;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }
}

/// How the Slurm job array is asked for (`sbatch` options).
#[derive(Debug, Clone, Default)]
pub struct SlurmOptions {
    /// `--partition`.
    pub partition: Option<String>,
    /// `--account`.
    pub account: Option<String>,
    /// `--time` (Slurm's formats: `MM`, `HH:MM:SS`, `D-HH`, ...).
    pub time: Option<String>,
    /// `--cpus-per-task`: each task's threads.
    pub cpus_per_task: u32,
    /// At most this many tasks at once (`--array=...%N`).
    pub throttle: Option<u32>,
}

/// Quotes `s` for a POSIX shell.
fn sh_quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', r"'\''"))
}

/// The batch script of a job array over `seeds` running `trainer` (absolute paths).
pub fn sbatch_script(sweep_dir: &Path, trainer: &Path, seeds: &Seeds, opts: &SlurmOptions) -> String {
    let mut array = seeds.to_string();
    if let Some(n) = opts.throttle {
        array += &format!("%{n}");
    }
    // `%2a`: the index zero-padded to two digits, as the seed directories are named.
    let logs = sweep_dir.join("logs").join("seed-%2a.log");
    let mut s = String::from("#!/bin/bash\n");
    s += "# multibrain seed sweep: one array task per seed (the array index is the seed).\n";
    s += "# A task resumes whatever its seed directory holds, so a requeued or preempted task\n";
    s += "# continues where it stopped and ends as if it had run through.\n";
    s += "#SBATCH --job-name=multibrain-sweep\n";
    s += &format!("#SBATCH --array={array}\n");
    s += &format!("#SBATCH --cpus-per-task={}\n", opts.cpus_per_task.max(1));
    s += "#SBATCH --requeue\n#SBATCH --open-mode=append\n";
    s += &format!("#SBATCH --output={}\n", logs.display());
    for (key, value) in [
        ("partition", &opts.partition),
        ("account", &opts.account),
        ("time", &opts.time),
    ] {
        if let Some(v) = value {
            s += &format!("#SBATCH --{key}={v}\n");
        }
    }
    s += "set -eu\n";
    s += &format!(
        "exec {} sweep task {} --seed \"$SLURM_ARRAY_TASK_ID\" --threads \"${{SLURM_CPUS_PER_TASK:-1}}\"\n",
        sh_quote(&trainer.display().to_string()),
        sh_quote(&sweep_dir.display().to_string())
    );
    s
}

/// Submits the unfinished seeds as a Slurm job array (`sbatch`), with `trainer` as the
/// program each task runs; returns the job id, or `None` when every seed is done.
pub fn submit(sweep: &Sweep, trainer: &Path, opts: &SlurmOptions) -> Result<Option<String>> {
    let pending = Seeds(
        sweep
            .spec
            .seeds
            .0
            .iter()
            .copied()
            .filter(|&s| !sweep.done(s))
            .collect(),
    );
    if pending.0.is_empty() {
        return Ok(None);
    }
    if let Some(&big) = pending.0.iter().find(|&&s| s > MAX_ARRAY_SEED) {
        return Err(TrainerError::Slurm(format!(
            "seed {big} cannot be an array index (the index is the seed; Slurm's default MaxArraySize allows 0 to {MAX_ARRAY_SEED})"
        )));
    }
    let dir = std::fs::canonicalize(&sweep.dir).map_err(|e| TrainerError::Io {
        what: format!("cannot resolve {}", sweep.dir.display()),
        source: e,
    })?;
    if dir.display().to_string().contains(char::is_whitespace) {
        return Err(TrainerError::Slurm(format!(
            "{} has white space in its path, which `#SBATCH --output` cannot carry; choose another --out",
            dir.display()
        )));
    }
    let trainer = std::fs::canonicalize(trainer).map_err(|e| TrainerError::Io {
        what: format!("cannot resolve the trainer program {}", trainer.display()),
        source: e,
    })?;
    let io = |what: String| move |e| TrainerError::Io { what, source: e };
    std::fs::create_dir_all(dir.join("logs")).map_err(io(format!("cannot create {}/logs", dir.display())))?;
    let script = dir.join(SBATCH_FILE);
    write_atomic(&script, &sbatch_script(&dir, &trainer, &pending, opts))?;
    let out = Command::new("sbatch")
        .arg("--parsable")
        .arg(&script)
        .output()
        .map_err(|e| {
            TrainerError::Slurm(if e.kind() == std::io::ErrorKind::NotFound {
                "`sbatch` is not on PATH: install Slurm's client tools, or run the sweep on this machine without --slurm".into()
            } else {
                format!("cannot run sbatch: {e}")
            })
        })?;
    if !out.status.success() {
        return Err(TrainerError::Slurm(format!(
            "sbatch refused {} ({}): {}",
            script.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        )));
    }
    let stdout = String::from_utf8_lossy(&out.stdout);
    let id = stdout.trim().split(';').next().unwrap_or("").to_string();
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
        return Err(TrainerError::Slurm(format!(
            "sbatch answered {stdout:?}, not a job id"
        )));
    }
    let jobs = dir.join(JOBS_FILE);
    let mut text = std::fs::read_to_string(&jobs).unwrap_or_default();
    text += &format!("{id} {pending}\n");
    write_atomic(&jobs, &text)?;
    Ok(Some(id))
}

/// The newest Slurm state of each seed's array task, from `sacct` and then `squeue` (which
/// knows running and pending tasks where accounting is off); empty where neither answers.
fn slurm_states(dir: &Path) -> BTreeMap<u64, String> {
    let mut states = BTreeMap::new();
    let Ok(text) = std::fs::read_to_string(dir.join(JOBS_FILE)) else {
        return states;
    };
    let ids: Vec<&str> = text.lines().filter_map(|l| l.split_whitespace().next()).collect();
    if ids.is_empty() {
        return states;
    }
    let list = ids.join(",");
    let queries: [(&str, Vec<&str>); 2] = [
        ("sacct", vec!["-n", "-P", "-X", "-o", "JobID,State", "-j", &list]),
        ("squeue", vec!["-h", "-r", "-o", "%i|%T", "-j", &list]),
    ];
    for (program, args) in queries {
        let Ok(out) = Command::new(program).args(&args).output() else {
            continue;
        };
        if !out.status.success() {
            continue;
        }
        // Jobs in submission order, so a newer job's task overrides an older one's.
        let text = String::from_utf8_lossy(&out.stdout);
        let mut rows: Vec<(usize, u64, String)> = text
            .lines()
            .filter_map(|line| {
                let (job, state) = line.split_once('|')?;
                let (id, index) = job.trim().split_once('_')?;
                let order = ids.iter().position(|&i| i == id)?;
                let state = state.split_whitespace().next()?.to_string();
                Some((order, index.parse().ok()?, state))
            })
            .collect();
        rows.sort_by_key(|r| r.0);
        for (_, seed, state) in rows {
            states.insert(seed, state);
        }
    }
    states
}

/// The run directories behind `dirs` that an archive takes: a sweep directory stands for its
/// done seeds' runs (a seed still running would be archived half way); also returns the
/// started seeds' runs it left out. A run named itself is taken as it is.
pub fn expand_done_runs(dirs: &[PathBuf]) -> Result<(Vec<PathBuf>, Vec<PathBuf>)> {
    let (mut done, mut left) = (Vec::new(), Vec::new());
    for d in dirs {
        if !Sweep::is_sweep(d) {
            done.push(d.clone());
            continue;
        }
        let sweep = Sweep::open(d)?;
        let before = done.len();
        for &seed in &sweep.spec.seeds.0 {
            let run = sweep.seed_dir(seed);
            if sweep.done(seed) {
                done.push(run);
            } else if run.join(DB_FILE).is_file() {
                left.push(run);
            }
        }
        if done.len() == before {
            return Err(Sweep::err(d, "no seed of this sweep is done yet"));
        }
    }
    Ok((done, left))
}

/// The run directories behind `dirs`: a sweep directory stands for its seeds' runs.
pub fn expand_runs(dirs: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut runs = Vec::new();
    for d in dirs {
        if Sweep::is_sweep(d) {
            let sweep = Sweep::open(d)?;
            let mine = sweep.runs();
            if mine.is_empty() {
                return Err(Sweep::err(d, "no seed of this sweep has started yet"));
            }
            runs.extend(mine);
        } else {
            runs.push(d.clone());
        }
    }
    Ok(runs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_time_left_takes_each_phase_at_its_own_rate() {
        let e = |planned, evaluations, seconds| Effort {
            planned,
            evaluations,
            seconds,
        };
        let left = |phases: &[Effort]| seconds_left(phases, &[]);
        assert_eq!(left(&[e(100, 0, 0.0), e(50, 0, 0.0)]), None);
        // Phase 1 done at 0.2 s an evaluation, the rotate task done at 0.1 s, the follow
        // task 40 of 100 in at 0.5 s: 60 x 0.5 s left.
        let phases = [e(200, 200, 40.0), e(100, 100, 10.0), e(100, 40, 20.0)];
        assert!((left(&phases).unwrap() - 30.0).abs() < 1e-9);
        // Phase 1 half done at 0.2 s (20 s for 100), the tasks not begun: the 300
        // evaluations left at 0.2 s each.
        let phases = [e(200, 100, 20.0), e(100, 0, 0.0), e(100, 0, 0.0)];
        assert!((left(&phases).unwrap() - 60.0).abs() < 1e-9);
        // The rotate task 50 of 100 in at 0.1 s beside phase 1's 200 in 40 s: the mean rate
        // (45 s / 250) for the follow task, 0.1 s for the rest of rotate.
        let phases = [e(200, 200, 40.0), e(100, 50, 5.0), e(100, 0, 0.0)];
        assert!((left(&phases).unwrap() - (5.0 + 100.0 * 0.18)).abs() < 1e-9);
    }

    #[test]
    fn a_phase_not_begun_takes_the_rate_of_the_seeds_done_before() {
        let e = |planned, evaluations, seconds| Effort {
            planned,
            evaluations,
            seconds,
        };
        // Two done seeds: phase 1 at 0.2 s an evaluation (40 s and 60 s for 200 each, so
        // 100 s / 400), rotate at 0.1 s, follow at 0.3 s (30 s, then 30 s for 100 each).
        let done = |p1, follow| vec![e(200, 200, p1), e(100, 100, 10.0), e(100, 100, follow)];
        let seeds = [done(40.0, 30.0), done(60.0, 30.0)];
        let seeds: Vec<&[Effort]> = seeds.iter().map(Vec::as_slice).collect();
        let rates = done_rates(&seeds);
        assert_eq!(rates.len(), 3);
        for (rate, want) in rates.iter().zip([0.25, 0.1, 0.3]) {
            assert!((rate.unwrap() - want).abs() < 1e-12, "{rates:?}");
        }
        // Phase 1 half in at 0.5 s (a slower machine): its 100 left at its own 0.5 s, the
        // tasks at the done seeds' 0.1 and 0.3 s: 50 + 10 + 30 s.
        let running = [e(200, 100, 50.0), e(100, 0, 0.0), e(100, 0, 0.0)];
        let stage = Stage::Evolve {
            generation: Some(1),
            of: 2,
        };
        assert!((eta(&stage, &running, &rates).unwrap() - 90.0).abs() < 1e-9);
        // A seed not started: the whole plan (200 of phase 1, 100 each task) at the done
        // seeds' rates, 50 + 10 + 30 s.
        let fresh = [e(200, 0, 0.0), e(100, 0, 0.0), e(100, 0, 0.0)];
        let eta_new = eta(&Stage::NotStarted, &fresh, &rates).unwrap();
        assert!((eta_new - 90.0).abs() < 1e-9);
        // No seed done: nothing to go by before the first evaluation.
        assert_eq!(eta(&Stage::NotStarted, &fresh, &[]), None);
        assert_eq!(eta(&Stage::Done, seeds[0], &rates), None);
    }

    #[test]
    fn seed_lists_parse_and_print_as_ranges() {
        let s: Seeds = "3, 1-2,10,7-9".parse().unwrap();
        assert_eq!(s.0, vec![1, 2, 3, 7, 8, 9, 10]);
        assert_eq!(s.to_string(), "1-3,7-10");
        assert_eq!("5".parse::<Seeds>().unwrap().to_string(), "5");
        assert_eq!("1,3,5".parse::<Seeds>().unwrap().to_string(), "1,3,5");
        assert!("3-1".parse::<Seeds>().is_err());
        assert!("a".parse::<Seeds>().is_err());
        assert!("1-".parse::<Seeds>().is_err());
    }

    #[test]
    fn the_batch_script_maps_array_index_to_seed_and_quotes_paths() {
        let opts = SlurmOptions {
            partition: Some("long".into()),
            account: None,
            time: Some("12:00:00".into()),
            cpus_per_task: 4,
            throttle: Some(8),
        };
        let s = sbatch_script(
            Path::new("/data/it's/sweep"),
            Path::new("/opt/trainer"),
            &"1-30".parse().unwrap(),
            &opts,
        );
        assert!(s.contains("#SBATCH --array=1-30%8\n"));
        assert!(s.contains("#SBATCH --cpus-per-task=4\n"));
        assert!(s.contains("#SBATCH --requeue\n"));
        assert!(s.contains("#SBATCH --partition=long\n"));
        assert!(s.contains("#SBATCH --time=12:00:00\n"));
        assert!(!s.contains("--account"));
        assert!(s.contains("#SBATCH --output=/data/it's/sweep/logs/seed-%2a.log\n"));
        assert!(s.contains(
            r#"exec '/opt/trainer' sweep task '/data/it'\''s/sweep' --seed "$SLURM_ARRAY_TASK_ID""#
        ));
    }
}
