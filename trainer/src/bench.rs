//! Simulation throughput on the workload evolution really produces, as `trainer bench` reports it.
//!
//! A workload is a list of [`Case`]s read from files: a body file (a random Revolve2-style CPG,
//! seed 42, no target), a robot artifact (each of its brains alone: `rotate` without a target,
//! the others towards the paper's evaluation target (5, 0) m), or a population file written by
//! `trainer export DIR --population` (each individual's phase-1 brain with the run's target and
//! steering, as phase 1 evaluated it). A directory stands for its `*.yaml` files, by name.

use crate::error::{Result, TrainerError};
use crate::store::RunStore;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::controller::Brain;
use robot::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::{Path, PathBuf};

/// One simulation of the benchmark: a body, one brain, with or without a target.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Where it came from (file, and individual or brain).
    pub name: String,
    /// The body.
    pub body: Body,
    /// The brain that drives it.
    pub brain: Brain,
    /// The target the brain sees, if any (m).
    pub target: Option<[f64; 2]>,
}

/// A population file: the bodies and brains of a run's final phase-1 population.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Population {
    /// The run and generation it was taken from.
    pub source: String,
    /// The physics the run was evaluated with.
    pub physics: PhysicsConfig,
    /// One case per individual.
    pub cases: Vec<Case>,
}

/// The final phase-1 population of a run as a [`Population`].
pub fn population(store: &RunStore, dir: &Path) -> Result<Population> {
    let params = store.params()?;
    let state = crate::inspect::final_state(store)?;
    let cases = state
        .population
        .iter()
        .map(|ind| {
            let body = params
                .body
                .develop(ind.body.as_ref().expect("phase-1 individuals have bodies"));
            let weights = params.brain.develop(&ind.brain, &body);
            Case {
                name: format!("individual {}", ind.id),
                brain: Brain {
                    weights,
                    steering: Some(params.evaluation.steering),
                },
                body,
                target: Some(params.evaluation.target),
            }
        })
        .collect();
    Ok(Population {
        source: format!("{} generation {}", dir.display(), state.generation),
        physics: params.evaluation.physics.clone(),
        cases,
    })
}

fn read(path: &Path) -> Result<String> {
    yaml_guard::read(path).map_err(|source| TrainerError::Io {
        what: format!("cannot read {}", path.display()),
        source,
    })
}

/// The cases of a file or directory (see the module docs).
pub fn load(path: &Path) -> Result<Vec<Case>> {
    if path.is_dir() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(path)
            .map_err(|source| TrainerError::Io {
                what: format!("cannot list {}", path.display()),
                source,
            })?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
            .collect();
        files.sort();
        let mut cases = Vec::new();
        for f in files {
            cases.extend(load(&f)?);
        }
        return Ok(cases);
    }
    let text = read(path)?;
    let file = path.display();
    let top: serde_yaml::Value = yaml_guard::from_str(&text).map_err(|e| TrainerError::InvalidParams {
        name: file.to_string(),
        problem: e.to_string(),
    })?;
    if top.get("controller").is_some() {
        let a = Artifact::from_yaml(&text)?;
        let goal = [5.0, 0.0];
        return Ok(a
            .controller
            .brains
            .iter()
            .map(|(task, brain)| Case {
                name: format!("{file} {task}"),
                body: a.body.clone(),
                brain: brain.clone(),
                target: (task != robot::controller::ROTATE).then_some(goal),
            })
            .collect());
    }
    if top.get("cases").is_some() {
        let p: Population = serde_yaml::from_value(top).map_err(|e| TrainerError::InvalidParams {
            name: file.to_string(),
            problem: e.to_string(),
        })?;
        return Ok(p
            .cases
            .into_iter()
            .map(|c| Case {
                name: format!("{file} {}", c.name),
                ..c
            })
            .collect());
    }
    let body = Body::from_yaml(&text)?;
    let weights = CpgWeights::random(&body, &mut ChaCha8Rng::seed_from_u64(42), 1.0);
    Ok(vec![Case {
        name: file.to_string(),
        body,
        brain: Brain {
            weights,
            steering: None,
        },
        target: None,
    }])
}

/// What one case measured.
#[derive(Debug, Clone, Serialize)]
pub struct Measure {
    /// Median thread CPU seconds per evaluation.
    pub cpu_seconds: f64,
    /// The most physics steps per control period the run needed.
    pub physics_steps: u32,
    /// Whether the run ended valid.
    pub valid: bool,
    /// Ground distance from start to end (m), to compare physics settings.
    pub displacement: f64,
}

/// Simulates `case` for `seconds` with `physics`, `repeat` times on this thread.
pub fn measure(case: &Case, physics: &PhysicsConfig, seconds: f64, repeat: usize) -> Result<Measure> {
    let controller = MultiBrain::single("gait", case.brain.clone());
    let scenario = Scenario {
        targets: case.target.into_iter().collect(),
        ..Scenario::one_target()
    };
    let mut times = Vec::with_capacity(repeat);
    let mut last = None;
    for _ in 0..repeat.max(1) {
        let t0 = cpu_time::ThreadTime::now();
        let traj = simulate(&case.body, &controller, &scenario, seconds, physics)?;
        times.push(t0.elapsed().as_secs_f64());
        last = Some(traj);
    }
    times.sort_by(f64::total_cmp);
    let traj = last.expect("at least one run");
    Ok(Measure {
        cpu_seconds: times[times.len() / 2],
        physics_steps: traj.steps_per_control,
        valid: traj.is_valid(),
        displacement: traj.displacement(),
    })
}

