//! Activation functions of CPPN nodes, in MultiNEAT's forms (`src/NeuralNetwork.cpp`).
//!
//! `slope` is MultiNEAT's per-node `A`; the shift `B` is always 0 there (Revolve2's
//! parameters), so it is left out. Signed functions map into [-1, 1].

use serde::{Deserialize, Serialize};

/// What a CPPN node does to the weighted sum `x` of its inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Activation {
    /// `tanh(slope * x)` (MultiNEAT TANH).
    Tanh,
    /// `sin(slope * x)` (SIGNED_SINE).
    Sine,
    /// `2 exp(-slope * x^2) - 1` (SIGNED_GAUSS).
    Gauss,
    /// `1` if `x > 0`, else `-1` (SIGNED_STEP).
    Step,
    /// `x` (LINEAR).
    Linear,
    /// `1 / (1 + exp(-slope * x))` (UNSIGNED_SIGMOID).
    Sigmoid,
}

impl Activation {
    /// Every activation, in declaration order.
    pub const ALL: [Activation; 6] = [
        Activation::Tanh,
        Activation::Sine,
        Activation::Gauss,
        Activation::Step,
        Activation::Linear,
        Activation::Sigmoid,
    ];

    /// The node's output for the weighted input sum `x`.
    pub fn apply(self, slope: f64, x: f64) -> f64 {
        match self {
            Activation::Tanh => (slope * x).tanh(),
            Activation::Sine => (slope * x).sin(),
            Activation::Gauss => 2.0 * (-slope * x * x).exp() - 1.0,
            Activation::Step => {
                if x > 0.0 {
                    1.0
                } else {
                    -1.0
                }
            }
            Activation::Linear => x,
            Activation::Sigmoid => 1.0 / (1.0 + (-slope * x).exp()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Activation::*;

    #[test]
    fn values_worked_by_hand() {
        assert_eq!(Tanh.apply(2.0, 0.5), 1f64.tanh());
        assert_eq!(Sine.apply(3.0, 0.5), 1.5f64.sin());
        assert_eq!(Gauss.apply(1.0, 0.0), 1.0);
        assert!((Gauss.apply(3.0, 1.0) - (2.0 * (-3f64).exp() - 1.0)).abs() < 1e-15);
        assert_eq!(Step.apply(1.0, 0.0), -1.0);
        assert_eq!(Step.apply(1.0, 1e-9), 1.0);
        assert_eq!(Linear.apply(5.0, -0.25), -0.25);
        assert_eq!(Sigmoid.apply(1.0, 0.0), 0.5);
    }
}
