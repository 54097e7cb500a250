//! `trainer run`: phase 1 of a new run.

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;
use trainer::params::ExperimentParams;

#[derive(clap::Args)]
pub struct Args {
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
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let mut p = match &a.params {
        Some(path) => ExperimentParams::load(path)?,
        None => ExperimentParams::from_yaml(trainer::params::QUICK)?,
    };
    if let Some(s) = a.seed {
        p.seed = s;
    }
    trainer::run::start(&a.out, &p, cx.opts(a.threads))?;
    if !cx.quiet {
        trainer::say!(
            "phase 1 done: `trainer front {0}` lists the Pareto front; `trainer learn {0} --pick ID` runs phase 2",
            a.out.display()
        );
    }
    Ok(())
}
