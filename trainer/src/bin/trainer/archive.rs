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
    let archived = trainer::report::archive(&a.dirs, &a.out)?;
    for d in &archived.written {
        if !cx.quiet {
            trainer::say!("archived {}", d.display());
        }
    }
    for d in &archived.unfinished {
        eprintln!("note: {} is not done yet: left out", d.display());
    }
    Ok(())
}
