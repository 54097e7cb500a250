//! `trainer archive`: each run's summary and chases, small enough to commit.

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;

#[derive(clap::Args)]
pub struct Args {
    /// Run or sweep directories.
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// The archive directory.
    #[arg(long)]
    out: PathBuf,
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let (runs, unfinished) = trainer::sweep::expand_done_runs(&a.dirs)?;
    for d in trainer::report::archive(&runs, &a.out)? {
        if !cx.quiet {
            trainer::say!("archived {}", d.display());
        }
    }
    for d in &unfinished {
        eprintln!("note: {} is not done yet: left out", d.display());
    }
    Ok(())
}
