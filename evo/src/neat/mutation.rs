//! NEAT mutations with MultiNEAT's operators and Revolve2's parameters (FACTS.md section 5).
//!
//! Like MultiNEAT's `Mutate`, one call applies exactly one operator, drawn by roulette over the
//! operator probabilities; an operator that cannot apply (nothing to remove, no hidden node to
//! change) is redrawn, up to [`MAX_DRAWS`] times.

use super::activation::Activation;
use super::genome::{ConnectionGene, Genome, NodeGene, NodeKind};
use super::innovation::InnovationTracker;
use crate::{EvoError, Result};
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// How many operator draws one [`Genome::mutate`] call makes before giving up.
pub const MAX_DRAWS: usize = 16;

/// NEAT's mutation parameters. Defaults are Revolve2's MultiNEAT parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NeatParams {
    /// Relative probability of adding a connection (MultiNEAT `MutateAddLinkProb`).
    pub add_connection: f64,
    /// Relative probability of splitting a connection with a new node (`MutateAddNeuronProb`).
    pub add_node: f64,
    /// Relative probability of mutating the weights (`MutateWeightsProb`).
    pub weights: f64,
    /// Relative probability of removing a connection (`MutateRemLinkProb`).
    pub remove_connection: f64,
    /// Relative probability of changing a hidden node's activation (`MutateNeuronActivationTypeProb`).
    pub activation: f64,
    /// Weights are kept in `[-max_weight, max_weight]` (`MaxWeight`).
    pub max_weight: f64,
    /// A perturbation adds a uniform draw from `[-perturb_power, perturb_power]` (`WeightMutationMaxPower`).
    pub perturb_power: f64,
    /// A replacement draws uniformly from `[-replace_power, replace_power]` (`WeightReplacementMaxPower`);
    /// so does a new connection.
    pub replace_power: f64,
    /// In a weight mutation, each weight is replaced with this probability, else perturbed
    /// (`WeightReplacementRate`).
    pub replace_rate: f64,
    /// Activations a hidden node can get, equally likely (Revolve2: tanh, step, gauss, sine, linear).
    pub hidden_activations: Vec<Activation>,
    /// New hidden nodes draw their slope uniformly from this range (`MinActivationA`, `MaxActivationA`).
    pub slope_range: [f64; 2],
    /// Mutations applied to the initial genome to make a random one (Revolve2: 5).
    pub initial_mutations: usize,
}

impl Default for NeatParams {
    fn default() -> Self {
        NeatParams {
            add_connection: 0.08,
            add_node: 0.01,
            weights: 0.90,
            remove_connection: 0.02,
            activation: 0.03,
            max_weight: 8.0,
            perturb_power: 0.2,
            replace_power: 1.0,
            replace_rate: 0.2,
            hidden_activations: vec![
                Activation::Tanh,
                Activation::Step,
                Activation::Gauss,
                Activation::Sine,
                Activation::Linear,
            ],
            slope_range: [0.05, 6.0],
            initial_mutations: 5,
        }
    }
}

impl NeatParams {
    /// The slope of output nodes: the middle of [`NeatParams::slope_range`] (MultiNEAT's 3.025).
    pub fn output_slope(&self) -> f64 {
        0.5 * (self.slope_range[0] + self.slope_range[1])
    }

    /// Checks every parameter; the error names it (`neat.<field>`).
    pub fn validate(&self) -> Result<()> {
        let bad = |name: &str, problem: String| {
            Err(EvoError::InvalidParams {
                name: format!("neat.{name}"),
                problem,
            })
        };
        let probabilities = [
            ("add_connection", self.add_connection),
            ("add_node", self.add_node),
            ("weights", self.weights),
            ("remove_connection", self.remove_connection),
            ("activation", self.activation),
            ("replace_rate", self.replace_rate),
        ];
        for (name, p) in probabilities {
            if !(0.0..=1.0).contains(&p) {
                return bad(name, format!("must be a probability in [0, 1], found {p}"));
            }
        }
        if probabilities[..5].iter().all(|&(_, p)| p == 0.0) {
            return bad("weights", "every operator has probability 0".into());
        }
        for (name, v) in [
            ("max_weight", self.max_weight),
            ("perturb_power", self.perturb_power),
            ("replace_power", self.replace_power),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, format!("must be a finite number > 0, found {v}"));
            }
        }
        if self.hidden_activations.is_empty() {
            return bad("hidden_activations", "needs at least one activation".into());
        }
        let [lo, hi] = self.slope_range;
        if !(lo.is_finite() && hi.is_finite() && 0.0 < lo && lo <= hi) {
            return bad(
                "slope_range",
                format!("must be [low, high] with 0 < low <= high, found [{lo}, {hi}]"),
            );
        }
        Ok(())
    }
}

/// The operator a [`Genome::mutate`] call applied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Mutation {
    /// A new connection between two unconnected nodes, keeping the network feed-forward.
    AddConnection,
    /// An enabled connection split by a new hidden node.
    AddNode,
    /// Every weight perturbed or replaced.
    Weights,
    /// One connection gene deleted (and hidden nodes left without any gene).
    RemoveConnection,
    /// One hidden node's activation changed.
    Activation,
}

impl Genome {
    /// A random genome: the initial genome after `params.initial_mutations` mutations
    /// (Revolve2's random CPPN).
    pub fn random(
        tracker: &mut InnovationTracker,
        params: &NeatParams,
        output: Activation,
        rng: &mut impl RngExt,
    ) -> Self {
        let mut g = Genome::initial(tracker, output, params.output_slope());
        for _ in 0..params.initial_mutations {
            g.mutate(tracker, params, rng);
        }
        g
    }

