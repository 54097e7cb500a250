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
    let state = store
        .load_state(crate::run::EVOLVE)?
        .ok_or_else(|| TrainerError::Store {
            path: store.path().display().to_string(),
            problem: "phase 1 has not stored a generation yet".into(),
        })?;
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
    std::fs::read_to_string(path).map_err(|source| TrainerError::Io {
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
    let top: serde_yaml::Value = serde_yaml::from_str(&text).map_err(|e| TrainerError::InvalidParams {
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
                target: (task != "rotate").then_some(goal),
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

/// A physics setting named on the command line: `default`, `legacy` or a YAML file.
pub fn physics_named(name: &str) -> Result<PhysicsConfig> {
    let p = match name {
        "default" => PhysicsConfig::default(),
        "legacy" => PhysicsConfig::legacy(),
        file => serde_yaml::from_str(&read(Path::new(file))?).map_err(|e| TrainerError::InvalidParams {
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
