//! `trainer`: evolve modular robots for several tasks (phase 1), learn one brain per task
//! (phase 2), and export the robot for the ROS node. See the README for a tour, docs/guide/trainer.md for every command.

use clap::{Parser, Subcommand};
use robot::prelude::*;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use trainer::chase::ChaseParams;
use trainer::inspect::{FrontTable, Pick, export, population};
use trainer::params::ExperimentParams;
use trainer::phase::PhaseName;
use trainer::progress::{Progress, Silent, Terminal};
use trainer::run::{RunOptions, body_of};
use trainer::store::RunStore;
use trainer::{PickError, Result, TrainerError};

#[derive(Parser)]
#[command(
    name = "trainer",
    version,
    about = "Evolve modular robots, body and brain, for several tasks at once"
)]
struct Cli {
    /// No progress bar and no per-generation lines (for scripts).
    #[arg(long, global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Phase 1: evolve bodies and brains for both objectives (NSGA-II) into a new run directory.
    Run {
        /// Experiment parameters (YAML; presets in params/). Default: the quick preset.
        #[arg(long)]
        params: Option<PathBuf>,
        /// Run directory to create (must not hold a run already).
        #[arg(long)]
        out: PathBuf,
        /// Override the parameter file's seed.
        #[arg(long)]
        seed: Option<u64>,
        /// Evaluation threads (default: one per core). Results do not depend on it.
        #[arg(long, default_value_t = 0)]
        threads: usize,
    },
    /// Continue an interrupted run exactly where it stopped (phase 1 or phase 2).
    Resume {
        /// The run directory.
        dir: PathBuf,
        /// Evaluation threads (default: one per core).
        #[arg(long, default_value_t = 0)]
        threads: usize,
    },
    /// Copy a run without its phase-2 follow tasks, under parameters that differ only in what
    /// the follow task alone reads (evaluation.sight, chase_target, follow_alone), so that
    /// `resume` learns only the follow brains: a fresh run of those parameters, minus the
    /// phases it shares with this one.
    Fork {
        /// The run directory to copy (left as it is; it may be running).
        dir: PathBuf,
        /// The new parameters (YAML); the run's seed is kept.
        #[arg(long)]
        params: PathBuf,
        /// The new run directory (must not hold a run already).
        #[arg(long)]
        out: PathBuf,
    },
    /// The final Pareto front of phase 1: objectives, descriptors and morphology class.
    Front {
        /// The run directory.
        dir: PathBuf,
        /// Machine-readable output.
        #[arg(long)]
        json: bool,
        /// The whole final population, by front.
        #[arg(long)]
        all: bool,
    },
    /// Draw a morphology (top and side view) as SVG.
    Render {
        /// The run directory.
        dir: PathBuf,
        /// Individual id (see `front`).
        #[arg(long)]
        id: u64,
        /// The SVG file to write.
        #[arg(long)]
        out: PathBuf,
    },
    /// Phase 2: fix the body of a phase-1 individual and learn one brain per task.
    Learn {
        /// The run directory.
        dir: PathBuf,
        /// Phase-1 individual whose body is used (see `front`), `balanced` for the front's
        /// balanced choice (marked `*` by `front`), or `non-snake` for the balanced choice on the
        /// front of the final population's non-snakes (the main job's pick)
        #[arg(long)]
        pick: Pick,
        /// Evaluation threads (default: one per core).
        #[arg(long, default_value_t = 0)]
        threads: usize,
    },
    /// Write the robot artifact (body, one brain per task, Fig. 3 tree, provenance).
    Export {
        /// The run directory.
        dir: PathBuf,
        /// The artifact file to write.
        #[arg(long)]
        out: PathBuf,
        /// Which phase-2 body, when several were learned.
        #[arg(long)]
        pick: Option<u64>,
        /// Instead of the robot: the final phase-1 population's bodies and brains, as a
        /// workload file for `trainer bench`.
        #[arg(long, conflicts_with = "pick")]
        population: bool,
    },
    /// How an artifact's brains do their tasks: rotate alone, follow alone, then the whole controller.
    Check {
        /// The robot artifact.
        artifact: PathBuf,
        /// Simulated seconds per test.
        #[arg(long, default_value_t = 50.0)]
        seconds: f64,
        /// Target of the follow test (m); the robot starts at the origin facing +x.
        #[arg(long, num_args = 2, value_names = ["X", "Y"], default_values_t = [5.0, 0.0])]
        target: Vec<f64>,
        /// Machine-readable output.
        #[arg(long)]
        json: bool,
    },
    /// The paper's search-and-chase evaluation: many trials of the whole controller.
    Chase {
        /// The robot artifact.
        artifact: PathBuf,
        /// `one` (target at (0, 5) m), `two` ((0, 3) then (3, 0) m) or a scenario YAML file.
        #[arg(long, default_value = "one")]
        scenario: String,
        /// Number of trials (initial heading and sensor noise vary by seed).
        #[arg(long, default_value_t = 30)]
        trials: usize,
        /// Longest trial (simulated seconds).
        #[arg(long, default_value_t = 300.0)]
        seconds: f64,
        /// Seed of headings and noise.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Where to write trajectories.svg, mae.svg and length.svg.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Where to write one CSV per trial of its sampled points (time, position, yaw, up
        /// axis, target, state).
        #[arg(long)]
        trace: Option<PathBuf>,
        /// Machine-readable output.
        #[arg(long)]
        json: bool,
    },
    /// Copies each run's summary and searches and chases (tens of kB, where its database
    /// grows to tens of MB) into OUT/NAME/, for committing; `trainer report OUT/*` reads them.
    /// A sweep's seeds that are not done yet are left out.
    Archive {
        /// Run or sweep directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// The archive directory.
        #[arg(long)]
        out: PathBuf,
    },
    /// Writes a checkpoint of a run (it may be running) into OUT: a run directory that keeps
    /// every individual's record but only the genomes the rest of the run can read, small
    /// enough to commit, which `trainer resume OUT` (or a sweep, as a seed's directory)
    /// continues to the result the run would reach. Replaces an earlier checkpoint of the run.
    Checkpoint {
        /// The run directory.
        dir: PathBuf,
        /// The checkpoint's run directory.
        #[arg(long)]
        out: PathBuf,
    },
    /// Plots and tables of one or several runs (or archived runs).
    Report {
        /// Run directories (several: curves get bands).
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Where to write the files (default: DIR/report of the first run).
        #[arg(long)]
        out: Option<PathBuf>,
        /// The body whose phase 2 to show, in every run (default: each run's first pick).
        #[arg(long)]
        pick: Option<u64>,
    },
    /// The URDF of an artifact's body (links, revolute joints named as on `joint_states`,
    /// limits, inertias, collision and visual boxes), for RViz, Foxglove and
    /// `robot_state_publisher`.
    Urdf {
        /// The robot artifact (or a body file).
        artifact: PathBuf,
        /// The URDF file to write (default: standard output).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Also write ros2_control's parameter file for a `forward_position_controller` of
        /// the URDF's joints, in the order of the node's commands.
        #[arg(long)]
        ros2_control: Option<PathBuf>,
    },
    /// The whole protocol once per seed (phase 1, the pick, phase 2, export, search and
    /// chase for one and two targets), on this machine or as a Slurm job array; the same
    /// command again continues it. `sweep status DIR` says where each seed stands.
    #[command(args_conflicts_with_subcommands = true)]
    Sweep {
        #[command(subcommand)]
        action: Option<SweepAction>,
        #[command(flatten)]
        args: SweepArgs,
    },
    /// Simulation throughput on the committed workload: CPU seconds per evaluation.
    Bench {
        /// Body files, artifacts, population files or directories of them (default: the
        /// committed workload, params/workload, params/robots and params/bodies).
        paths: Vec<PathBuf>,
        /// Simulated seconds per evaluation.
        #[arg(long, default_value_t = 50.0)]
        seconds: f64,
        /// Repetitions per case (the median is reported).
        #[arg(long, default_value_t = 1)]
        repeat: usize,
        /// The physics: `default`, `dec15` (the default of 2026-12-15), `legacy` or a YAML file of `PhysicsConfig`.
        #[arg(long, default_value = "default")]
        physics: String,
        /// A second physics measured side by side on every case (the ratio is printed).
        #[arg(long)]
        compare: Option<String>,
        /// Machine-readable output.
        #[arg(long)]
        json: bool,
    },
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
enum SweepAction {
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

fn main() -> ExitCode {
    // `trainer front DIR | head`: end quietly on the closed pipe, as Unix tools do (Rust would
    // panic on the failed print). A run killed so loses at most its generation in flight.
    let _ = signal_hook::flag::register_conditional_default(
        signal_hook::consts::SIGPIPE,
        std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true)),
    );
    let cli = Cli::parse();
    match execute(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", explain(&e));
            ExitCode::FAILURE
        }
    }
}

