//! `trainer learn`: phase 2 on the picked body.

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;
use trainer::inspect::Pick;
use trainer::store::RunStore;

#[derive(clap::Args)]
pub struct Args {
    /// The run directory.
    dir: PathBuf,
    /// Phase-1 individual whose body is used (see `front`), `balanced` for the front's
    /// balanced choice (marked `*` by `front`), or `non-snake` for the balanced choice on the
    /// front of the final population's non-snakes (the main job's pick)
    #[arg(long)]
    pick: Pick,
    /// Evaluation threads (default: one per core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let (id, entry) = a.pick.resolve(&RunStore::open(&a.dir)?)?;
    if let Some(e) = entry.filter(|_| !cx.quiet) {
        trainer::say!("{}", a.pick.describe(&e));
    }
    trainer::run::learn(&a.dir, id, cx.opts(a.threads))?;
    if !cx.quiet {
        trainer::say!(
            "phase 2 done: `trainer export {} --out robot.yaml` writes the robot",
            a.dir.display()
        );
    }
    Ok(())
}
