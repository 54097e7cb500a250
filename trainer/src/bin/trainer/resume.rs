//! `trainer resume`: the run in a directory continued where it stopped.

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;

#[derive(clap::Args)]
pub struct Args {
    /// The run directory.
    dir: PathBuf,
    /// Evaluation threads (default: one per core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    if !trainer::run::resume(&a.dir, cx.opts(a.threads))? && !cx.quiet {
        trainer::say!("{}: nothing to resume, every phase is complete", a.dir.display());
    }
    Ok(())
}
