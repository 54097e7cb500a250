//! The CPG network of the paper's Eqs. 1-4, as an ODE.
//!
//! Per hinge `i` an oscillator of two neurons `x_i`, `y_i` and an output neuron:
//!
//! ```text
//! dx_i/dt = w_yx_i * y_i + bias_x_i + sum_j w_ji * x_j      (Eqs. 1, 3; j over neighbours)
//! dy_i/dt = w_xy_i * x_i + bias_y_i                          (Eqs. 2, 4)
//! out_i   = tanh(w_out_i * x_i) * g_i(alpha)                 (tanh output neuron, Fig. 2 steering)
//! target_i = clamp(out_i * range, -range, range)             (rad)
//! ```
//!
//! The paper writes Eqs. 3-4 as a unit-step difference equation; we read them as the ODE they
//! discretise and integrate it with one classic 4-stage Runge-Kutta step per control period `dt`
//! (time in seconds, so a weight of 1 gives an angular frequency of 1 rad/s), then clip every
//! state to [-1, 1], exactly as Revolve2 does. Euler would spiral outwards on the undamped
//! oscillator; RK4 keeps its amplitude. Initial state: `x_i = +sqrt(2)/2`, `y_i = -sqrt(2)/2`
//! (Revolve2's). With `w_xy = -w_yx`, antisymmetric couplings and the output taken from `x`
//! this is Revolve2's CPG; the fixture test checks that.
//!
//! Steering (Fig. 2): `alpha` is the signed angle to the target, positive to the left. When the
//! target is on the left (`alpha > 0`) the outputs of the left hinges are multiplied by
//! `g(alpha) = ((pi - |alpha|) / pi)^p`, when on the right those of the right hinges; hinges on
//! the midline and all hinges without a visible target are not affected. A hinge is left or
//! right by the sign of its joint anchor's lateral (y) coordinate in the core frame.

use crate::body::{Body, ModuleGeometry};
use crate::error::{Result, RobotError};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// The weights of one hinge's oscillator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Oscillator {
    /// Weight from `y` to `x` (1/s).
    pub w_yx: f64,
    /// Weight from `x` to `y` (1/s).
    pub w_xy: f64,
    /// Gain of the tanh output neuron (dimensionless).
    #[serde(default = "one")]
    pub w_out: f64,
    /// Constant drive of `x` (1/s).
    #[serde(default)]
    pub bias_x: f64,
    /// Constant drive of `y` (1/s).
    #[serde(default)]
    pub bias_y: f64,
}

fn one() -> f64 {
    1.0
}

/// A directed coupling from hinge `from`'s `x` neuron to hinge `to`'s `x` neuron.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coupling {
    /// Source hinge index.
    pub from: usize,
    /// Target hinge index.
    pub to: usize,
    /// Weight (1/s).
    pub weight: f64,
}

/// All weights of a CPG brain: one oscillator per hinge (in the body's hinge order) plus
/// couplings between neighbouring hinges. This is the data a task's brain is.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CpgWeights {
    /// One per hinge.
    pub oscillators: Vec<Oscillator>,
    /// Between neighbouring hinges (see [`Body::hinge_neighbours`]).
    #[serde(default)]
    pub couplings: Vec<Coupling>,
}

impl CpgWeights {
    /// Random oscillating weights for `body`, like Revolve2's random CPG: per hinge
    /// `w_yx = w`, `w_xy = -w` with `w` uniform in `[-scale, scale]` (so every oscillator
    /// oscillates, at |w| rad/s), output gains 1, no biases, and one coupling each way between
    /// every pair of neighbouring hinges, uniform in `[-scale, scale]`.
    pub fn random(body: &Body, rng: &mut impl rand::RngExt, scale: f64) -> Self {
        let mut w = || rng.random_range(-scale..=scale);
        let oscillators = (0..body.hinge_count())
            .map(|_| {
                let v = w();
                Oscillator {
                    w_yx: v,
                    w_xy: -v,
                    w_out: 1.0,
                    bias_x: 0.0,
                    bias_y: 0.0,
                }
            })
            .collect();
        let mut couplings = Vec::new();
        for (a, b) in body.hinge_neighbours() {
            couplings.push(Coupling {
                from: a,
                to: b,
                weight: w(),
            });
            couplings.push(Coupling {
                from: b,
                to: a,
                weight: w(),
            });
        }
        CpgWeights {
            oscillators,
            couplings,
        }
    }

