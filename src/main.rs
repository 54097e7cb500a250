//! `multibrain`: the main job, one command from a fresh clone.
//!
//! 1. Phase 1 (NSGA-II on body and brain, rotate and follow) with the built-in quick preset or
//!    `--params`; a run already in `--out` is resumed instead.
//! 2. The pick, the paper's: snakes filtered out of the final population, then the balanced
//!    choice on the Pareto front of the rest (a snake only when the population has nothing
//!    else).
//! 3. Phase 2 on that body (one brain per task), and the robot artifact `robot.yaml`.
//! 4. The paper's one-target search and chase through ROS 2: `sim_robot` and
//!    `controller_node` as two processes of this program on loopback, the whole run recorded
//!    in the bag `bag/` (and the controller's own messages in `controller_bag/`).
//! 5. The 30-trial evaluation in the in-process simulator (Figs. 8-10), the run's report
//!    (fitness plots, Table 2), and `summary.md`.
//!
//! ```sh
//! cargo run --release -- [--params FILE] [--out runs/main] [--trials 30] [--seconds 300]
//! ```

use bags::BagInfo;
use clap::Parser;
use controller_node::dds::DomainLease;
use controller_node::demo::{DemoOptions, DemoRun};
use robot::artifact::Artifact;
use robot::scenario::Scenario;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use trainer::chase::Chase;
use trainer::inspect::{FrontEntry, Pick};
use trainer::params::ExperimentParams;
use trainer::run::RunOptions;
use trainer::store::RunStore;

