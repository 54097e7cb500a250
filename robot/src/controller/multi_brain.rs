//! Several named CPG brains switched by a decision tree.

use super::decision_tree::{ANY, DecisionTree, Fig3, HeldTimes, Observation, Righting, STOP, Transition};
use crate::body::Body;
use crate::brain::{Cpg, CpgWeights};
use crate::error::{Result, RobotError};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One task's brain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Brain {
    /// The CPG weights.
    pub weights: CpgWeights,
    /// Steering exponent `p` of Fig. 2; `None` runs the brain blind to the target angle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steering: Option<f64>,
}

/// The multi-brain controller as data: named brains and the tree that switches them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MultiBrain {
    /// Brains by name (`stop` is reserved).
    pub brains: BTreeMap<String, Brain>,
    /// The decision tree.
    pub tree: DecisionTree,
}

/// The name of the paper's brain that turns on the spot to look around (Eq. 5), in every
/// controller, artifact and run database; the trainer's rotate task learns it.
pub const ROTATE: &str = "rotate";

/// The name of the paper's brain that walks to the target (Eq. 6); the follow task learns it.
pub const FOLLOW: &str = "follow";

/// The name of the brain that rights a robot lying on its back (the trainer's righting task).
pub const RIGHT: &str = "right";

impl MultiBrain {
    /// One brain, always active (used to evaluate a single task).
    pub fn single(name: &str, brain: Brain) -> Self {
        MultiBrain {
            brains: BTreeMap::from([(name.to_string(), brain)]),
            tree: DecisionTree::single(name),
        }
    }

    /// The paper's two-brain controller with the default Fig. 3 tree: `rotate` until the target
    /// is within 0.2 rad, then `follow` (steered, p = 1); back to `rotate` beyond 0.8 rad or after
    /// 1 s without a sighting; stop within 0.3 m of the target.
    pub fn fig3(rotate: CpgWeights, follow: CpgWeights) -> Self {
        MultiBrain {
            brains: BTreeMap::from([
                (
                    ROTATE.to_string(),
                    Brain {
                        weights: rotate,
                        steering: None,
                    },
                ),
                (
                    FOLLOW.to_string(),
                    Brain {
                        weights: follow,
                        steering: Some(1.0),
                    },
                ),
            ]),
            tree: DecisionTree::fig3(ROTATE, FOLLOW, Fig3::default()),
        }
    }

    /// This controller with `brain` named `name` and `edges` as the tree's edges into and out
    /// of it ([`DecisionTree::with_edges`]); replaces a brain of that name and its edges.
    pub fn with_brain(mut self, name: &str, brain: Brain, edges: &[Transition]) -> Self {
        self.brains.insert(name.to_string(), brain);
        self.tree = self.tree.with_edges(name, edges);
        self
    }

    /// This controller with `brain` as its righting brain ([`RIGHT`]) and the tree's righting
    /// edges ([`DecisionTree::with_righting`]); replaces a righting brain it had.
    pub fn with_righting(self, brain: Brain, thresholds: Righting) -> Self {
        let edges = DecisionTree::righting_edges(RIGHT, &self.tree.initial, thresholds);
        self.with_brain(RIGHT, brain, &edges)
    }

    /// Checks names, the tree and every brain against `body`.
    pub fn validate(&self, body: &Body) -> Result<()> {
        if let Some(name) = [STOP, ANY].into_iter().find(|n| self.brains.contains_key(*n)) {
            return Err(RobotError::InvalidController(format!(
                "`{name}` is reserved and cannot name a brain"
            )));
        }
        self.tree
            .validate(self.brains.keys().map(String::as_str))
            .map_err(RobotError::InvalidController)?;
        for (name, b) in &self.brains {
            let named = |e| match e {
                RobotError::InvalidBrain { problem, .. } => RobotError::InvalidBrain {
                    name: Some(name.clone()),
                    problem,
                },
                e => e,
            };
            b.weights.validate(body).map_err(named)?;
            if let Some(p) = b.steering
                && (!p.is_finite() || p < 0.0)
            {
                return Err(named(RobotError::InvalidBrain {
                    name: None,
                    problem: format!("steering exponent is {p}; it must be finite and >= 0"),
                }));
            }
        }
        Ok(())
    }
}

/// What the controller decided in one step.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlOutput<'a> {
    /// Hinge position targets (rad), one per hinge.
    pub targets: &'a [f64],
    /// The active state (a brain name or `stop`).
    pub state: &'a str,
    /// True in the step in which the current target was marked reached.
    pub reached: bool,
}

/// A running multi-brain controller.
#[derive(Debug, Clone)]
pub struct Controller {
    names: Vec<String>,
    cpgs: Vec<Cpg>,
    steering: Vec<Option<f64>>,
    tree: DecisionTree,
    /// Index into `names`, or `None` for `stop`.
    active: Option<usize>,
    time_in_state: f64,
    held: HeldTimes,
    targets: Vec<f64>,
}

impl Controller {
    /// Compiles `spec` for `body` (validated first).
    pub fn new(body: &Body, spec: &MultiBrain) -> Result<Self> {
        spec.validate(body)?;
        let mut c = Controller {
            names: spec.brains.keys().cloned().collect(),
            cpgs: spec
                .brains
                .values()
                .map(|b| Cpg::new(body, &b.weights))
                .collect::<Result<_>>()?,
            steering: spec.brains.values().map(|b| b.steering).collect(),
            tree: spec.tree.clone(),
            active: None,
            time_in_state: 0.0,
            held: HeldTimes::default(),
            targets: vec![0.0; body.hinge_count()],
        };
        c.enter(&spec.tree.initial.clone());
        Ok(c)
    }

    fn enter(&mut self, state: &str) {
        self.active = self.names.iter().position(|n| n == state);
        if let Some(i) = self.active {
            self.cpgs[i].reset();
        }
        self.time_in_state = 0.0;
        self.held.reset();
    }

    /// The decision tree it runs.
    pub fn tree(&self) -> &DecisionTree {
        &self.tree
    }

    /// Sets one of the tree's thresholds ([`DecisionTree::set_threshold`]) from the next step on.
    pub fn set_threshold(&mut self, name: &str, value: f64) -> bool {
        self.tree.set_threshold(name, value)
    }

    /// The active state's name.
    pub fn state(&self) -> &str {
        self.active.map_or(STOP, |i| &self.names[i])
    }

    /// One control step of `dt` seconds: follow the tree, then advance the active brain.
    /// A newly entered brain starts from its initial oscillator state, as it did when learned.
    pub fn step(&mut self, obs: &Observation, dt: f64) -> ControlOutput<'_> {
        let mut reached = false;
        let state = self.active.map_or(STOP, |i| self.names[i].as_str());
        if let Some(t) = self.tree.fire(state, obs, self.time_in_state, &mut self.held, dt) {
            reached = t.reached;
            let to = t.to.clone();
            self.enter(&to);
        }
        match self.active {
            Some(i) => {
                let cpg = &mut self.cpgs[i];
                cpg.advance(dt);
                let alpha = self.steering[i].and_then(|_| obs.target.map(|t| t.angle));
                cpg.targets(alpha, self.steering[i].unwrap_or(0.0), &mut self.targets);
            }
            None => self.targets.fill(0.0),
        }
        self.time_in_state += dt;
        ControlOutput {
            targets: &self.targets,
            state: self.state(),
            reached,
        }
    }
}
