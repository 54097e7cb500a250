//! NEAT genomes: node genes and connection genes with innovation numbers.

use super::activation::Activation;
use super::innovation::InnovationTracker;
use crate::{EvoError, Result};
use serde::{Deserialize, Serialize};

/// What a node is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NodeKind {
    /// Takes one input value as it is.
    Input,
    /// Gives one output value.
    Output,
    /// Made by splitting a connection.
    Hidden,
}

/// A node: its id (the innovation number of nodes), kind and activation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeGene {
    /// Node id: inputs `0..inputs`, outputs next, hidden nodes from the tracker.
    pub id: u32,
    /// Input, output or hidden.
    pub kind: NodeKind,
    /// The node's activation function (unused on inputs).
    pub activation: Activation,
    /// MultiNEAT's activation slope `A` (unused on inputs).
    pub slope: f64,
}

/// A connection gene.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectionGene {
    /// Historical marking, the same for the same `from -> to` in every genome of a run.
    pub innovation: u32,
    /// Source node id.
    pub from: u32,
    /// Target node id.
    pub to: u32,
    /// Weight.
    pub weight: f64,
    /// Disabled genes are inherited but not expressed (a split connection is disabled).
    pub enabled: bool,
}

/// A NEAT genome for a feed-forward CPPN. Nodes are sorted by id, connections by innovation;
/// every instance satisfies [`Genome::validate`] (construction and deserialisation check it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "GenomeFile")]
pub struct Genome {
    inputs: usize,
    outputs: usize,
    nodes: Vec<NodeGene>,
    connections: Vec<ConnectionGene>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GenomeFile {
    inputs: usize,
    outputs: usize,
    nodes: Vec<NodeGene>,
    connections: Vec<ConnectionGene>,
}

impl TryFrom<GenomeFile> for Genome {
    type Error = EvoError;
    fn try_from(f: GenomeFile) -> Result<Self> {
        Genome::from_parts(f.inputs, f.outputs, f.nodes, f.connections)
    }
}

impl Genome {
    /// The starting genome of NEAT (and of Revolve2's random CPPN before its mutations):
    /// every input connected to every output with weight 0, no hidden nodes; outputs use
    /// `output` with slope `output_slope`.
    pub fn initial(tracker: &mut InnovationTracker, output: Activation, output_slope: f64) -> Self {
        let (inputs, outputs) = (tracker.inputs(), tracker.outputs());
        let mut nodes: Vec<NodeGene> = (0..inputs as u32)
            .map(|id| NodeGene {
                id,
                kind: NodeKind::Input,
                activation: Activation::Linear,
                slope: 1.0,
            })
            .collect();
        nodes.extend((0..outputs as u32).map(|o| NodeGene {
            id: inputs as u32 + o,
            kind: NodeKind::Output,
            activation: output,
            slope: output_slope,
        }));
        let mut connections = Vec::with_capacity(inputs * outputs);
        for from in 0..inputs as u32 {
            for o in 0..outputs as u32 {
                let to = inputs as u32 + o;
                connections.push(ConnectionGene {
                    innovation: tracker.connection(from, to),
                    from,
                    to,
                    weight: 0.0,
                    enabled: true,
                });
            }
        }
        connections.sort_by_key(|c| c.innovation);
        Genome {
            inputs,
            outputs,
            nodes,
            connections,
        }
    }

    /// A genome from its genes, sorted and then validated.
    pub fn from_parts(
        inputs: usize,
        outputs: usize,
        mut nodes: Vec<NodeGene>,
        mut connections: Vec<ConnectionGene>,
    ) -> Result<Self> {
        nodes.sort_by_key(|n| n.id);
        connections.sort_by_key(|c| c.innovation);
        let g = Genome {
            inputs,
            outputs,
            nodes,
            connections,
        };
        g.validate()?;
        Ok(g)
    }

    /// Number of input nodes.
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// Number of output nodes.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// Node genes, by id.
    pub fn nodes(&self) -> &[NodeGene] {
        &self.nodes
    }

    /// Connection genes, by innovation.
    pub fn connections(&self) -> &[ConnectionGene] {
        &self.connections
    }

    /// The node with id `id`.
    pub fn node(&self, id: u32) -> Option<&NodeGene> {
        self.nodes
            .binary_search_by_key(&id, |n| n.id)
            .ok()
            .map(|i| &self.nodes[i])
    }

    /// The connection gene with innovation `innovation`.
    pub fn connection(&self, innovation: u32) -> Option<&ConnectionGene> {
        self.connections
            .binary_search_by_key(&innovation, |c| c.innovation)
            .ok()
            .map(|i| &self.connections[i])
    }

