//! A genome compiled into a feed-forward network (a CPPN) and evaluated.

use super::activation::Activation;
use super::genome::{Genome, NodeKind};

/// One non-input node in evaluation order: its activation and its incoming links
/// `links[first..first + count]`.
#[derive(Debug, Clone)]
struct Neuron {
    activation: Activation,
    slope: f64,
    first: usize,
    count: usize,
}

/// A compiled CPPN: the genome's enabled connections in topological order. Evaluating is
/// one pass: every node takes the weighted sum of its sources and applies its activation
/// (MultiNEAT's `ActivateAllLayers`, which is plain feed-forward evaluation on an acyclic net).
#[derive(Debug, Clone)]
pub struct Cppn {
    inputs: usize,
    neurons: Vec<Neuron>,
    /// `(value slot of the source, weight)`.
    links: Vec<(usize, f64)>,
    /// Value slot of each output, in output order.
    output_slots: Vec<usize>,
    values: Vec<f64>,
    out: Vec<f64>,
}

impl Cppn {
    /// Compiles `genome` (disabled genes are left out).
    pub fn new(genome: &Genome) -> Self {
        let order: Vec<u32> = genome
            .topological_order(true)
            .into_iter()
            .filter(|&id| genome.node(id).is_some_and(|n| n.kind != NodeKind::Input))
            .collect();
        // Value slots: inputs by id, then the other nodes in evaluation order.
        let slot_of = |id: u32| {
            if (id as usize) < genome.inputs() {
                id as usize
            } else {
                genome.inputs()
                    + order
                        .iter()
                        .position(|&o| o == id)
                        .expect("every node is ordered")
            }
        };
        let mut neurons = Vec::with_capacity(order.len());
        let mut links = Vec::new();
        for &id in &order {
            let node = genome.node(id).expect("ordered nodes exist");
            let first = links.len();
            for c in genome.connections().iter().filter(|c| c.enabled && c.to == id) {
                links.push((slot_of(c.from), c.weight));
            }
            neurons.push(Neuron {
                activation: node.activation,
                slope: node.slope,
                first,
                count: links.len() - first,
            });
        }
        let output_slots = (0..genome.outputs())
            .map(|o| slot_of((genome.inputs() + o) as u32))
            .collect();
        Cppn {
            inputs: genome.inputs(),
            values: vec![0.0; genome.inputs() + neurons.len()],
            out: vec![0.0; genome.outputs()],
            neurons,
            links,
            output_slots,
        }
    }

    /// Number of inputs the CPPN takes.
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// The outputs for `inputs`.
    ///
    /// # Panics
    /// When `inputs` does not have [`Cppn::inputs`] values.
    pub fn eval(&mut self, inputs: &[f64]) -> &[f64] {
        assert_eq!(inputs.len(), self.inputs, "CPPN input count");
        self.values[..self.inputs].copy_from_slice(inputs);
        for (k, n) in self.neurons.iter().enumerate() {
            let sum: f64 = self.links[n.first..n.first + n.count]
                .iter()
                .map(|&(s, w)| self.values[s] * w)
                .sum();
            self.values[self.inputs + k] = n.activation.apply(n.slope, sum);
        }
        for (o, &s) in self.out.iter_mut().zip(&self.output_slots) {
            *o = self.values[s];
        }
        &self.out
    }
}
