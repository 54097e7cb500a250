//! `trainer sweep`: run or submit a sweep, one seed of it, or its status.

use crate::Cx;
use clap::Subcommand;
use std::path::PathBuf;
use trainer::params::ExperimentParams;
use trainer::run::RunOptions;
use trainer::sweep::{Request, Sweep, SweepEvent};
use trainer::{Result, TrainerError};

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    action: Option<Action>,
    #[command(flatten)]
    args: SweepArgs,
}

#[derive(clap::Args)]
struct SweepArgs {
    /// Experiment parameters of every seed (YAML). Default: the quick preset; a sweep that
    /// exists keeps its own.
    #[arg(long)]
    params: Option<PathBuf>,
    /// Seeds: `1-30`, `1,4,9`, `1-3,10` (added to those of a sweep that exists).
    #[arg(long)]
    seeds: Option<trainer::sweep::Seeds>,
    /// The sweep directory (one run directory per seed, `seed-NN/`).
    #[arg(long, default_value = "runs/sweep")]
    out: PathBuf,
    /// Trials of each search and chase [new sweeps: 30].
    #[arg(long)]
    trials: Option<usize>,
    /// Longest one-target trial, simulated seconds [new sweeps: 300].
    #[arg(long)]
    seconds_one: Option<f64>,
    /// Longest two-target trial, simulated seconds [new sweeps: 400].
    #[arg(long)]
    seconds_two: Option<f64>,
    /// Seeds run at once on this machine.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Threads in all, divided between the jobs (default: one per core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Submit a Slurm job array (one task per unfinished seed) instead of running here.
    #[arg(long)]
    slurm: bool,
    /// Slurm partition.
    #[arg(long, requires = "slurm")]
    partition: Option<String>,
    /// Slurm account.
    #[arg(long, requires = "slurm")]
    account: Option<String>,
    /// Slurm time limit per task (`HH:MM:SS`, `D-HH`, ...).
    #[arg(long, requires = "slurm")]
    time: Option<String>,
    /// CPUs per array task (its threads).
    #[arg(long, default_value_t = 1, requires = "slurm")]
    cpus_per_task: u32,
    /// At most this many array tasks at once.
    #[arg(long, requires = "slurm")]
    throttle: Option<u32>,
}

#[derive(Subcommand)]
enum Action {
    /// Each seed's phase, generation and state, and Slurm's word on its task.
    Status {
        /// The sweep directory.
        dir: PathBuf,
    },
    /// One seed of a sweep, continuing whatever its directory holds (what each Slurm array
    /// task runs).
    Task {
        /// The sweep directory.
        dir: PathBuf,
        /// The seed.
        #[arg(long)]
        seed: u64,
        /// Threads (default: one per core).
        #[arg(long, default_value_t = 0)]
        threads: usize,
    },
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    match a.action {
        Some(Action::Status { dir }) => {
            let sweep = Sweep::open(&dir)?;
            for line in trainer::sweep::status_lines(&sweep, &trainer::sweep::status(&sweep)?) {
                trainer::say!("{line}");
            }
            Ok(())
        }
        Some(Action::Task { dir, seed, threads }) => {
            let sweep = Sweep::open(&dir)?;
            if !sweep.spec.seeds.0.contains(&seed) {
                return Err(TrainerError::Sweep {
                    dir: dir.display().to_string(),
                    problem: format!("seed {seed} is not one of its seeds ({})", sweep.spec.seeds),
                });
            }
            let opts = RunOptions {
                threads,
                progress: cx.progress,
            };
            trainer::sweep::run_seed(&sweep, seed, opts)?;
            if !cx.quiet {
                trainer::say!("seed {seed} done: {}", sweep.seed_dir(seed).display());
            }
            Ok(())
        }
        None => local_or_slurm(a.args, cx.quiet),
    }
}

/// `trainer sweep` itself: the sweep prepared, then run here or submitted to Slurm.
fn local_or_slurm(args: SweepArgs, quiet: bool) -> Result<()> {
    let request = Request {
        params: args.params.as_deref().map(ExperimentParams::load).transpose()?,
        seeds: args.seeds.clone(),
        trials: args.trials,
        seconds_one: args.seconds_one,
        seconds_two: args.seconds_two,
    };
    let sweep = Sweep::prepare(&args.out, request)?;
    if args.slurm {
        return submit(&sweep, args);
    }
    let print = |e: &SweepEvent| match e {
        SweepEvent::Failed { .. } => eprintln!("{e}"),
        _ => trainer::say!("{e}"),
    };
    let on: Option<&(dyn Fn(&SweepEvent) + Sync)> = if quiet { None } else { Some(&print) };
    trainer::sweep::run_local(&sweep, args.jobs, args.threads, on)
}

/// `trainer sweep --slurm`: the job array of the unfinished seeds.
fn submit(sweep: &Sweep, args: SweepArgs) -> Result<()> {
    let opts = trainer::sweep::SlurmOptions {
        partition: args.partition,
        account: args.account,
        time: args.time,
        cpus_per_task: args.cpus_per_task,
        throttle: args.throttle,
    };
    let me = std::env::current_exe().map_err(|e| TrainerError::Io {
        what: "cannot find this program's path for the batch script".into(),
        source: e,
    })?;
    match trainer::sweep::submit(sweep, &me, &opts)? {
        Some(id) => trainer::say!(
            "submitted job {id}: {} (logs in {}/logs); `trainer sweep status {}` follows it",
            sweep.dir.join(trainer::sweep::SBATCH_FILE).display(),
            sweep.dir.display(),
            sweep.dir.display()
        ),
        None => trainer::say!("every seed of {} is done: nothing to submit", sweep.dir.display()),
    }
    Ok(())
}
