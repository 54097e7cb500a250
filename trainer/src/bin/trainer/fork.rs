//! `trainer fork`: a run without its follow tasks, under other parameters, into a new directory.

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;
use trainer::params::ExperimentParams;

#[derive(clap::Args)]
pub struct Args {
    /// The run directory to copy (left as it is; it may be running).
    dir: PathBuf,
    /// The new parameters (YAML); the run's seed is kept.
    #[arg(long)]
    params: PathBuf,
    /// The new run directory (must not hold a run already).
    #[arg(long)]
    out: PathBuf,
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let dropped = trainer::run::fork(&a.dir, &ExperimentParams::load(&a.params)?, &a.out)?;
    if !cx.quiet {
        let names: Vec<String> = dropped.iter().map(ToString::to_string).collect();
        let names = if names.is_empty() {
            "anything".into()
        } else {
            names.join(", ")
        };
        trainer::say!(
            "{}: forked from {} without {names}; `trainer resume {}` learns the follow brain",
            a.out.display(),
            a.dir.display(),
            a.out.display()
        );
    }
    Ok(())
}
