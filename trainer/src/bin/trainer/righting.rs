//! `trainer righting`: the robot laid on its back (or side) in seeded poses; is it upright in time?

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
    /// How far the robot lies rolled (rad): pi on its back, 1.5708 on its side.
    #[arg(long, default_value_t = std::f64::consts::PI, allow_negative_numbers = true)]
    roll: f64,
    /// Machine-readable output.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let artifact = Artifact::load(&a.artifact)?;
    let r = trainer::righting::righting(&artifact, a.trials, a.seconds, a.seed, a.roll)?;
    crate::print_or_json(&r, a.json);
    Ok(())
}