/// An error as the command line says it: a library parameter that is one of this program's
/// flags is named as the flag, and a pick that cannot go on says what to run.
fn explain(e: &TrainerError) -> String {
    match e {
        TrainerError::InvalidParams { name, problem } if ["threads", "pick"].contains(&name.as_str()) => {
            format!("invalid parameter `--{name}`: {problem}")
        }
        TrainerError::Pick { dir, problem } => {
            let hint = match problem {
                PickError::Phase1Unfinished | PickError::Unfinished(_) => {
                    format!("run `trainer resume {dir}` first")
                }
                PickError::NotPhase1(_) => format!("`trainer front {dir}` lists phase 1's individuals"),
                PickError::NeverLearned(p) => format!("run `trainer learn {dir} --pick {p}`"),
                PickError::NotLearned => format!("run `trainer learn {dir} --pick ID`"),
                PickError::Several(_) => "choose one with --pick".into(),
                PickError::NoHinges(_) | PickError::NoneHinged => "pick another individual".into(),
            };
            format!("{e}; {hint}")
        }
        _ => e.to_string(),
    }
}

/// `trainer resume`: the run in `dir` continued where it stopped.
fn resume(dir: &Path, opts: RunOptions, quiet: bool) -> Result<()> {
    if !trainer::run::resume(dir, opts)? && !quiet {
        trainer::say!("{}: nothing to resume, every phase is complete", dir.display());
    }
    Ok(())
}

