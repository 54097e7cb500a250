//! `trainer extend`: one more brain for a trained robot.

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;
use trainer::layout::RunDir;
use trainer::params::ExperimentParams;
use trainer::phase::Task;

#[derive(clap::Args)]
pub struct Args {
    /// The robot artifact to extend.
    robot: PathBuf,
    /// The task to learn: `right` (get up from lying on its back) or a task with tree edges
    /// that the parameters declare under `tasks:`.
    #[arg(long, default_value = "right", value_parser = parse_task)]
    task: Task,
    /// Experiment parameters (their learn sizes, NEAT, brain encoding, seed, declared tasks
    /// and `evaluation.righting`). Default: those the robot was trained with (its provenance).
    #[arg(long)]
    params: Option<PathBuf>,
    /// Override the parameters' seed.
    #[arg(long)]
    seed: Option<u64>,
    /// Override the parameters' phase-2 generations (`learn.generations`).
    #[arg(long)]
    generations: Option<u32>,
    /// Run directory (created, or continued when it holds this extension already); the new
    /// robot is written to its `robot.yaml`.
    #[arg(long)]
    out: PathBuf,
    /// Evaluation threads (default: one per core). Results do not depend on it.
    #[arg(long, default_value_t = 0)]
    threads: usize,
}

/// The parameters `base` was trained with, from its provenance.
fn trained_with(base: &robot::artifact::Artifact, path: &std::path::Path) -> Result<ExperimentParams> {
    let params = base.provenance.get("params").ok_or_else(|| {
        trainer::TrainerError::Params(format!(
            "{} does not say what it was trained with (no provenance.params); give --params",
            path.display()
        ))
    })?;
    ExperimentParams::from_yaml(&serde_yaml::to_string(params).expect("YAML values serialise"))
}

fn parse_task(s: &str) -> std::result::Result<Task, String> {
    Task::new(s)
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let base = robot::artifact::Artifact::load(&a.robot)?;
    let mut p = match &a.params {
        Some(path) => ExperimentParams::load(path)?,
        None => trained_with(&base, &a.robot)?,
    };
    if let Some(s) = a.seed {
        p.seed = s;
    }
    if let Some(g) = a.generations {
        p.learn.generations = g;
    }
    let dir = RunDir::new(&a.out);
    let done = trainer::extend::extend(&base, &p, &a.task, &dir, cx.opts(a.threads))?;
    if !cx.quiet {
        trainer::say!(
            "learned `{}` ({}); wrote {}",
            a.task.name(),
            done.found,
            dir.robot().display()
        );
    }
    Ok(())
}