/// Mean, median and 90th percentile (nearest rank) of `xs`.
pub fn summary(xs: &[f64]) -> [f64; 3] {
    if xs.is_empty() {
        return [f64::NAN; 3];
    }
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let rank = |q: f64| v[((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1];
    let median = if v.len() % 2 == 1 {
        v[v.len() / 2]
    } else {
        0.5 * (v[v.len() / 2 - 1] + v[v.len() / 2])
    };
    [v.iter().sum::<f64>() / v.len() as f64, median, rank(0.9)]
}

/// A physics setting named on the command line: `default`, `dec15` (the default of
/// 2026-12-15), `legacy` or a YAML file.
pub fn physics_named(name: &str) -> Result<PhysicsConfig> {
    let p = match name {
        "default" => PhysicsConfig::default(),
        "dec15" => PhysicsConfig::dec15(),
        "legacy" => PhysicsConfig::legacy(),
        file => yaml_guard::from_str(&read(Path::new(file))?).map_err(|e| TrainerError::InvalidParams {
            name: file.into(),
            problem: e.to_string(),
        })?,
    };
    p.validate().map_err(|problem| TrainerError::InvalidParams {
        name: name.into(),
        problem,
    })?;
    Ok(p)
}

/// What `trainer bench` reads when given no path: the committed workload.
pub const DEFAULT_WORKLOAD: [&str; 3] = ["params/workload", "params/robots", "params/bodies"];

/// One case measured with every physics setting.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// The case's name.
    pub name: String,
    /// Index of the path (set) it came from in [`Report::sets`].
    pub set: usize,
    /// Hinges of its body.
    pub hinges: usize,
    /// One measure per physics setting, in [`Report::physics`] order.
    pub runs: Vec<Measure>,
}

/// A whole benchmark: every case under every physics setting.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Simulated seconds per evaluation.
    pub seconds: f64,
    /// Repetitions per case (the median is kept).
    pub repeat: usize,
    /// The physics settings by name.
    pub physics: Vec<(String, PhysicsConfig)>,
    /// The paths the cases came from.
    pub sets: Vec<String>,
    /// Every case.
    pub rows: Vec<Row>,
}

/// Measures every case of `paths` with every setting, calling `each` after each case.
pub fn run(
    paths: &[PathBuf],
    physics: Vec<(String, PhysicsConfig)>,
    seconds: f64,
    repeat: usize,
    mut each: impl FnMut(&Row),
) -> Result<Report> {
    let mut rows = Vec::new();
    for (set, path) in paths.iter().enumerate() {
        for case in load(path)? {
            let runs = physics
                .iter()
                .map(|(_, p)| measure(&case, p, seconds, repeat))
                .collect::<Result<Vec<_>>>()?;
            let row = Row {
                name: case.name,
                set,
                hinges: case.body.hinge_count(),
                runs,
            };
            each(&row);
            rows.push(row);
        }
    }
    Ok(Report {
        seconds,
        repeat,
        physics,
        sets: paths.iter().map(|p| p.display().to_string()).collect(),
        rows,
    })
}

impl fmt::Display for Row {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:<58} {:>2} hinges", self.name, self.hinges)?;
        for m in &self.runs {
            let flag = if m.valid { ' ' } else { '!' };
            write!(
                f,
                " | {:6.3} CPU-s x{}{flag} {:6.3} m",
                m.cpu_seconds, m.physics_steps, m.displacement
            )?;
        }
        Ok(())
    }
}

impl Report {
    /// Mean, median and p90 of CPU seconds under setting `k`, over the rows `keep` accepts.
    pub fn stats(&self, k: usize, keep: impl Fn(&Row) -> bool) -> [f64; 3] {
        let xs: Vec<f64> = self
            .rows
            .iter()
            .filter(|r| keep(r))
            .map(|r| r.runs[k].cpu_seconds)
            .collect();
        summary(&xs)
    }
}

impl fmt::Display for Report {
    /// Per setting: the whole set's and each path's mean, median and p90; with two settings,
    /// the speed-up of the second over the first.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "CPU-s per {} s evaluation (mean / median / p90):",
            self.seconds
        )?;
        for (k, (name, _)) in self.physics.iter().enumerate() {
            let [mean, median, p90] = self.stats(k, |_| true);
            writeln!(
                f,
                "{name:>10}: all {} cases {mean:.3} / {median:.3} / {p90:.3}",
                self.rows.len()
            )?;
            for (s, set) in self.sets.iter().enumerate() {
                let n = self.rows.iter().filter(|r| r.set == s).count();
                let [mean, median, p90] = self.stats(k, |r| r.set == s);
                writeln!(f, "{:>10}  {set} ({n}): {mean:.3} / {median:.3} / {p90:.3}", "")?;
            }
        }
        if let [(a, _), (b, _)] = &self.physics[..] {
            let ratios: Vec<f64> = self
                .rows
                .iter()
                .map(|r| r.runs[0].cpu_seconds / r.runs[1].cpu_seconds)
                .collect();
            let [_, median, _] = summary(&ratios);
            let least = ratios.iter().copied().fold(f64::INFINITY, f64::min);
            writeln!(
                f,
                "{b} is {:.2}x as fast as {a} on the mean; per case median {median:.2}x, least {least:.2}x",
                self.stats(0, |_| true)[0] / self.stats(1, |_| true)[0]
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::summary;

    #[test]
    fn summary_is_mean_median_and_nearest_rank_p90() {
        let ten: Vec<f64> = (1..=10).map(f64::from).collect();
        assert_eq!(summary(&ten), [5.5, 5.5, 9.0]);
        assert_eq!(summary(&[3.0, 1.0, 2.0]), [2.0, 2.0, 3.0]);
        assert!(summary(&[]).iter().all(|x| x.is_nan()));
    }
}