/// `trainer fork`: the run in `dir` without its follow tasks, under `params`, into `out`.
fn fork(dir: &Path, params: &Path, out: &Path, quiet: bool) -> Result<()> {
    let dropped = trainer::run::fork(dir, &ExperimentParams::load(params)?, out)?;
    if !quiet {
        let names: Vec<String> = dropped.iter().map(ToString::to_string).collect();
        let names = if names.is_empty() {
            "anything".into()
        } else {
            names.join(", ")
        };
        trainer::say!(
            "{}: forked from {} without {names}; `trainer resume {}` learns the follow brain",
            out.display(),
            dir.display(),
            out.display()
        );
    }
    Ok(())
}

/// Each subcommand to its function.
fn execute(cli: Cli) -> Result<()> {
    let terminal = Terminal::default();
    let progress: &dyn Progress = if cli.quiet { &Silent } else { &terminal };
    let opts = |threads| RunOptions { threads, progress };
    let quiet = cli.quiet;
    match cli.command {
        Command::Run {
            params,
            out,
            seed,
            threads,
        } => run(params.as_deref(), &out, seed, opts(threads), quiet),
        Command::Resume { dir, threads } => resume(&dir, opts(threads), quiet),
        Command::Fork { dir, params, out } => fork(&dir, &params, &out, quiet),
        Command::Front { dir, json, all } => front(&dir, json, all),
        Command::Render { dir, id, out } => {
            let store = RunStore::open(&dir)?;
            let body = body_of(&store, &store.params()?, id)?;
            let svg = trainer::render::body_svg(&body, &format!("individual {id}"));
            wrote(&out, &svg, quiet)
        }
        Command::Learn { dir, pick, threads } => learn(&dir, pick, opts(threads), quiet),
        Command::Export {
            dir,
            out,
            pick,
            population,
        } => export_cmd(&dir, &out, pick, population, quiet),
        Command::Check {
            artifact,
            seconds,
            target,
            json,
        } => {
            let c =
                trainer::inspect::check(&Artifact::load(&artifact)?, seconds, [target[0], target[1]], 0.2)?;
            print_or_json(&c, json);
            Ok(())
        }
        Command::Chase {
            artifact,
            scenario,
            trials,
            seconds,
            seed,
            out,
            trace,
            json,
        } => {
            let params = ChaseParams {
                trials,
                seconds,
                seed,
                ..Default::default()
            };
            chase(
                &artifact,
                &scenario,
                &params,
                out.as_deref(),
                trace.as_deref(),
                json,
            )
        }
        Command::Report { dirs, out, pick } => report(&dirs, out, pick, quiet),
        Command::Archive { dirs, out } => archive(&dirs, &out, quiet),
        Command::Checkpoint { dir, out } => checkpoint(&dir, &out, quiet),
        Command::Sweep { action, args } => sweep(action, args, progress, quiet),
        Command::Urdf {
            artifact,
            out,
            ros2_control,
        } => urdf(&artifact, out.as_deref(), ros2_control.as_deref(), quiet),
        Command::Bench {
            paths,
            seconds,
            repeat,
            physics,
            compare,
            json,
        } => bench(&paths, seconds, repeat, &physics, compare.as_deref(), json),
    }
}