    pub(crate) fn nodes_mut(&mut self) -> &mut Vec<NodeGene> {
        &mut self.nodes
    }

    pub(crate) fn connections_mut(&mut self) -> &mut Vec<ConnectionGene> {
        &mut self.connections
    }

    /// True when a path of connection genes (enabled or not) leads from node `from` to `to`
    /// (a node reaches itself).
    pub fn reaches(&self, from: u32, to: u32) -> bool {
        let mut stack = vec![from];
        let mut seen = vec![from];
        while let Some(n) = stack.pop() {
            if n == to {
                return true;
            }
            for c in self.connections.iter().filter(|c| c.from == n) {
                if !seen.contains(&c.to) {
                    seen.push(c.to);
                    stack.push(c.to);
                }
            }
        }
        false
    }

    /// Checks NEAT's rules: nodes sorted and unique, inputs `0..inputs` then outputs, hidden
    /// ids above them; connections sorted by unique innovation, between existing nodes, never
    /// into an input or out of an output, no self-loops, at most one gene per node pair, and
    /// no cycle (feed-forward); every number finite.
    pub fn validate(&self) -> Result<()> {
        let bad = |p: String| Err(EvoError::InvalidGenome(p));
        let fixed = self.inputs + self.outputs;
        if self.nodes.len() < fixed {
            return bad(format!(
                "{} nodes, fewer than {} inputs + {} outputs",
                self.nodes.len(),
                self.inputs,
                self.outputs
            ));
        }
        for (i, n) in self.nodes.iter().enumerate() {
            let want = if i < self.inputs {
                NodeKind::Input
            } else if i < fixed {
                NodeKind::Output
            } else {
                NodeKind::Hidden
            };
            if i < fixed && n.id != i as u32 {
                return bad(format!("node {i} has id {}, expected {i}", n.id));
            }
            if i > 0 && n.id <= self.nodes[i - 1].id {
                return bad(format!("node id {} is repeated or out of order", n.id));
            }
            if n.kind != want {
                return bad(format!("node {} is {:?}, expected {want:?}", n.id, n.kind));
            }
            if !n.slope.is_finite() {
                return bad(format!("node {} has slope {}", n.id, n.slope));
            }
        }
        let mut pairs = Vec::with_capacity(self.connections.len());
        for (i, c) in self.connections.iter().enumerate() {
            if i > 0 && c.innovation <= self.connections[i - 1].innovation {
                return bad(format!("innovation {} is repeated or out of order", c.innovation));
            }
            let (Some(from), Some(to)) = (self.node(c.from), self.node(c.to)) else {
                return bad(format!(
                    "connection {} joins {} -> {}, a node that does not exist",
                    c.innovation, c.from, c.to
                ));
            };
            if to.kind == NodeKind::Input || from.kind == NodeKind::Output || c.from == c.to {
                return bad(format!(
                    "connection {} runs {:?} {} -> {:?} {}",
                    c.innovation, from.kind, c.from, to.kind, c.to
                ));
            }
            if !c.weight.is_finite() {
                return bad(format!("connection {} has weight {}", c.innovation, c.weight));
            }
            pairs.push((c.from, c.to));
        }
        pairs.sort_unstable();
        if let Some(w) = pairs.windows(2).find(|w| w[0] == w[1]) {
            return bad(format!("two genes join {} -> {}", w[0].0, w[0].1));
        }
        if self.topological_order(false).len() != self.nodes.len() {
            return bad("the connections form a cycle".into());
        }
        Ok(())
    }

    /// Node ids in an order where every connection runs forwards (inputs first, ties by id);
    /// `enabled_only` ignores disabled genes. Shorter than the node list when there is a cycle.
    pub(crate) fn topological_order(&self, enabled_only: bool) -> Vec<u32> {
        let index = |id: u32| {
            self.nodes
                .binary_search_by_key(&id, |n| n.id)
                .unwrap_or(usize::MAX)
        };
        let mut incoming = vec![0usize; self.nodes.len()];
        let live = |c: &&ConnectionGene| !enabled_only || c.enabled;
        for c in self.connections.iter().filter(live) {
            if let Some(k) = incoming.get_mut(index(c.to)) {
                *k += 1;
            }
        }
        let mut order = Vec::with_capacity(self.nodes.len());
        let mut done = vec![false; self.nodes.len()];
        while let Some(next) = (0..self.nodes.len()).find(|&i| !done[i] && incoming[i] == 0) {
            done[next] = true;
            let id = self.nodes[next].id;
            order.push(id);
            for c in self.connections.iter().filter(live).filter(|c| c.from == id) {
                if let Some(k) = incoming.get_mut(index(c.to)) {
                    *k -= 1;
                }
            }
        }
        order
    }
}
