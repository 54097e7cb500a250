//! `trainer righting`: the robot laid on its back in seeded poses; is it upright in time?

use robot::artifact::Artifact;
use std::path::PathBuf;
use trainer::Result;

#[derive(clap::Args)]
pub struct Args {
    /// The robot artifact.
    artifact: PathBuf,
    /// Number of trials (poses).
    #[arg(long, default_value_t = 30)]
    trials: usize,
    /// Length of each trial (simulated seconds).
    #[arg(long, default_value_t = 10.0)]
    seconds: f64,
    /// Seed of the poses.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Machine-readable output.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let artifact = Artifact::load(&a.artifact)?;
    let r = trainer::righting::righting(&artifact, a.trials, a.seconds, a.seed)?;
    crate::print_or_json(&r, a.json);
    Ok(())
}