/// `trainer export`: the robot artifact, or the final population as a workload file.
fn export_cmd(dir: &Path, out: &Path, pick: Option<u64>, population: bool, quiet: bool) -> Result<()> {
    let store = RunStore::open(dir)?;
    let text = if population {
        let p = trainer::bench::population(&store, dir)?;
        serde_yaml::to_string(&p).expect("a population always serialises")
    } else {
        export(&store, dir, pick)?.to_yaml()
    };
    wrote(out, &text, quiet)
}

/// `trainer report`: the tables printed, the plots written.
fn report(dirs: &[PathBuf], out: Option<PathBuf>, pick: Option<u64>, quiet: bool) -> Result<()> {
    let out = out.unwrap_or_else(|| dirs[0].join("report"));
    let r = trainer::report::report(dirs, &out, pick)?;
    if !quiet {
        trainer::say!("{}", r.table);
        if let Some(chase) = &r.chase {
            trainer::say!("{chase}");
        }
        r.files
            .iter()
            .for_each(|f| trainer::say!("wrote {}", f.display()));
    }
    Ok(())
}

fn archive(dirs: &[PathBuf], out: &Path, quiet: bool) -> Result<()> {
    let archived = trainer::report::archive(dirs, out)?;
    for d in &archived.written {
        if !quiet {
            trainer::say!("archived {}", d.display());
        }
    }
    for d in &archived.unfinished {
        eprintln!("note: {} is not done yet: left out", d.display());
    }
    Ok(())
}

/// `trainer checkpoint`: the run in `dir`, pruned, into `out`.
fn checkpoint(dir: &Path, out: &Path, quiet: bool) -> Result<()> {
    let c = trainer::run::checkpoint(dir, out)?;
    if !quiet {
        let mb = |b: u64| b as f64 / 1e6;
        trainer::say!(
            "{}: checkpoint of {} ({:.1} MB, was {:.1} MB), the genomes of {} of {} individuals; \
             `trainer resume {}` continues it",
            out.display(),
            dir.display(),
            mb(c.bytes.1),
            mb(c.bytes.0),
            c.kept,
            c.individuals,
            out.display()
        );
    }
    Ok(())
}

