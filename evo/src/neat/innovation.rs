//! Innovation numbers, shared by every genome of one kind (body or brain) for a whole run.
//!
//! A connection between the same two nodes always gets the same innovation number, and
//! splitting the same connection always makes the same node id, in whichever genome and
//! generation it happens (NEAT's historical markings, kept for the run rather than reset every
//! generation, so that crossover aligns genes that have the same origin). The tracker is
//! part of a run's state and is stored with it: a resumed run continues the same numbering.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Hands out node ids and connection innovation numbers for genomes with fixed inputs and outputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TrackerFile", into = "TrackerFile")]
pub struct InnovationTracker {
    inputs: usize,
    outputs: usize,
    next_node: u32,
    next_innovation: u32,
    connections: BTreeMap<(u32, u32), u32>,
    splits: BTreeMap<u32, u32>,
}

impl InnovationTracker {
    /// A tracker for genomes with `inputs` input nodes (ids `0..inputs`) and `outputs` output
    /// nodes (ids `inputs..inputs + outputs`). The input-to-output connections of the initial
    /// genome get innovations `0..inputs * outputs`, input-major.
    pub fn new(inputs: usize, outputs: usize) -> Self {
        let mut t = InnovationTracker {
            inputs,
            outputs,
            next_node: (inputs + outputs) as u32,
            next_innovation: 0,
            connections: BTreeMap::new(),
            splits: BTreeMap::new(),
        };
        for i in 0..inputs as u32 {
            for o in 0..outputs as u32 {
                t.connection(i, inputs as u32 + o);
            }
        }
        t
    }

    /// Number of input nodes of the genomes this tracker numbers.
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// Number of output nodes of the genomes this tracker numbers.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// The innovation number of the connection `from -> to`, new if it was never seen.
    pub fn connection(&mut self, from: u32, to: u32) -> u32 {
        let next = &mut self.next_innovation;
        *self.connections.entry((from, to)).or_insert_with(|| {
            *next += 1;
            *next - 1
        })
    }

    /// The id of the node made by splitting connection `innovation`, new if never split before.
    pub fn split(&mut self, innovation: u32) -> u32 {
        let next = &mut self.next_node;
        *self.splits.entry(innovation).or_insert_with(|| {
            *next += 1;
            *next - 1
        })
    }

    /// A node id never used before (for a genome that already holds the split's usual node).
    pub fn fresh_node(&mut self) -> u32 {
        self.next_node += 1;
        self.next_node - 1
    }

    /// Node ids handed out so far (inputs and outputs included).
    pub fn node_count(&self) -> u32 {
        self.next_node
    }

    /// Connection innovation numbers handed out so far.
    pub fn innovation_count(&self) -> u32 {
        self.next_innovation
    }
}

/// The stored form: maps as lists, since JSON keys must be strings.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct TrackerFile {
    inputs: usize,
    outputs: usize,
    next_node: u32,
    next_innovation: u32,
    /// `[from, to, innovation]`.
    connections: Vec<[u32; 3]>,
    /// `[split innovation, node]`.
    splits: Vec<[u32; 2]>,
}

impl TryFrom<TrackerFile> for InnovationTracker {
    type Error = String;
    fn try_from(f: TrackerFile) -> Result<Self, String> {
        let t = InnovationTracker {
            inputs: f.inputs,
            outputs: f.outputs,
            next_node: f.next_node,
            next_innovation: f.next_innovation,
            connections: f.connections.iter().map(|&[a, b, i]| ((a, b), i)).collect(),
            splits: f.splits.iter().map(|&[c, n]| (c, n)).collect(),
        };
        let max_node = t
            .connections
            .keys()
            .flat_map(|&(a, b)| [a, b])
            .chain(t.splits.values().copied());
        if max_node.max().is_some_and(|n| n >= t.next_node) || t.next_node < (t.inputs + t.outputs) as u32 {
            return Err(format!(
                "innovation tracker: next_node {} is already in use",
                t.next_node
            ));
        }
        if t.connections.values().any(|&i| i >= t.next_innovation) {
            return Err(format!(
                "innovation tracker: next_innovation {} is already in use",
                t.next_innovation
            ));
        }
        if t.connections.len() != f.connections.len() || t.splits.len() != f.splits.len() {
            return Err("innovation tracker: a connection or split is listed twice".into());
        }
        Ok(t)
    }
}

impl From<InnovationTracker> for TrackerFile {
    fn from(t: InnovationTracker) -> Self {
        TrackerFile {
            inputs: t.inputs,
            outputs: t.outputs,
            next_node: t.next_node,
            next_innovation: t.next_innovation,
            connections: t.connections.iter().map(|(&(a, b), &i)| [a, b, i]).collect(),
            splits: t.splits.iter().map(|(&c, &n)| [c, n]).collect(),
        }
    }
}
