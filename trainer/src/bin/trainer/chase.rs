//! `trainer chase`: the trials, their table or JSON, and the plots and traces asked for.

use robot::artifact::Artifact;
use robot::scenario::Scenario;
use std::path::PathBuf;
use trainer::Result;
use trainer::chase::ChaseParams;

#[derive(clap::Args)]
pub struct Args {
    /// The robot artifact.
    artifact: PathBuf,
    /// `one` (target at (0, 5) m), `two` ((0, 3) then (3, 0) m) or a scenario YAML file.
    #[arg(long, default_value = "one")]
    scenario: String,
    /// Number of trials (initial heading and sensor noise vary by seed).
    #[arg(long, default_value_t = 30)]
    trials: usize,
    /// Longest trial (simulated seconds).
    #[arg(long, default_value_t = 300.0)]
    seconds: f64,
    /// Seed of headings and noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Where to write trajectories.svg, mae.svg and length.svg.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Where to write one CSV per trial of its sampled points (time, position, yaw, up
    /// axis, target, state).
    #[arg(long)]
    trace: Option<PathBuf>,
    /// Machine-readable output.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let params = ChaseParams {
        trials: a.trials,
        seconds: a.seconds,
        seed: a.seed,
        ..Default::default()
    };
    let artifact = Artifact::load(&a.artifact)?;
    let scenario = Scenario::named(&a.scenario)?;
    let c = trainer::chase::chase(&artifact, &scenario, &params)?;
    let files = a
        .out
        .as_deref()
        .map(|dir| trainer::chase::plots(&c, dir))
        .transpose()?;
    let traces = a
        .trace
        .as_deref()
        .map(|dir| trainer::chase::write_traces(&c, dir))
        .transpose()?;
    crate::print_or_json(&c, a.json);
    if !a.json {
        files
            .iter()
            .flatten()
            .for_each(|f| trainer::say!("wrote {}", f.display()));
        if let (Some(dir), Some(t)) = (&a.trace, traces) {
            trainer::say!("wrote {} traces, {}/trial_*.csv", t.len(), dir.display());
        }
    }
    Ok(())
}
