//! `trainer report`: the tables printed, the plots written.

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;
use trainer::layout::RunDir;

#[derive(clap::Args)]
pub struct Args {
    /// Run directories (several: curves get bands).
    #[arg(required = true)]
    dirs: Vec<PathBuf>,
    /// Where to write the files (default: DIR/report of the first run).
    #[arg(long)]
    out: Option<PathBuf>,
    /// The body whose phase 2 to show, in every run (default: each run's first pick).
    #[arg(long)]
    pick: Option<u64>,
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let out = a.out.unwrap_or_else(|| RunDir::new(&a.dirs[0]).report());
    let runs = trainer::sweep::expand_runs(&a.dirs)?;
    let r = trainer::report::report(&runs, &out, a.pick)?;
    if !cx.quiet {
        trainer::say!("{}", r.table);
        if let Some(chase) = &r.chase {
            trainer::say!("{chase}");
        }
        r.files
            .iter()
            .for_each(|f| trainer::say!("wrote {}", f.display()));
    }
    Ok(())
}
