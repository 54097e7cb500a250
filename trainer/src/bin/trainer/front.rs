//! `trainer front`: the final population's Pareto front (or all of it).

use std::path::PathBuf;
use trainer::Result;
use trainer::inspect::{FrontTable, population};
use trainer::phase::PhaseName;
use trainer::store::RunStore;

#[derive(clap::Args)]
pub struct Args {
    /// The run directory.
    dir: PathBuf,
    /// Machine-readable output.
    #[arg(long)]
    json: bool,
    /// The whole final population, by front.
    #[arg(long)]
    all: bool,
}

pub fn run(a: Args) -> Result<()> {
    let store = RunStore::open(&a.dir)?;
    let population = population(&store)?;
    let last = store.last_generation(&PhaseName::Evolve)?.unwrap_or(0);
    let of = store.params()?.evolve.generations;
    if last < of {
        eprintln!(
            "note: phase 1 of {} is unfinished (generation {last} of {of}): this is generation {last}'s population; `trainer resume` continues it",
            a.dir.display()
        );
    }
    let entries: Vec<_> = population
        .iter()
        .filter(|e| a.all || e.rank == 0)
        .cloned()
        .collect();
    if a.json {
        trainer::say!(
            "{}",
            serde_json::to_string_pretty(&entries).expect("entries serialise")
        );
        return Ok(());
    }
    trainer::say_raw!("{}", FrontTable(&entries));
    if entries.iter().any(|e| e.balanced) {
        trainer::say!(
            "(* the balanced choice: `trainer learn {} --pick balanced`)",
            a.dir.display()
        );
    }
    if let Some(id) = trainer::inspect::balanced_non_snake(&population) {
        trainer::say!(
            "(the main job's non-snake pick is {id}: `trainer learn {} --pick non-snake`)",
            a.dir.display()
        );
    }
    Ok(())
}
