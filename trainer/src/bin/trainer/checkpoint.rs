//! `trainer checkpoint`: a run, pruned to what the rest of it reads, into a new directory.

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;

#[derive(clap::Args)]
pub struct Args {
    /// The run directory.
    dir: PathBuf,
    /// The checkpoint's run directory.
    #[arg(long)]
    out: PathBuf,
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let c = trainer::run::checkpoint(&a.dir, &a.out)?;
    if !cx.quiet {
        let mb = |b: u64| b as f64 / 1e6;
        trainer::say!(
            "{}: checkpoint of {} ({:.1} MB, was {:.1} MB), the genomes of {} of {} individuals; \
             `trainer resume {}` continues it",
            a.out.display(),
            a.dir.display(),
            mb(c.bytes.1),
            mb(c.bytes.0),
            c.kept,
            c.individuals,
            a.out.display()
        );
    }
    Ok(())
}