    /// Applies one mutation operator drawn by roulette; returns it, or `None` when
    /// [`MAX_DRAWS`] draws found nothing applicable. The genome stays valid.
    pub fn mutate(
        &mut self,
        tracker: &mut InnovationTracker,
        params: &NeatParams,
        rng: &mut impl RngExt,
    ) -> Option<Mutation> {
        let table = [
            (Mutation::AddConnection, params.add_connection),
            (Mutation::AddNode, params.add_node),
            (Mutation::Weights, params.weights),
            (Mutation::RemoveConnection, params.remove_connection),
            (Mutation::Activation, params.activation),
        ];
        let total: f64 = table.iter().map(|t| t.1).sum();
        for _ in 0..MAX_DRAWS {
            let mut r = rng.random_range(0.0..total);
            let mut op = Mutation::Weights;
            for &(m, p) in &table {
                if p > 0.0 {
                    op = m;
                    if r < p {
                        break;
                    }
                    r -= p;
                }
            }
            let applied = match op {
                Mutation::AddConnection => self.add_connection(tracker, params, rng),
                Mutation::AddNode => self.add_node(tracker, params, rng),
                Mutation::Weights => self.mutate_weights(params, rng),
                Mutation::RemoveConnection => self.remove_connection(rng),
                Mutation::Activation => self.change_activation(params, rng),
            };
            if applied {
                debug_assert!(self.validate().is_ok(), "{op:?} broke the genome");
                return Some(op);
            }
        }
        None
    }

    fn add_connection(
        &mut self,
        tracker: &mut InnovationTracker,
        params: &NeatParams,
        rng: &mut impl RngExt,
    ) -> bool {
        let mut candidates = Vec::new();
        for from in self.nodes().iter().filter(|n| n.kind != NodeKind::Output) {
            for to in self.nodes().iter().filter(|n| n.kind != NodeKind::Input) {
                let exists = self
                    .connections()
                    .iter()
                    .any(|c| c.from == from.id && c.to == to.id);
                if from.id != to.id && !exists && !self.reaches(to.id, from.id) {
                    candidates.push((from.id, to.id));
                }
            }
        }
        if candidates.is_empty() {
            return false;
        }
        let (from, to) = candidates[rng.random_range(0..candidates.len())];
        let weight = rng.random_range(-params.replace_power..=params.replace_power);
        self.insert_connection(tracker, from, to, weight);
        true
    }

    fn insert_connection(&mut self, tracker: &mut InnovationTracker, from: u32, to: u32, weight: f64) {
        let gene = ConnectionGene {
            innovation: tracker.connection(from, to),
            from,
            to,
            weight,
            enabled: true,
        };
        let at = self
            .connections()
            .partition_point(|c| c.innovation < gene.innovation);
        self.connections_mut().insert(at, gene);
    }

    fn add_node(
        &mut self,
        tracker: &mut InnovationTracker,
        params: &NeatParams,
        rng: &mut impl RngExt,
    ) -> bool {
        let enabled: Vec<usize> = (0..self.connections().len())
            .filter(|&i| self.connections()[i].enabled)
            .collect();
        if enabled.is_empty() {
            return false;
        }
        let k = enabled[rng.random_range(0..enabled.len())];
        let old = self.connections()[k];
        self.connections_mut()[k].enabled = false;
        let mut id = tracker.split(old.innovation);
        if self.node(id).is_some() {
            id = tracker.fresh_node();
        }
        let activation = params.hidden_activations[rng.random_range(0..params.hidden_activations.len())];
        let [lo, hi] = params.slope_range;
        let slope = rng.random_range(lo..=hi);
        let at = self.nodes().partition_point(|n| n.id < id);
        self.nodes_mut().insert(
            at,
            NodeGene {
                id,
                kind: NodeKind::Hidden,
                activation,
                slope,
            },
        );
        // NEAT's split: weight 1 into the new node, the old weight out of it.
        self.insert_connection(tracker, old.from, id, 1.0);
        self.insert_connection(tracker, id, old.to, old.weight);
        true
    }

    fn mutate_weights(&mut self, params: &NeatParams, rng: &mut impl RngExt) -> bool {
        if self.connections().is_empty() {
            return false;
        }
        for c in self.connections_mut() {
            c.weight = if rng.random_bool(params.replace_rate) {
                rng.random_range(-params.replace_power..=params.replace_power)
            } else {
                c.weight + rng.random_range(-params.perturb_power..=params.perturb_power)
            }
            .clamp(-params.max_weight, params.max_weight);
        }
        true
    }

    fn remove_connection(&mut self, rng: &mut impl RngExt) -> bool {
        if self.connections().is_empty() {
            return false;
        }
        let k = rng.random_range(0..self.connections().len());
        self.connections_mut().remove(k);
        // A hidden node no gene refers to any more is gone too.
        let used: Vec<u32> = self.connections().iter().flat_map(|c| [c.from, c.to]).collect();
        self.nodes_mut()
            .retain(|n| n.kind != NodeKind::Hidden || used.contains(&n.id));
        true
    }

    fn change_activation(&mut self, params: &NeatParams, rng: &mut impl RngExt) -> bool {
        let hidden: Vec<usize> = (0..self.nodes().len())
            .filter(|&i| self.nodes()[i].kind == NodeKind::Hidden)
            .collect();
        if hidden.is_empty() {
            return false;
        }
        let k = hidden[rng.random_range(0..hidden.len())];
        let current = self.nodes()[k].activation;
        let others: Vec<Activation> = params
            .hidden_activations
            .iter()
            .copied()
            .filter(|&a| a != current)
            .collect();
        if others.is_empty() {
            return false;
        }
        self.nodes_mut()[k].activation = others[rng.random_range(0..others.len())];
        true
    }
}