#[derive(Parser)]
#[command(
    name = "multibrain",
    version,
    about = "The main job: train, pick, learn, export, chase through ROS 2, record, plot"
)]
struct Cli {
    /// Experiment parameters (YAML; presets in params/). Default: the quick preset
    #[arg(long)]
    params: Option<PathBuf>,
    /// The job's directory (the run database, artifact, bags, plots, summary)
    #[arg(long, default_value = "runs/main")]
    out: PathBuf,
    /// Trials of the in-process search-and-chase evaluation
    #[arg(long, default_value_t = 30)]
    trials: usize,
    /// Most simulated seconds of each search and chase
    #[arg(long, default_value_t = 300.0)]
    seconds: f64,
    /// DDS domain of the ROS 2 run (loopback only) [default: ROS_DOMAIN_ID, else one no other
    /// multibrain run on this machine holds]
    #[arg(long)]
    domain: Option<u16>,
    /// Evaluation threads (default: one per core); results do not depend on it
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// No progress bars
    #[arg(long)]
    quiet: bool,
}

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().collect();
    // This program is also the two ROS 2 nodes, started by step 4 as its own processes.
    if argv.get(1).map(String::as_str) == Some("node") {
        let rest = argv.get(3..).unwrap_or_default();
        return match argv.get(2).map(String::as_str) {
            Some("controller_node") => {
                controller_node::exit("controller_node", controller_node::controller::main(rest))
            }
            Some("sim_robot") => controller_node::exit("sim_robot", controller_node::sim::main(rest)),
            other => {
                eprintln!("multibrain node: unknown node {other:?} (controller_node or sim_robot)");
                ExitCode::from(2)
            }
        };
    }
    match job(&Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("multibrain: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn step(n: usize, what: &str) {
    trainer::say!("\n== {n}/5 {what}");
}

type JobResult<T> = Result<T, Box<dyn std::error::Error>>;

fn job(cli: &Cli) -> JobResult<()> {
    let out = &cli.out;
    let terminal = trainer::progress::Terminal::default();
    let progress: &dyn trainer::progress::Progress = if cli.quiet {
        &trainer::progress::Silent
    } else {
        &terminal
    };
    let opts = RunOptions {
        threads: cli.threads,
        progress,
    };
    let t0 = std::time::Instant::now();
    let (lease, params) = check_inputs(cli)?;

    step(1, "phase 1: body and brain for rotate and follow (NSGA-II)");
    phase1(out, params, opts)?;

    step(2, "the pick, and phase 2: one brain per task on its body");
    let (chosen, artifact_path) = pick_and_learn(out, opts)?;
    let artifact = Artifact::load(&artifact_path)?;

    step(
        3,
        "search and chase through ROS 2 (two processes on loopback, recorded)",
    );
    let (ros, bag_info) = ros_run(cli, &artifact, &artifact_path, lease.domain())?;

    step(4, "the 30-trial evaluation (in-process simulator; Figs. 8-10)");
    let (chase, mut files) = evaluate(cli, &artifact)?;

    step(5, "report and summary");
    let report = trainer::report::report(std::slice::from_ref(out), &out.join("report"), None)?;
    files.extend(report.files);
    let summary = summary(
        out,
        &chosen,
        &ros,
        &bag_info,
        &chase,
        &report.table,
        &files,
        t0.elapsed().as_secs_f64(),
    );
    std::fs::write(out.join("summary.md"), &summary)?;
    trainer::say!("{summary}");
    Ok(())
}

/// Everything that can be wrong is checked first, so that it fails before hours of work: the
/// trials, the DDS domain (bad or busy), and the parameters against a run in `--out`. The
/// domain's lease, and the parameters asked for.
fn check_inputs(cli: &Cli) -> JobResult<(DomainLease, Option<ExperimentParams>)> {
    if !((1..=100_000).contains(&cli.trials) && cli.seconds > 0.0 && cli.seconds <= robot::MAX_DURATION) {
        return Err(format!(
            "--trials must be 1 to 100,000 and --seconds more than 0 and at most {} (found {} and {})",
            robot::MAX_DURATION,
            cli.trials,
            cli.seconds
        )
        .into());
    }
    let lease = DomainLease::for_run(cli.domain)?;
    let params = cli.params.as_deref().map(ExperimentParams::load).transpose()?;
    if cli.out.join("run.db").exists()
        && let Some(p) = &params
        && *p != RunStore::open(&cli.out)?.params()?
    {
        return Err(format!(
            "{} holds a run of other parameters; resume it without --params, or choose another --out",
            cli.out.display()
        )
        .into());
    }
    Ok((lease, params))
}

/// Step 1: phase 1 of a new run, or the run already in `out` resumed.
fn phase1(out: &Path, params: Option<ExperimentParams>, opts: RunOptions) -> JobResult<()> {
    if out.join("run.db").exists() {
        trainer::say!("{} holds a run: resuming it", out.display());
        trainer::run::resume(out, opts)?;
        return Ok(());
    }
    let params = match params {
        Some(p) => p,
        None => ExperimentParams::from_yaml(trainer::params::QUICK)?,
    };
    trainer::run::start(out, &params, opts)?;
    Ok(())
}

/// Step 2: the non-snake pick, phase 2 on its body, and the artifact written. The pick's
/// entry and the artifact's path.
fn pick_and_learn(out: &Path, opts: RunOptions) -> JobResult<(FrontEntry, PathBuf)> {
    let store = RunStore::open(out)?;
    let (id, chosen) = Pick::NonSnake.resolve(&store)?;
    let chosen = chosen.expect("a choice has its entry");
    let front = trainer::inspect::population(&store)?
        .iter()
        .filter(|e| e.rank == 0)
        .count();
    trainer::say!(
        "picked individual {id}: {} ({} hinges{}), rotation {:.2} rad, follow {:.3} m; front of {front}",
        chosen.class,
        chosen.descriptors.hinges,
        trainer::inspect::non_snake_remark(&chosen),
        chosen.rotation,
        chosen.follow,
    );
    trainer::run::learn(out, id, opts)?;
    let artifact = trainer::inspect::export(&store, out, Some(id))?;
    let artifact_path = out.join("robot.yaml");
    std::fs::write(&artifact_path, artifact.to_yaml())?;
    trainer::say!("wrote {}", artifact_path.display());
    Ok((chosen, artifact_path))
}

/// Step 3: the one-target search and chase through ROS 2, recorded; the run and its bag.
fn ros_run(
    cli: &Cli,
    artifact: &Artifact,
    artifact_path: &Path,
    domain: u16,
) -> JobResult<(DemoRun, BagInfo)> {
    let (bag, ctl_bag) = (cli.out.join("bag"), cli.out.join("controller_bag"));
    for d in [&bag, &ctl_bag] {
        if d.exists() {
            std::fs::remove_dir_all(d)?; // a rerun replaces the previous run's bags
        }
    }
    // A live node cannot repeat a run whose physics guard trips with a finer step, as
    // `simulate` does; the in-process run of the same scenario says which step it needed.
    let physics = &artifact.physics;
    let rehearsal = robot::simulate(
        &artifact.body,
        &artifact.controller,
        &Scenario::one_target(),
        cli.seconds,
        physics,
    )?;
    if rehearsal.steps_per_control != physics.steps_per_control {
        trainer::say!(
            "the physics guard needs {} steps per control period for this run (default {})",
            rehearsal.steps_per_control,
            physics.steps_per_control
        );
    }
    let demo = DemoOptions {
        physics_substeps: Some(rehearsal.steps_per_control),
        artifact: std::fs::canonicalize(artifact_path)?,
        scenario: "one".into(),
        seconds: cli.seconds,
        realtime: false,
        domain,
        trajectory: cli.out.join("ros_run.json"),
        record: Some(bag.clone()),
        record_controller: Some(ctl_bag),
    };
    let me = std::env::current_exe()?;
    let launch = |name: &str| {
        let mut c = Command::new(&me);
        c.args(["node", name]);
        c
    };
    let ros = controller_node::demo::run(&demo, &launch)?;
    let bag_info = BagInfo::read(&bag)?;
    trainer::say!(
        "ROS 2 run: {} steps in {:.1} s wall; target reached at {:?} s; bag {} ({} messages)",
        ros.steps,
        ros.wall,
        ros.reached,
        bag.display(),
        bag_info.message_count
    );
    Ok((ros, bag_info))
}

/// Step 4: the trials in the in-process simulator, their plots and `chase/chase.json`.
fn evaluate(cli: &Cli, artifact: &Artifact) -> JobResult<(Chase, Vec<PathBuf>)> {
    let params = trainer::chase::ChaseParams {
        trials: cli.trials,
        seconds: cli.seconds,
        ..Default::default()
    };
    let chase = trainer::chase::chase(artifact, &Scenario::one_target(), &params)?;
    let chase_dir = cli.out.join("chase");
    let files = trainer::chase::plots(&chase, &chase_dir)?;
    std::fs::write(
        chase_dir.join("chase.json"),
        serde_json::to_string_pretty(&chase)?,
    )?;
    trainer::say!(
        "{} of {} reached the target; MAE {:.3} ± {:.3} m; length {:.2} ± {:.2} m",
        chase.successes,
        params.trials,
        chase.mae.mean,
        chase.mae.std,
        chase.length.mean,
        chase.length.std
    );
    Ok((chase, files))
}

#[allow(clippy::too_many_arguments)]
fn summary(
    out: &Path,
    chosen: &FrontEntry,
    ros: &DemoRun,
    bag: &BagInfo,
    chase: &Chase,
    table: &str,
    files: &[PathBuf],
    seconds: f64,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# multibrain main job: {}\n", out.display());
    let _ = writeln!(
        s,
        "Body: individual {} of the Pareto front, class {}, with {} hinges and {} modules \
         (phase 1: rotation {:.2} rad, follow {:.3} m). Artifact: `robot.yaml`.\n",
        chosen.id,
        chosen.class,
        chosen.descriptors.hinges,
        chosen.descriptors.modules,
        chosen.rotation,
        chosen.follow
    );
    let _ = writeln!(s, "## Phase 1 and phase 2 (Table 2 style)\n\n{table}\n");
    let _ = writeln!(
        s,
        "## Search and chase through ROS 2 (target at (0, 5) m, lockstep over DDS on loopback)\n\n\
         {} after {} control steps ({:.1} s wall); final state `{}`; bag `bag/`: {} messages on {} topics, \
         the controller's own bag `controller_bag/`.\n",
        match ros.reached.first() {
            Some(t) => format!("Reached at {t:.2} s of simulated time"),
            None => "Not reached".into(),
        },
        ros.steps,
        ros.wall,
        ros.final_state,
        bag.message_count,
        bag.topics_with_message_count.len()
    );
    let _ = writeln!(
        s,
        "## {} trials in the in-process simulator (random heading, sensor noise)\n\n\
         Reached: {} of {}; MAE {:.3} ± {:.3} m; path length {:.2} ± {:.2} m; time {:.1} ± {:.1} s. \
         Paper (its robot): 30 of 30, MAE 0.6 m. Per-trial data: `chase/chase.json`.\n",
        chase.trials.len(),
        chase.successes,
        chase.trials.len(),
        chase.mae.mean,
        chase.mae.std,
        chase.length.mean,
        chase.length.std,
        chase.time.mean,
        chase.time.std
    );
    let _ = writeln!(s, "## Plots\n");
    for f in files {
        let rel = f.strip_prefix(out).unwrap_or(f);
        let _ = writeln!(s, "- `{}`", rel.display());
    }
    let _ = writeln!(s, "\nWhole job: {:.0} s.", seconds);
    s
}
