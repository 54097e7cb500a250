//! `trainer`: evolve modular robots for several tasks (phase 1), learn one brain per task
//! (phase 2), and export the robot for the ROS node. See the README for a tour,
//! docs/guide/trainer.md for every command. One file per subcommand: its arguments (`Args`)
//! and what it does (`run`).

mod archive;
mod bench;
mod chase;
mod check;
mod checkpoint;
mod export;
mod extend;
mod fork;
mod front;
mod learn;
mod render;
mod report;
mod resume;
mod righting;
mod run;
mod sweep;
mod urdf;

use clap::{Parser, Subcommand};
use std::path::Path;
use std::process::ExitCode;
use trainer::progress::{Progress, Silent, Terminal};
use trainer::run::RunOptions;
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
    Run(run::Args),
    /// Continue an interrupted run exactly where it stopped (phase 1 or phase 2).
    Resume(resume::Args),
    /// Copy a run without its phase-2 follow tasks, under parameters that differ only in what
    /// the follow task alone reads (evaluation.sight, chase_target, follow_alone), so that
    /// `resume` learns only the follow brains: a fresh run of those parameters, minus the
    /// phases it shares with this one.
    Fork(fork::Args),
    /// The final Pareto front of phase 1: objectives, descriptors and morphology class.
    Front(front::Args),
    /// Draw a morphology (top and side view) as SVG.
    Render(render::Args),
    /// Phase 2: fix the body of a phase-1 individual and learn one brain per task.
    Learn(learn::Args),
    /// Lay the robot on its back in seeded poses and time how soon it is upright again.
    Righting(righting::Args),
    /// Learn one more brain (righting) on a robot artifact's body and write the robot with it
    /// and the tree's righting edges.
    Extend(extend::Args),
    /// Write the robot artifact (body, one brain per task, Fig. 3 tree, provenance).
    Export(export::Args),
    /// How an artifact's brains do their tasks: rotate alone, follow alone, then the whole controller.
    Check(check::Args),
    /// The paper's search-and-chase evaluation: many trials of the whole controller.
    Chase(chase::Args),
    /// Copies each run's summary and searches and chases (tens of kB, where its database
    /// grows to tens of MB) into OUT/NAME/, for committing; `trainer report OUT/*` reads them.
    /// A sweep's seeds that are not done yet are left out.
    Archive(archive::Args),
    /// Writes a checkpoint of a run (it may be running) into OUT: a run directory that keeps
    /// every individual's record but only the genomes the rest of the run can read, small
    /// enough to commit, which `trainer resume OUT` (or a sweep, as a seed's directory)
    /// continues to the result the run would reach. Replaces an earlier checkpoint of the run.
    Checkpoint(checkpoint::Args),
    /// Plots and tables of one or several runs (or archived runs).
    Report(report::Args),
    /// The URDF of an artifact's body (links, revolute joints named as on `joint_states`,
    /// limits, inertias, collision and visual boxes), for RViz, Foxglove and
    /// `robot_state_publisher`.
    Urdf(urdf::Args),
    /// The whole protocol once per seed (phase 1, the pick, phase 2, export, search and
    /// chase for one and two targets), on this machine or as a Slurm job array; the same
    /// command again continues it. `sweep status DIR` says where each seed stands.
    #[command(args_conflicts_with_subcommands = true)]
    Sweep(sweep::Args),
    /// Simulation throughput on the committed workload: CPU seconds per evaluation.
    Bench(bench::Args),
}

/// What every subcommand may use: who hears of progress, and whether to say what it wrote.
pub struct Cx<'a> {
    /// Progress of long work.
    pub progress: &'a dyn Progress,
    /// `--quiet`.
    pub quiet: bool,
}

impl Cx<'_> {
    /// The run options with `threads`.
    pub fn opts(&self, threads: usize) -> RunOptions<'_> {
        RunOptions {
            threads,
            progress: self.progress,
        }
    }
}

fn main() -> ExitCode {
    // `trainer front DIR | head`: end quietly on the closed pipe, as Unix tools do (Rust would
    // panic on the failed print). A run killed so loses at most its generation in flight.
    cli_io::quiet_on_closed_pipe();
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

/// Each subcommand to its file.
fn execute(cli: Cli) -> Result<()> {
    let terminal = Terminal::default();
    let cx = Cx {
        progress: if cli.quiet { &Silent } else { &terminal },
        quiet: cli.quiet,
    };
    match cli.command {
        Command::Run(a) => run::run(a, &cx),
        Command::Resume(a) => resume::run(a, &cx),
        Command::Fork(a) => fork::run(a, &cx),
        Command::Front(a) => front::run(a),
        Command::Render(a) => render::run(a, &cx),
        Command::Learn(a) => learn::run(a, &cx),
        Command::Export(a) => export::run(a, &cx),
        Command::Extend(a) => extend::run(a, &cx),
        Command::Righting(a) => righting::run(a),
        Command::Check(a) => check::run(a),
        Command::Chase(a) => chase::run(a),
        Command::Report(a) => report::run(a, &cx),
        Command::Archive(a) => archive::run(a, &cx),
        Command::Checkpoint(a) => checkpoint::run(a, &cx),
        Command::Sweep(a) => sweep::run(a, &cx),
        Command::Urdf(a) => urdf::run(a, &cx),
        Command::Bench(a) => bench::run(a),
    }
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
