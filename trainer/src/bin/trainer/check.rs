//! `trainer check`: how an artifact's brains do their tasks.

use robot::artifact::Artifact;
use std::path::PathBuf;
use trainer::Result;

#[derive(clap::Args)]
pub struct Args {
    /// The robot artifact.
    artifact: PathBuf,
    /// Simulated seconds per test.
    #[arg(long, default_value_t = 50.0)]
    seconds: f64,
    /// Target of the follow test (m); the robot starts at the origin facing +x.
    #[arg(long, num_args = 2, value_names = ["X", "Y"], default_values_t = [5.0, 0.0])]
    target: Vec<f64>,
    /// Machine-readable output.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let artifact = Artifact::load(&a.artifact)?;
    let c = trainer::inspect::check(&artifact, a.seconds, [a.target[0], a.target[1]], 0.2)?;
    crate::print_or_json(&c, a.json);
    Ok(())
}