/// Writes `text` to `out` whole (or not at all) and says so unless `quiet`.
fn wrote(out: &Path, text: &str, quiet: bool) -> Result<()> {
    trainer::write_atomic(out, text)?;
    if !quiet {
        trainer::say!("wrote {}", out.display());
    }
    Ok(())
}

/// `value` as pretty JSON, or as its `Display`.
fn print_or_json<T: serde::Serialize + std::fmt::Display>(value: &T, json: bool) {
    if json {
        let text = serde_json::to_string_pretty(value).expect("plain values serialise");
        trainer::say!("{text}");
    } else {
        trainer::say_raw!("{value}");
    }
}

/// `trainer run`: phase 1 of a new run.
fn run(params: Option<&Path>, out: &Path, seed: Option<u64>, opts: RunOptions, quiet: bool) -> Result<()> {
    let mut p = match params {
        Some(path) => ExperimentParams::load(path)?,
        None => ExperimentParams::from_yaml(trainer::params::QUICK)?,
    };
    if let Some(s) = seed {
        p.seed = s;
    }
    trainer::run::start(out, &p, opts)?;
    if !quiet {
        trainer::say!(
            "phase 1 done: `trainer front {0}` lists the Pareto front; `trainer learn {0} --pick ID` runs phase 2",
            out.display()
        );
    }
    Ok(())
}

/// `trainer front`: the final population's Pareto front (or all of it).
fn front(dir: &Path, json: bool, all: bool) -> Result<()> {
    let store = RunStore::open(dir)?;
    let population = population(&store)?;
    let last = store.last_generation(PhaseName::Evolve)?.unwrap_or(0);
    let of = store.params()?.evolve.generations;
    if last < of {
        eprintln!(
            "note: phase 1 of {} is unfinished (generation {last} of {of}): this is generation {last}'s population; `trainer resume` continues it",
            dir.display()
        );
    }
    let entries: Vec<_> = population
        .iter()
        .filter(|e| all || e.rank == 0)
        .cloned()
        .collect();
    if json {
        trainer::say!(
            "{}",
            serde_json::to_string_pretty(&entries).expect("entries serialise")
        );
        return Ok(());
    }
    trainer::say_raw!("{}", FrontTable(&entries));
    if entries.iter().any(|e| e.balanced) {
        trainer::say!(
            "(* the balanced choice: `trainer learn {} --pick balanced`)",
            dir.display()
        );
    }
    if let Some(id) = trainer::inspect::balanced_non_snake(&population) {
        trainer::say!(
            "(the main job's non-snake pick is {id}: `trainer learn {} --pick non-snake`)",
            dir.display()
        );
    }
    Ok(())
}

/// `trainer learn`: phase 2 on the picked body.
fn learn(dir: &Path, pick: Pick, opts: RunOptions, quiet: bool) -> Result<()> {
    let (id, entry) = pick.resolve(&RunStore::open(dir)?)?;
    if let Some(e) = entry.filter(|_| !quiet) {
        trainer::say!("{}", pick.describe(&e));
    }
    trainer::run::learn(dir, id, opts)?;
    if !quiet {
        trainer::say!(
            "phase 2 done: `trainer export {} --out robot.yaml` writes the robot",
            dir.display()
        );
    }
    Ok(())
}

/// `trainer chase`: the trials, their table or JSON, and the plots and traces asked for.
fn chase(
    artifact: &Path,
    scenario: &str,
    params: &ChaseParams,
    out: Option<&Path>,
    trace: Option<&Path>,
    json: bool,
) -> Result<()> {
    let a = Artifact::load(artifact)?;
    let s = Scenario::named(scenario)?;
    let c = trainer::chase::chase(&a, &s, params)?;
    let files = out.map(|dir| trainer::chase::plots(&c, dir)).transpose()?;
    let traces = trace
        .map(|dir| trainer::chase::write_traces(&c, dir))
        .transpose()?;
    print_or_json(&c, json);
    if !json {
        files
            .iter()
            .flatten()
            .for_each(|f| trainer::say!("wrote {}", f.display()));
        if let (Some(dir), Some(t)) = (trace, traces) {
            trainer::say!("wrote {} traces, {}/trial_*.csv", t.len(), dir.display());
        }
    }
    Ok(())
}