    /// Checks that the weights fit `body`: one oscillator per hinge, couplings only between
    /// distinct neighbouring hinges, every number finite. The error names the field.
    pub fn validate(&self, body: &Body) -> Result<()> {
        let bad = |problem: String| Err(RobotError::InvalidBrain { name: None, problem });
        let n = body.hinge_count();
        if self.oscillators.len() != n {
            return bad(format!(
                "{} oscillators for a body with {n} hinges",
                self.oscillators.len()
            ));
        }
        for (i, o) in self.oscillators.iter().enumerate() {
            for (field, v) in [
                ("w_yx", o.w_yx),
                ("w_xy", o.w_xy),
                ("w_out", o.w_out),
                ("bias_x", o.bias_x),
                ("bias_y", o.bias_y),
            ] {
                if !v.is_finite() {
                    return bad(format!("oscillators[{i}].{field} is {v}, not a finite number"));
                }
            }
        }
        let neighbours = body.hinge_neighbours();
        for (k, c) in self.couplings.iter().enumerate() {
            if !c.weight.is_finite() {
                return bad(format!(
                    "couplings[{k}].weight is {}, not a finite number",
                    c.weight
                ));
            }
            if c.from >= n || c.to >= n {
                return bad(format!(
                    "couplings[{k}] joins hinges {} and {}, but there are {n}",
                    c.from, c.to
                ));
            }
            let pair = (c.from.min(c.to), c.from.max(c.to));
            if c.from == c.to || !neighbours.contains(&pair) {
                return bad(format!(
                    "couplings[{k}] joins hinges {} and {}, which are not neighbours",
                    c.from, c.to
                ));
            }
        }
        Ok(())
    }

    /// The couplings of the vector layout ([`CpgWeights::from_vector`]), in order: each pair
    /// of neighbouring hinges `a -> b`, then `b -> a` ([`Body::hinge_neighbours`]'s order).
    pub fn vector_couplings(body: &Body) -> Vec<(usize, usize)> {
        let pairs = body.hinge_neighbours().into_iter();
        pairs.flat_map(|(a, b)| [(a, b), (b, a)]).collect()
    }

    /// The length of a weight vector for `body`: 5 per hinge plus 2 per neighbouring pair.
    pub fn vector_len(body: &Body) -> usize {
        5 * body.hinge_count() + Self::vector_couplings(body).len()
    }

    /// The weights of `v` for `body`, in the vector layout: per hinge `w_yx, w_xy, w_out,
    /// bias_x, bias_y`, then one weight per coupling of [`CpgWeights::vector_couplings`]. The
    /// layout a direct search of a brain (CMA-ES) and the Python package's vectors use.
    pub fn from_vector(body: &Body, v: &[f64]) -> Result<Self> {
        let (n, ends) = (body.hinge_count(), Self::vector_couplings(body));
        let want = 5 * n + ends.len();
        if v.len() != want {
            return Err(RobotError::InvalidBrain {
                name: None,
                problem: format!(
                    "a brain vector for this body has {want} values ({n} hinges x 5 + {} couplings), found {}",
                    ends.len(),
                    v.len()
                ),
            });
        }
        let oscillators = v[..5 * n]
            .chunks(5)
            .map(|o| Oscillator {
                w_yx: o[0],
                w_xy: o[1],
                w_out: o[2],
                bias_x: o[3],
                bias_y: o[4],
            })
            .collect();
        let couplings = ends
            .into_iter()
            .zip(&v[5 * n..])
            .map(|((from, to), &weight)| Coupling { from, to, weight })
            .collect();
        let weights = CpgWeights {
            oscillators,
            couplings,
        };
        weights.validate(body)?;
        Ok(weights)
    }

    /// These weights as a vector for `body` ([`CpgWeights::from_vector`]'s layout); an error
    /// when they do not fit the body or their couplings are not the layout's.
    pub fn to_vector(&self, body: &Body) -> Result<Vec<f64>> {
        self.validate(body)?;
        let have: Vec<(usize, usize)> = self.couplings.iter().map(|c| (c.from, c.to)).collect();
        if have != Self::vector_couplings(body) {
            return Err(RobotError::InvalidBrain {
                name: None,
                problem: "these couplings are not every pair of neighbouring hinges both ways in order: the brain has no vector".into(),
            });
        }
        let mut v = Vec::with_capacity(Self::vector_len(body));
        for o in &self.oscillators {
            v.extend([o.w_yx, o.w_xy, o.w_out, o.bias_x, o.bias_y]);
        }
        v.extend(self.couplings.iter().map(|c| c.weight));
        Ok(v)
    }
}

/// Which side of the body a hinge is on, for steering.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Lateral coordinate > 0.
    Left,
    /// On the midline.
    Middle,
    /// Lateral coordinate < 0.
    Right,
}

