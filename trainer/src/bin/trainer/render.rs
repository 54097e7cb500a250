//! `trainer render`: a phase-1 individual's body as SVG (top and side view).

use crate::Cx;
use std::path::PathBuf;
use trainer::Result;
use trainer::run::body_of;
use trainer::store::RunStore;

#[derive(clap::Args)]
pub struct Args {
    /// The run directory.
    dir: PathBuf,
    /// Individual id (see `front`).
    #[arg(long)]
    id: u64,
    /// The SVG file to write.
    #[arg(long)]
    out: PathBuf,
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let store = RunStore::open(&a.dir)?;
    let body = body_of(&store, &store.params()?, a.id)?;
    let svg = trainer::render::body_svg(&body, &format!("individual {}", a.id));
    crate::wrote(&a.out, &svg, cx.quiet)
}
