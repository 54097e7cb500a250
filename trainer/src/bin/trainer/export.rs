//! `trainer export`: the robot artifact, or the final population as a workload file.

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;
use trainer::store::RunStore;

#[derive(clap::Args)]
pub struct Args {
    /// The run directory.
    dir: PathBuf,
    /// The artifact file to write.
    #[arg(long)]
    out: PathBuf,
    /// Which phase-2 body, when several were learned.
    #[arg(long)]
    pick: Option<u64>,
    /// Instead of the robot: the final phase-1 population's bodies and brains, as a
    /// workload file for `trainer bench`.
    #[arg(long, conflicts_with = "pick")]
    population: bool,
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let store = RunStore::open(&a.dir)?;
    let text = if a.population {
        let p = trainer::bench::population(&store, &a.dir)?;
        serde_yaml::to_string(&p).expect("a population always serialises")
    } else {
        trainer::inspect::export(&store, &a.dir, a.pick)?.to_yaml()
    };
    crate::wrote(&a.out, &text, cx.quiet)
}