/// The steering factor `((pi - |alpha|) / pi)^p` of Fig. 2, in [0, 1].
pub fn steering_gain(alpha: f64, p: f64) -> f64 {
    ((PI - alpha.abs().min(PI)) / PI).powf(p)
}

/// A running CPG network: weights compiled for a body plus its state.
#[derive(Debug, Clone)]
pub struct Cpg {
    osc: Vec<Oscillator>,
    couplings: Vec<Coupling>,
    sides: Vec<Side>,
    range: f64,
    /// `x` then `y`, 2n values.
    state: Vec<f64>,
    /// RK4 scratch (k1..k4 and the stage state), kept so a control step allocates nothing.
    scratch: [Vec<f64>; 5],
}

impl Cpg {
    /// Compiles `weights` for `body` (validated first).
    pub fn new(body: &Body, weights: &CpgWeights) -> Result<Self> {
        weights.validate(body)?;
        let geometry = ModuleGeometry::of(body);
        let sides = geometry
            .hinges
            .iter()
            .map(|h| {
                if h.anchor[1] > 1e-9 {
                    Side::Left
                } else if h.anchor[1] < -1e-9 {
                    Side::Right
                } else {
                    Side::Middle
                }
            })
            .collect();
        let mut cpg = Cpg {
            osc: weights.oscillators.clone(),
            couplings: weights.couplings.clone(),
            sides,
            range: body.servo().range,
            state: Vec::new(),
            scratch: Default::default(),
        };
        cpg.reset();
        Ok(cpg)
    }

    /// Number of hinges.
    pub fn len(&self) -> usize {
        self.osc.len()
    }

    /// True for a body without hinges.
    pub fn is_empty(&self) -> bool {
        self.osc.is_empty()
    }

    /// Side of each hinge.
    pub fn sides(&self) -> &[Side] {
        &self.sides
    }

    /// Back to the initial state `x = sqrt(2)/2`, `y = -sqrt(2)/2`.
    pub fn reset(&mut self) {
        let n = self.osc.len();
        self.state = vec![FRAC_1_SQRT_2; 2 * n];
        self.state[n..].fill(-FRAC_1_SQRT_2);
    }

    /// The state: `x` of every hinge, then `y`.
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    fn derivative(osc: &[Oscillator], couplings: &[Coupling], s: &[f64], out: &mut [f64]) {
        let n = osc.len();
        for (i, o) in osc.iter().enumerate() {
            out[i] = o.w_yx * s[n + i] + o.bias_x;
            out[n + i] = o.w_xy * s[i] + o.bias_y;
        }
        for c in couplings {
            out[c.to] += c.weight * s[c.from];
        }
    }

    /// Advances the oscillators by `dt` seconds (one RK4 step, then clipping to [-1, 1]).
    pub fn advance(&mut self, dt: f64) {
        let m = self.state.len();
        let [k1, k2, k3, k4, tmp] = &mut self.scratch;
        for v in [&mut *k1, &mut *k2, &mut *k3, &mut *k4, &mut *tmp] {
            v.resize(m, 0.0);
        }
        let (osc, cpl, state) = (&self.osc, &self.couplings, &mut self.state);
        let stage = |k: &[f64], h: f64, tmp: &mut Vec<f64>| {
            for ((t, s), d) in tmp.iter_mut().zip(state.iter()).zip(k) {
                *t = s + h * d;
            }
        };
        Self::derivative(osc, cpl, state, k1);
        stage(k1, dt / 2.0, tmp);
        Self::derivative(osc, cpl, tmp, k2);
        stage(k2, dt / 2.0, tmp);
        Self::derivative(osc, cpl, tmp, k3);
        stage(k3, dt, tmp);
        Self::derivative(osc, cpl, tmp, k4);
        for (j, s) in state.iter_mut().enumerate() {
            *s = (*s + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])).clamp(-1.0, 1.0);
        }
    }

    /// Hinge targets (rad) from the current state, steered by `alpha` (rad, positive left)
    /// with exponent `p` when a target is visible.
    pub fn targets(&self, alpha: Option<f64>, p: f64, out: &mut Vec<f64>) {
        out.clear();
        let gain = alpha.map(|a| (a, steering_gain(a, p)));
        for (i, o) in self.osc.iter().enumerate() {
            let mut v = (o.w_out * self.state[i]).tanh();
            if let Some((a, g)) = gain {
                let side = self.sides[i];
                if (a > 0.0 && side == Side::Left) || (a < 0.0 && side == Side::Right) {
                    v *= g;
                }
            }
            out.push((v * self.range).clamp(-self.range, self.range));
        }
    }
}
