//! `multibrain`: the main job, one command from a fresh clone.
//!
//! 1. The protocol (`trainer::protocol`, as `trainer sweep` runs it per seed) into `--out`:
//!    phase 1 (NSGA-II on body and brain, rotate and follow) with the built-in quick preset or
//!    `--params`, a run already in `--out` resumed instead; the pick (snakes filtered out of the
//!    final population, then the balanced choice on the Pareto front of the rest); phase 2 on
//!    that body (one brain per task); the robot artifact `robot.yaml`; the 30-trial searches
//!    and chases for one target and for two in the in-process simulator (Figs. 8-10),
//!    `chase_one.json` and `chase_two.json`; the run's report (`report/`: fitness plots,
//!    Table 2, the chase table).
//! 2. What is the main job's own: the one-target search and chase through ROS 2, `sim_robot`
//!    and `controller_node` as two processes of this program on loopback, the whole run
//!    recorded in the bag `bag/` (and the controller's own messages in `controller_bag/`).
//! 3. The chases' plots (`chase/one/`, `chase/two/`) and `summary.md`.
//!
//! ```sh
//! cargo run --release -- [--params FILE] [--out runs/main] [--trials 30] [--seconds 300] [--seconds-two 400]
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
use trainer::layout::{RunDir, Targets};
use trainer::params::ExperimentParams;
use trainer::protocol::Trials;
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
    /// Most simulated seconds of each one-target search and chase (and of the ROS 2 run)
    #[arg(long, default_value_t = 300.0)]
    seconds: f64,
    /// Most simulated seconds of each two-target search and chase
    #[arg(long, default_value_t = 400.0)]
    seconds_two: f64,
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
    trainer::say!("\n== {n}/3 {what}");
}

type JobResult<T> = Result<T, Box<dyn std::error::Error>>;

fn job(cli: &Cli) -> JobResult<()> {
    let dir = RunDir::new(&cli.out);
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

    step(
        1,
        "the protocol: phase 1 (NSGA-II, body and brain for rotate and follow), the pick, phase 2 \
         (one brain per task on its body), the artifact, the searches and chases (in-process; Figs. 8-10), \
         the report",
    );
    let outcome = protocol(cli, &dir, params, opts)?;

    step(
        2,
        "search and chase through ROS 2 (two processes on loopback, recorded)",
    );
    let (ros, bag_info) = ros_run(cli, &outcome.artifact, &dir.robot(), lease.domain())?;

    step(3, "the chases' plots and the summary");
    let mut files = Vec::new();
    for (targets, chase) in Targets::ALL.into_iter().zip(&outcome.chases) {
        files.extend(trainer::chase::plots(
            chase,
            &cli.out.join("chase").join(targets.name()),
        )?);
    }
    files.extend(outcome.report.files.iter().cloned());
    let summary = summary(
        &cli.out,
        &outcome,
        &ros,
        &bag_info,
        &files,
        t0.elapsed().as_secs_f64(),
    );
    trainer::write_atomic(&cli.out.join("summary.md"), &summary)?;
    trainer::say!("{summary}");
    Ok(())
}

/// Everything that can be wrong is checked first, so that it fails before hours of work: the
/// trials, the DDS domain (bad or busy), and the parameters against a run in `--out`. The
/// domain's lease, and the parameters asked for.
fn check_inputs(cli: &Cli) -> JobResult<(DomainLease, Option<ExperimentParams>)> {
    let seconds_ok = |s: f64| s > 0.0 && s <= robot::MAX_DURATION;
    if !((1..=100_000).contains(&cli.trials) && seconds_ok(cli.seconds) && seconds_ok(cli.seconds_two)) {
        return Err(format!(
            "--trials must be 1 to 100,000 and --seconds and --seconds-two more than 0 and at most {} \
             (found {}, {} and {})",
            robot::MAX_DURATION,
            cli.trials,
            cli.seconds,
            cli.seconds_two
        )
        .into());
    }
    let lease = DomainLease::for_run(cli.domain)?;
    let params = cli.params.as_deref().map(ExperimentParams::load).transpose()?;
    if RunDir::new(&cli.out).has_run()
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

/// Step 1: the protocol into `--out`, a run already there resumed; then the pick and the
/// chases said.
fn protocol(
    cli: &Cli,
    dir: &RunDir,
    params: Option<ExperimentParams>,
    opts: RunOptions,
) -> JobResult<trainer::protocol::Outcome> {
    let params = if dir.has_run() {
        trainer::say!("{} holds a run: resuming it", cli.out.display());
        params
    } else {
        Some(params.map_or_else(|| ExperimentParams::from_yaml(trainer::params::QUICK), Ok)?)
    };
    let trials = Trials {
        trials: cli.trials,
        seconds_one: cli.seconds,
        seconds_two: cli.seconds_two,
    };
    let outcome = trainer::protocol::run(dir, params.as_ref(), &trials, opts)?;
    let chosen = &outcome.chosen;
    let front = trainer::inspect::population(&RunStore::open(&cli.out)?)?
        .iter()
        .filter(|e| e.rank == 0)
        .count();
    trainer::say!(
        "picked individual {}: {} ({} hinges{}), rotation {:.2} rad, follow {:.3} m; front of {front}",
        outcome.pick,
        chosen.class,
        chosen.descriptors.hinges,
        trainer::inspect::non_snake_remark(chosen),
        chosen.rotation,
        chosen.follow,
    );
    trainer::say!("wrote {}", dir.robot().display());
    for (targets, c) in Targets::ALL.into_iter().zip(&outcome.chases) {
        trainer::say!(
            "{}: {} of {} trials reached every target; MAE {:.3} ± {:.3} m; length {:.2} ± {:.2} m ({})",
            targets.title(),
            c.successes,
            c.trials.len(),
            c.mae.mean,
            c.mae.std,
            c.length.mean,
            c.length.std,
            dir.chase(targets).display()
        );
    }
    Ok(outcome)
}

/// Step 2: the one-target search and chase through ROS 2, recorded; the run and its bag.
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

fn summary(
    out: &Path,
    outcome: &trainer::protocol::Outcome,
    ros: &DemoRun,
    bag: &BagInfo,
    files: &[PathBuf],
    seconds: f64,
) -> String {
    let chosen = &outcome.chosen;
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
    let _ = writeln!(
        s,
        "## Phase 1 and phase 2 (Table 2 style)\n\n{}\n",
        outcome.report.table
    );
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
    for (targets, chase) in Targets::ALL.into_iter().zip(&outcome.chases) {
        let n = chase.trials.len();
        let _ = writeln!(
            s,
            "## {}: {n} trials in the in-process simulator (random heading, sensor noise)\n\n\
             Reached every target: {} of {n}; MAE {:.3} ± {:.3} m; path length {:.2} ± {:.2} m; \
             time {:.1} ± {:.1} s. Paper (its robot): {}. Per-trial data: `{}`.\n",
            targets.title(),
            chase.successes,
            chase.mae.mean,
            chase.mae.std,
            chase.length.mean,
            chase.length.std,
            chase.time.mean,
            chase.time.std,
            targets.paper(),
            RunDir::new("").chase(targets).display(),
        );
    }
    let _ = writeln!(s, "## Plots\n");
    for f in files {
        let rel = f.strip_prefix(out).unwrap_or(f);
        let _ = writeln!(s, "- `{}`", rel.display());
    }
    let _ = writeln!(s, "\nWhole job: {:.0} s.", seconds);
    s
}
