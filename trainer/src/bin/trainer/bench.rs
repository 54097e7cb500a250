//! `trainer bench`: every case with a physics (and a second one to compare), a line each,
//! then the summary.

use std::path::PathBuf;
use trainer::Result;
use trainer::bench::{DEFAULT_WORKLOAD, physics_named};

#[derive(clap::Args)]
pub struct Args {
    /// Body files, artifacts, population files or directories of them (default: the
    /// committed workload, params/workload, params/robots and params/bodies).
    paths: Vec<PathBuf>,
    /// Simulated seconds per evaluation.
    #[arg(long, default_value_t = 50.0)]
    seconds: f64,
    /// Repetitions per case (the median is reported), 1 to 1000.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u16).range(1..=1000))]
    repeat: u16,
    /// The physics: `default`, `dec15` (the default of 2026-12-15), `legacy` or a YAML file of `PhysicsConfig`.
    #[arg(long, default_value = "default")]
    physics: String,
    /// A second physics measured side by side on every case (the ratio is printed).
    #[arg(long)]
    compare: Option<String>,
    /// Machine-readable output.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let defaults: Vec<PathBuf> = DEFAULT_WORKLOAD.iter().map(PathBuf::from).collect();
    let paths = if a.paths.is_empty() {
        &defaults[..]
    } else {
        &a.paths[..]
    };
    let settings = std::iter::once(a.physics.as_str())
        .chain(a.compare.as_deref())
        .map(|n| Ok((n.to_string(), physics_named(n)?)))
        .collect::<Result<Vec<_>>>()?;
    let json = a.json;
    let report = trainer::bench::run(paths, settings, a.seconds, a.repeat.into(), |row| {
        if !json {
            trainer::say!("{row}");
        }
    })?;
    if json {
        trainer::say!("{}", serde_json::to_string_pretty(&report).expect("plain values"));
    } else {
        trainer::say_raw!("{report}");
    }
    Ok(())
}
