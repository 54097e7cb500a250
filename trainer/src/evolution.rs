//! The (mu + lambda) generation loop shared by both phases.
//!
//! Generation 0 is `mu` random individuals. Each later generation: `lambda` children, each from
//! two parents chosen by tournament (NSGA-II's crowded comparison in phase 1, fitness in
//! phase 2), by crossover and then one mutation of each genome; the children are evaluated in
//! parallel; survivors are chosen from parents + children by NSGA-II (phase 1) or by
//! tournament (phase 2). The population is kept sorted by individual id.
//!
//! Determinism: every random draw of generation `g` comes from an RNG derived from
//! `(seed, phase name, g)`; breeding runs on one thread in a fixed order (it updates the
//! innovation trackers); evaluation depends only on the genomes. So the results do not depend
//! on the number of threads, and a run resumed from a stored [`State`] continues exactly as
//! an uninterrupted one would.

use crate::evaluate::Evaluation;
use crate::params::PhaseParams;
use evo::neat::{Genome, InnovationTracker, NeatParams};
use evo::selection::{Ranking, nsga2_survivors, tournament, tournament_survivors};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// One evaluated individual.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Individual {
    /// Unique within a run, in order of birth.
    pub id: u64,
    /// The generation it was born in (0: the initial population).
    pub generation: u32,
    /// Ids of its parents (none for the initial population).
    pub parents: Option<[u64; 2]>,
    /// The body genome (phase 1 only; in phase 2 the body is fixed).
    pub body: Option<Genome>,
    /// The brain genome (HyperNEAT CPPN).
    pub brain: Genome,
    /// What its evaluation measured.
    pub evaluation: Evaluation,
}

/// Everything a generation leaves behind; enough to continue the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// The last completed generation.
    pub generation: u32,
    /// The survivors, sorted by id.
    pub population: Vec<Individual>,
    /// Innovation numbers of body genomes (phase 1 only).
    pub body_tracker: Option<InnovationTracker>,
    /// Innovation numbers of brain genomes.
    pub brain_tracker: InnovationTracker,
    /// The id the next individual gets.
    pub next_id: u64,
}

impl State {
    /// The objectives of the population, in population order.
    pub fn objectives(&self) -> Vec<Vec<f64>> {
        self.population
            .iter()
            .map(|i| i.evaluation.objectives.clone())
            .collect()
    }
}

/// How survivors are chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Survivors {
    /// NSGA-II: fronts, then crowding distance (phase 1).
    Nsga2,
    /// `mu` rounds of a tournament of this size on the single objective (phase 2).
    Tournament(usize),
}

/// One phase's loop: sizes, operators and the evaluation.
pub struct Phase<'a> {
    /// Name, part of every RNG derivation (`evolve`, `learn:rotate`...).
    pub name: String,
    /// Run seed.
    pub seed: u64,
    /// Population, offspring, generations, tournament size.
    pub sizes: PhaseParams,
    /// Mutation parameters.
    pub neat: NeatParams,
    /// Whether individuals carry a body genome (phase 1).
    pub evolve_body: bool,
    /// Survivor selection.
    pub survivors: Survivors,
    /// Evaluates (body genome, brain genome); must be a pure function of the genomes.
    pub evaluate: &'a (dyn Fn(Option<&Genome>, &Genome) -> Evaluation + Sync),
    /// Called once per finished evaluation (progress bars); from any thread.
    pub progress: &'a (dyn Fn() + Sync),
}

/// A seed derived from the run seed and a path of labels (SplitMix64 finaliser over FNV-1a).
pub fn derive_seed(seed: u64, label: &str, index: u64) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in label.bytes().chain(index.to_le_bytes()).chain(seed.to_le_bytes()) {
        h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
    }
    let mut z = h.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