/// `trainer urdf`: the URDF of an artifact's (or a body file's) body, and ros2_control's
/// controller parameters for it.
fn urdf(artifact: &Path, out: Option<&Path>, ros2_control: Option<&Path>, quiet: bool) -> Result<()> {
    let text = yaml_guard::read(artifact).map_err(|e| TrainerError::Io {
        what: format!("cannot read {}", artifact.display()),
        source: e,
    })?;
    let body = match Artifact::from_yaml(&text) {
        Ok(a) => a.body,
        Err(_) => Body::from_yaml(&text)?,
    };
    let name = artifact
        .file_stem()
        .map_or("robot".into(), |s| s.to_string_lossy().into_owned());
    let urdf = robot::urdf::urdf(&body, &name);
    if let Some(path) = ros2_control {
        wrote(path, &robot::urdf::ros2_control_parameters(&body), quiet)?;
    }
    match out {
        Some(path) => wrote(path, &urdf, quiet),
        None => {
            trainer::say_raw!("{urdf}");
            Ok(())
        }
    }
}

/// `trainer sweep`: run or submit a sweep, one seed of it, or its status.
fn sweep(action: Option<SweepAction>, args: SweepArgs, progress: &dyn Progress, quiet: bool) -> Result<()> {
    use trainer::sweep::{Request, Sweep, SweepEvent};
    match action {
        Some(SweepAction::Status { dir }) => {
            let sweep = Sweep::open(&dir)?;
            for line in trainer::sweep::status_lines(&sweep, &trainer::sweep::status(&sweep)?) {
                trainer::say!("{line}");
            }
            Ok(())
        }
        Some(SweepAction::Task { dir, seed, threads }) => {
            let sweep = Sweep::open(&dir)?;
            if !sweep.spec.seeds.0.contains(&seed) {
                return Err(TrainerError::Sweep {
                    dir: dir.display().to_string(),
                    problem: format!("seed {seed} is not one of its seeds ({})", sweep.spec.seeds),
                });
            }
            trainer::sweep::run_seed(&sweep, seed, RunOptions { threads, progress })?;
            if !quiet {
                trainer::say!("seed {seed} done: {}", sweep.seed_dir(seed).display());
            }
            Ok(())
        }
        None => {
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
    }
}

/// `trainer sweep --slurm`: the job array of the unfinished seeds.
fn submit(sweep: &trainer::sweep::Sweep, args: SweepArgs) -> Result<()> {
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

/// `trainer bench`: every case with `physics` (and `compare`), a line each, then the summary.
fn bench(
    paths: &[PathBuf],
    seconds: f64,
    repeat: usize,
    physics: &str,
    compare: Option<&str>,
    json: bool,
) -> Result<()> {
    use trainer::bench::{DEFAULT_WORKLOAD, physics_named, run};
    let defaults: Vec<PathBuf> = DEFAULT_WORKLOAD.iter().map(PathBuf::from).collect();
    let paths = if paths.is_empty() { &defaults[..] } else { paths };
    let settings = std::iter::once(physics)
        .chain(compare)
        .map(|n| Ok((n.to_string(), physics_named(n)?)))
        .collect::<Result<Vec<_>>>()?;
    let report = run(paths, settings, seconds, repeat, |row| {
        if !json {
            trainer::say!("{row}");
        }
    })?;
    if json {
        trainer::say!("{}", serde_json::to_string_pretty(&report).expect("plain values"));
    } else {
        trainer::say_raw!("{report}");
    }
    Ok(())
}
