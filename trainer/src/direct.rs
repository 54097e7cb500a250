//! The direct search of a brain (`learn.search: cma`): CMA-ES ([`evo::cma`]) on the CPG
//! weight vector itself ([`CpgWeights::from_vector`]'s layout) instead of NEAT on the CPPN
//! that gives it, for the task's own objective and the budget the CPPN's phase would have
//! (`learn.population + learn.generations x learn.offspring` evaluations). `trainer extend`
//! runs it (docs/DECISIONS.md, Righting: where the CPPN did not find a righting brain, this
//! search of the same vector did).
//!
//! The run directory holds `cma.json`, written after every generation: the robot extended,
//! the parameters, the search's whole state and its best, so a stopped run continues bit for
//! bit from its last generation. Generation g draws its candidates from a ChaCha8 stream seeded
//! with [`derive_seed`]`(seed, phase, g)`; the candidates are evaluated in parallel and their
//! scores kept in order, so the result does not depend on the threads.

use crate::error::{Result, TrainerError};
use crate::evaluate::Evaluation;
use crate::evolution::derive_seed;
use crate::layout::RunDir;
use crate::phase::PhaseName;
use crate::progress::{GenerationStart, GenerationSummary};
use crate::run::{RunOptions, pool};
use crate::store::GenerationStats;
use crate::write_atomic;
use evo::cma::Cma;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use robot::body::Body;
use robot::brain::CpgWeights;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// The step size CMA-ES starts with, from the zero vector (weights of a few 1/s, the CPPN's
/// range with `brain.weight_scale` 1 to 3).
pub const SIGMA0: f64 = 1.0;

/// The file of a direct search in its run directory.
pub const FILE: &str = "cma.json";

/// The best candidate a search evaluated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Best {
    /// The weight vector.
    pub x: Vec<f64>,
    /// Its score (the task's objective).
    pub score: f64,
    /// False when the physics guard declared one of its simulations invalid.
    pub valid: bool,
    /// The generation that drew it (0 first).
    pub generation: u32,
    /// Evaluations before it, plus one: its number in the run.
    pub evaluation: usize,
}

/// A direct search's run, as stored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DirectRun {
    /// The robot extended (its artifact's YAML).
    pub extends: String,
    /// The parameters (YAML).
    pub params: String,
    /// Evaluations the run may make.
    pub budget: usize,
    /// Evaluations made.
    pub evaluations: usize,
    /// The search's state after its last generation.
    pub state: Cma,
    /// The best evaluated so far: valid first, then the higher score, then the earlier.
    pub best: Option<Best>,
    /// Per generation: the best and the mean score, and the invalid candidates.
    pub history: Vec<(f64, f64, usize)>,
}

impl DirectRun {
    /// The run in `dir`, continued if it extends the same robot under the same parameters, or
    /// a new one; a directory holding another run is refused.
    pub fn open(dir: &RunDir, extends: &str, params: &str, dim: usize, budget: usize) -> Result<Self> {
        let path = dir.path().join(FILE);
        let refuse = |what: &str| {
            Err(TrainerError::Params(format!(
                "{} holds {what}; choose another --out",
                dir.path().display()
            )))
        };
        if dir.has_run() {
            return refuse("a run database (a CPPN search or the protocol), not a direct search");
        }
        if !path.exists() {
            let state = Cma::new(vec![0.0; dim], SIGMA0)?;
            if budget < state.strategy.lambda {
                return Err(TrainerError::InvalidParams {
                    name: "learn".into(),
                    problem: format!(
                        "a CMA-ES search of {dim} weights draws {} a generation, and learn.population + learn.generations x learn.offspring allows {budget}",
                        state.strategy.lambda
                    ),
                });
            }
            return Ok(DirectRun {
                extends: extends.into(),
                params: params.into(),
                budget,
                evaluations: 0,
                state,
                best: None,
                history: Vec::new(),
            });
        }
        let text = std::fs::read_to_string(&path).map_err(|source| TrainerError::Io {
            what: format!("reading {}", path.display()),
            source,
        })?;
        let run: DirectRun = serde_json::from_str(&text)
            .map_err(|e| TrainerError::Params(format!("{}: {e}", path.display())))?;
        match () {
            _ if run.extends != extends => refuse("a direct search of another robot"),
            _ if run.params != params => refuse("a direct search under other parameters"),
            _ => Ok(run),
        }
    }

    /// Runs generations until the next would pass the budget, storing each in `dir`.
    pub fn run(
        &mut self,
        dir: &RunDir,
        phase: &PhaseName,
        seed: u64,
        body: &Body,
        evaluate: &(dyn Fn(CpgWeights) -> Evaluation + Sync),
        opts: &RunOptions,
    ) -> Result<()> {
        let lambda = self.state.strategy.lambda;
        let generations = u32::try_from(self.budget / lambda).unwrap_or(u32::MAX);
        let pool = pool(opts.threads)?;
        while self.evaluations + lambda <= self.budget {
            let generation = self.state.generation;
            opts.progress.generation_started(&GenerationStart {
                phase: phase.clone(),
                generation,
                generations: generations.saturating_sub(1),
                evaluations: lambda,
                eta: None,
            });
            let t0 = Instant::now();
            let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(seed, &phase.to_string(), generation.into()));
            let xs = self.state.ask(&mut rng);
            let evaluations: Vec<Evaluation> = pool.install(|| {
                xs.par_iter()
                    .map(|x| {
                        let weights = CpgWeights::from_vector(body, x).expect("CMA-ES draws finite vectors");
                        let e = evaluate(weights);
                        opts.progress.evaluated();
                        e
                    })
                    .collect()
            });
            self.told(&xs, &evaluations);
            let stats = GenerationStats {
                evaluations: lambda,
                seconds: t0.elapsed().as_secs_f64(),
            };
            write_atomic(
                &dir.path().join(FILE),
                &serde_json::to_string(self).expect("plain data"),
            )?;
            let &(best, mean, invalid) = self.history.last().expect("just told");
            opts.progress.generation_done(&GenerationSummary {
                phase: phase.clone(),
                generation,
                objectives: vec![("score".into(), best, mean)],
                invalid,
                stats,
            });
        }
        opts.progress.phase_done(phase);
        Ok(())
    }

    /// One generation's candidates and their evaluations into the state, the best, the history.
    fn told(&mut self, xs: &[Vec<f64>], evaluations: &[Evaluation]) {
        let scores: Vec<f64> = evaluations.iter().map(|e| e.objectives[0]).collect();
        let generation = self.state.generation;
        for (k, (x, e)) in xs.iter().zip(evaluations).enumerate() {
            let better = match &self.best {
                None => true,
                Some(b) => (e.valid, e.objectives[0]) > (b.valid, b.score),
            };
            if better {
                self.best = Some(Best {
                    x: x.clone(),
                    score: e.objectives[0],
                    valid: e.valid,
                    generation,
                    evaluation: self.evaluations + k + 1,
                });
            }
        }
        let best = scores.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mean = scores.iter().sum::<f64>() / scores.len() as f64;
        let invalid = evaluations.iter().filter(|e| !e.valid).count();
        self.history.push((best, mean, invalid));
        self.evaluations += xs.len();
        self.state.tell(xs, &scores);
    }
}