impl Phase<'_> {
    fn rng(&self, generation: u32) -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(derive_seed(self.seed, &self.name, u64::from(generation)))
    }

    fn evaluate_all(
        &self,
        genomes: Vec<(Option<Genome>, Genome)>,
    ) -> Vec<(Option<Genome>, Genome, Evaluation)> {
        genomes
            .into_par_iter()
            .map(|(body, brain)| {
                let e = (self.evaluate)(body.as_ref(), &brain);
                (self.progress)();
                (body, brain, e)
            })
            .collect()
    }

    /// Generation 0: `population` random individuals with ids from `first_id`, evaluated.
    pub fn initial(&self, first_id: u64) -> State {
        let mut rng = self.rng(0);
        let mut body_tracker = self
            .evolve_body
            .then(|| InnovationTracker::new(crate::encoding::BODY_INPUTS, crate::encoding::BODY_OUTPUTS));
        let mut brain_tracker =
            InnovationTracker::new(crate::encoding::BRAIN_INPUTS, crate::encoding::BRAIN_OUTPUTS);
        let genomes: Vec<(Option<Genome>, Genome)> = (0..self.sizes.population)
            .map(|_| {
                let body = body_tracker.as_mut().map(|t| {
                    Genome::random(t, &self.neat, crate::encoding::BODY_OUTPUT_ACTIVATION, &mut rng)
                });
                let brain = Genome::random(
                    &mut brain_tracker,
                    &self.neat,
                    crate::encoding::BRAIN_OUTPUT_ACTIVATION,
                    &mut rng,
                );
                (body, brain)
            })
            .collect();
        let population = self
            .evaluate_all(genomes)
            .into_iter()
            .enumerate()
            .map(|(k, (body, brain, evaluation))| Individual {
                id: first_id + k as u64,
                generation: 0,
                parents: None,
                body,
                brain,
                evaluation,
            })
            .collect::<Vec<_>>();
        State {
            generation: 0,
            next_id: first_id + population.len() as u64,
            population,
            body_tracker,
            brain_tracker,
        }
    }

    /// One generation after `state`: the new state and the children born in it.
    pub fn step(&self, state: &State) -> (State, Vec<Individual>) {
        let generation = state.generation + 1;
        let mut rng = self.rng(generation);
        let mut body_tracker = state.body_tracker.clone();
        let mut brain_tracker = state.brain_tracker.clone();
        let ranking = Ranking::of(&state.objectives());
        let mut parents = Vec::with_capacity(self.sizes.offspring);
        let genomes: Vec<(Option<Genome>, Genome)> = (0..self.sizes.offspring)
            .map(|_| {
                let a = &state.population[tournament(&ranking, self.sizes.tournament, &mut rng)];
                let b = &state.population[tournament(&ranking, self.sizes.tournament, &mut rng)];
                parents.push([a.id, b.id]);
                let body = match (&a.body, &b.body, body_tracker.as_mut()) {
                    (Some(x), Some(y), Some(t)) => {
                        let mut g = x.crossover(y, &mut rng);
                        g.mutate(t, &self.neat, &mut rng);
                        Some(g)
                    }
                    _ => None,
                };
                let mut brain = a.brain.crossover(&b.brain, &mut rng);
                brain.mutate(&mut brain_tracker, &self.neat, &mut rng);
                (body, brain)
            })
            .collect();
        let children: Vec<Individual> = self
            .evaluate_all(genomes)
            .into_iter()
            .zip(parents)
            .enumerate()
            .map(|(k, ((body, brain, evaluation), parents))| Individual {
                id: state.next_id + k as u64,
                generation,
                parents: Some(parents),
                body,
                brain,
                evaluation,
            })
            .collect();
        let pool: Vec<&Individual> = state.population.iter().chain(&children).collect();
        let keep = match self.survivors {
            Survivors::Nsga2 => {
                let points: Vec<Vec<f64>> = pool.iter().map(|i| i.evaluation.objectives.clone()).collect();
                nsga2_survivors(&points, self.sizes.population)
            }
            Survivors::Tournament(k) => {
                let fitness: Vec<f64> = pool.iter().map(|i| i.evaluation.objectives[0]).collect();
                tournament_survivors(&fitness, self.sizes.population, k, &mut rng)
            }
        };
        let population: Vec<Individual> = keep.into_iter().map(|i| pool[i].clone()).collect();
        let next = State {
            generation,
            next_id: state.next_id + children.len() as u64,
            population,
            body_tracker,
            brain_tracker,
        };
        (next, children)
    }
}
