//! CMA-ES (Hansen's covariance matrix adaptation evolution strategy) for a vector of real
//! numbers, maximising one score: the direct search of a brain's weights where a CPPN does not
//! find them (docs/DECISIONS.md, Righting).
//!
//! The (mu/mu_w, lambda) strategy with rank-one and rank-mu updates and cumulative step-size
//! adaptation, with the default strategy parameters of Hansen's tutorial ("The CMA Evolution
//! Strategy: A Tutorial", 2016, Table 1 and Fig. 6). The covariance matrix is decomposed after
//! every generation (cyclic Jacobi; the dimensions here are tens). The whole state is data
//! ([`Cma`] serialises), so a stored generation continues bit for bit.

use crate::{EvoError, Result};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// The strategy parameters of a dimension (Hansen's defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Strategy {
    /// Offspring per generation: 4 + floor(3 ln n).
    pub lambda: usize,
    /// Recombination weights of the best `mu = lambda / 2`, positive, summing to 1.
    pub weights: Vec<f64>,
    /// The variance-effective selection mass, 1 / sum w_i^2.
    pub mueff: f64,
    /// Learning rate of the evolution path of the covariance matrix.
    pub cc: f64,
    /// Learning rate of the evolution path of the step size.
    pub cs: f64,
    /// Rank-one learning rate.
    pub c1: f64,
    /// Rank-mu learning rate.
    pub cmu: f64,
    /// Damping of the step size.
    pub damps: f64,
    /// E||N(0, I)||, approximated.
    pub chi_n: f64,
}

impl Strategy {
    /// Hansen's default parameters for dimension `n` (at least 1).
    pub fn new(n: usize) -> Self {
        let nf = n as f64;
        let lambda = 4 + (3.0 * nf.ln()).floor() as usize;
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=mu)
            .map(|i| (mu as f64 + 0.5).ln() - (i as f64).ln())
            .collect();
        let sum: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / sum).collect();
        let mueff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = (mueff + 2.0) / (nf + mueff + 5.0);
        let c1 = 2.0 / ((nf + 1.3).powi(2) + mueff);
        let cmu = (1.0 - c1).min(2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nf + 2.0).powi(2) + mueff));
        let damps = 1.0 + 2.0 * (((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        Strategy {
            lambda,
            weights,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chi_n,
        }
    }
}

/// The state of a run: the distribution N(mean, sigma^2 C) and its evolution paths.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cma {
    /// The strategy parameters.
    pub strategy: Strategy,
    /// Generations told so far.
    pub generation: u32,
    /// The distribution's mean.
    pub mean: Vec<f64>,
    /// The step size.
    pub sigma: f64,
    /// The covariance matrix, row-major n x n.
    pub c: Vec<f64>,
    /// Its eigenvectors (columns, row-major n x n) ...
    pub b: Vec<f64>,
    /// ... and the square roots of its eigenvalues.
    pub d: Vec<f64>,
    /// Evolution path of C.
    pub pc: Vec<f64>,
    /// Evolution path of sigma.
    pub ps: Vec<f64>,
}

impl Cma {
    /// A run from `mean` with step size `sigma` and C = I.
    pub fn new(mean: Vec<f64>, sigma: f64) -> Result<Self> {
        let n = mean.len();
        if n == 0 || !(sigma.is_finite() && sigma > 0.0) || mean.iter().any(|m| !m.is_finite()) {
            return Err(EvoError::InvalidParams {
                name: "cma".into(),
                problem: format!(
                    "needs a finite mean of at least one number and a step size > 0 (dimension {n}, sigma {sigma})"
                ),
            });
        }
        let eye: Vec<f64> = (0..n * n)
            .map(|k| if k / n == k % n { 1.0 } else { 0.0 })
            .collect();
        Ok(Cma {
            strategy: Strategy::new(n),
            generation: 0,
            mean,
            sigma,
            c: eye.clone(),
            b: eye,
            d: vec![1.0; n],
            pc: vec![0.0; n],
            ps: vec![0.0; n],
        })
    }

    /// The dimension.
    pub fn dim(&self) -> usize {
        self.mean.len()
    }

    /// This generation's `lambda` candidates, drawn from `rng`: mean + sigma B (D z).
    pub fn ask(&self, rng: &mut impl Rng) -> Vec<Vec<f64>> {
        let n = self.dim();
        (0..self.strategy.lambda)
            .map(|_| {
                let dz: Vec<f64> = self
                    .d
                    .iter()
                    .map(|d| {
                        let z: f64 = StandardNormal.sample(rng);
                        d * z
                    })
                    .collect();
                (0..n)
                    .map(|i| self.mean[i] + self.sigma * dot(&self.b[i * n..(i + 1) * n], &dz))
                    .collect()
            })
            .collect()
    }

    /// Updates the distribution from the candidates `xs` of [`Cma::ask`] and their `scores`
    /// (higher is better; ties keep the candidates' order).
    pub fn tell(&mut self, xs: &[Vec<f64>], scores: &[f64]) {
        let (n, s) = (self.dim(), self.strategy.clone());
        assert!(
            xs.len() == s.lambda && scores.len() == s.lambda,
            "one score per candidate"
        );
        let mut order: Vec<usize> = (0..xs.len()).collect();
        order.sort_by(|&a, &b| scores[b].total_cmp(&scores[a]));
        let old = self.mean.clone();
        let steps: Vec<Vec<f64>> = order[..s.weights.len()]
            .iter()
            .map(|&k| (0..n).map(|i| (xs[k][i] - old[i]) / self.sigma).collect())
            .collect();
        let yw: Vec<f64> = (0..n)
            .map(|i| s.weights.iter().zip(&steps).map(|(w, y)| w * y[i]).sum())
            .collect();
        for i in 0..n {
            self.mean[i] = old[i] + self.sigma * yw[i];
        }
        let whitened = self.inverse_sqrt_times(&yw);
        let ks = (s.cs * (2.0 - s.cs) * s.mueff).sqrt();
        for (p, w) in self.ps.iter_mut().zip(&whitened) {
            *p = (1.0 - s.cs) * *p + ks * w;
        }
        let g = f64::from(self.generation + 1);
        let ps_norm = dot(&self.ps, &self.ps).sqrt();
        let hsig =
            ps_norm / (1.0 - (1.0 - s.cs).powf(2.0 * g)).sqrt() / s.chi_n < 1.4 + 2.0 / (n as f64 + 1.0);
        let kc = (s.cc * (2.0 - s.cc) * s.mueff).sqrt();
        for (p, y) in self.pc.iter_mut().zip(&yw) {
            *p = (1.0 - s.cc) * *p + if hsig { kc * y } else { 0.0 };
        }
        let dh = if hsig { 0.0 } else { s.cc * (2.0 - s.cc) };
        for i in 0..n {
            for j in 0..n {
                let rank_mu: f64 = s.weights.iter().zip(&steps).map(|(w, y)| w * y[i] * y[j]).sum();
                let cij = &mut self.c[i * n + j];
                *cij = (1.0 - s.c1 - s.cmu) * *cij
                    + s.c1 * (self.pc[i] * self.pc[j] + dh * *cij)
                    + s.cmu * rank_mu;
            }
        }
        self.sigma *= ((s.cs / s.damps) * (ps_norm / s.chi_n - 1.0)).exp();
        (self.b, self.d) = eigen(&self.c, n);
        self.generation += 1;
    }

    /// C^(-1/2) v = B D^-1 B^T v.
    fn inverse_sqrt_times(&self, v: &[f64]) -> Vec<f64> {
        let n = self.dim();
        let bt_v: Vec<f64> = (0..n)
            .map(|k| (0..n).map(|i| self.b[i * n + k] * v[i]).sum::<f64>() / self.d[k])
            .collect();
        (0..n).map(|i| dot(&self.b[i * n..(i + 1) * n], &bt_v)).collect()
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The eigenvectors (columns of a row-major n x n matrix) of the symmetric `c` and the square
/// roots of its eigenvalues (floored at 1e-150, so that C^(-1/2) stays finite when rounding
/// makes C singular), by cyclic Jacobi rotations to convergence.
pub fn eigen(c: &[f64], n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut a = c.to_vec();
    let mut v: Vec<f64> = (0..n * n)
        .map(|k| if k / n == k % n { 1.0 } else { 0.0 })
        .collect();
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i * n + j].powi(2))
            .sum();
        let diag: f64 = (0..n).map(|i| a[i * n + i].powi(2)).sum();
        if off <= 1e-30 * diag.max(f64::MIN_POSITIVE) {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p * n + q];
                if apq == 0.0 {
                    continue;
                }
                let theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let (cs, sn) = (1.0 / (t * t + 1.0).sqrt(), t / (t * t + 1.0).sqrt());
                for k in 0..n {
                    let (akp, akq) = (a[k * n + p], a[k * n + q]);
                    a[k * n + p] = cs * akp - sn * akq;
                    a[k * n + q] = sn * akp + cs * akq;
                }
                for k in 0..n {
                    let (apk, aqk) = (a[p * n + k], a[q * n + k]);
                    a[p * n + k] = cs * apk - sn * aqk;
                    a[q * n + k] = sn * apk + cs * aqk;
                }
                for k in 0..n {
                    let (vkp, vkq) = (v[k * n + p], v[k * n + q]);
                    v[k * n + p] = cs * vkp - sn * vkq;
                    v[k * n + q] = sn * vkp + cs * vkq;
                }
            }
        }
    }
    let d = (0..n).map(|i| a[i * n + i].max(1e-300).sqrt()).collect();
    (v, d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn the_default_strategy_is_hansens_table_1_worked_by_hand() {
        // n = 10: lambda = 4 + floor(3 ln 10) = 4 + floor(6.908) = 10, mu = 5,
        // w'_i = ln 5.5 - ln i.
        let s = Strategy::new(10);
        assert_eq!(s.lambda, 10);
        let raw: Vec<f64> = (1..=5).map(|i| 5.5f64.ln() - f64::from(i).ln()).collect();
        let sum: f64 = raw.iter().sum();
        for (w, r) in s.weights.iter().zip(&raw) {
            assert!((w - r / sum).abs() < 1e-15);
        }
        // mueff = (sum w')^2 / sum w'^2 = 3.1672...
        let mueff = sum * sum / raw.iter().map(|r| r * r).sum::<f64>();
        assert!((s.mueff - mueff).abs() < 1e-12 && (mueff - 3.167_299).abs() < 1e-5);
        assert!((s.cs - (mueff + 2.0) / (10.0 + mueff + 5.0)).abs() < 1e-15);
        assert!((s.c1 - 2.0 / (11.3f64.powi(2) + mueff)).abs() < 1e-15);
        assert!((s.cc - (4.0 + mueff / 10.0) / (14.0 + 2.0 * mueff / 10.0)).abs() < 1e-15);
        let cmu = 2.0 * (mueff - 2.0 + 1.0 / mueff) / (144.0 + mueff);
        assert!((s.cmu - cmu).abs() < 1e-15);
        // damps = 1 + 2 max(0, sqrt((mueff - 1) / 11) - 1) + cs: the max is 0 here.
        assert!((s.damps - (1.0 + s.cs)).abs() < 1e-15);
        assert!((s.chi_n - 10f64.sqrt() * (1.0 - 1.0 / 40.0 + 1.0 / 2100.0)).abs() < 1e-15);
    }

    #[test]
    fn jacobi_gives_the_eigen_decomposition() {
        let c = [4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 1.0];
        let (b, d) = eigen(&c, 3);
        // B diag(d^2) B^T = C, B^T B = I
        for i in 0..3 {
            for j in 0..3 {
                let r: f64 = (0..3).map(|k| b[i * 3 + k] * d[k] * d[k] * b[j * 3 + k]).sum();
                assert!((r - c[i * 3 + j]).abs() < 1e-12, "{i} {j}: {r}");
                let o: f64 = (0..3).map(|k| b[k * 3 + i] * b[k * 3 + j]).sum();
                assert!((o - f64::from(u8::from(i == j))).abs() < 1e-12);
            }
        }
        // the trace is kept: 4 + 3 + 1
        assert!((d.iter().map(|x| x * x).sum::<f64>() - 8.0).abs() < 1e-12);
    }

    /// Evaluations until `f` (maximised, at most 0) is above -1e-10, at most `budget`.
    fn evaluations_to_solve(f: impl Fn(&[f64]) -> f64, n: usize, budget: usize, seed: u64) -> usize {
        let mut cma = Cma::new(vec![1.0; n], 0.5).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut used = 0;
        while used < budget {
            let xs = cma.ask(&mut rng);
            let scores: Vec<f64> = xs.iter().map(|x| f(x)).collect();
            used += xs.len();
            if scores.iter().any(|&s| s > -1e-10) {
                return used;
            }
            cma.tell(&xs, &scores);
        }
        used
    }

    fn sphere(x: &[f64]) -> f64 {
        -x.iter().map(|v| v * v).sum::<f64>()
    }

    /// The ellipsoid of condition 1e6, rotated so that its axes are not the coordinates'.
    fn rotated_ellipsoid(x: &[f64]) -> f64 {
        let n = x.len();
        let mut y = x.to_vec();
        for i in 0..n - 1 {
            let (a, b) = (y[i], y[i + 1]);
            (y[i], y[i + 1]) = ((a + b) / 2f64.sqrt(), (b - a) / 2f64.sqrt());
        }
        -y.iter()
            .enumerate()
            .map(|(i, v)| 1e6f64.powf(i as f64 / (n - 1) as f64) * v * v)
            .sum::<f64>()
    }

    #[test]
    fn it_solves_the_sphere_and_a_rotated_ill_conditioned_ellipsoid_as_pycma_does() {
        // pycma 4.6.0 from the same start (x0 = 1, sigma0 = 0.5, n = 10, to f < 1e-10, its seeds
        // 1-5) without its active update (`CMA_active: False`, which this strategy lacks): the
        // sphere in 1,570-1,750 evaluations, the rotated ellipsoid in 5,320-5,870 (this one:
        // 1,550-1,680 and 5,870-6,300; with the active update pycma needs 4,050-4,590 for the
        // ellipsoid). Without the covariance's adaptation the ellipsoid (condition 1e6) would
        // take orders of magnitude more.
        for seed in 1..=5 {
            let s = evaluations_to_solve(sphere, 10, 20_000, seed);
            assert!((1_000..=2_200).contains(&s), "sphere, seed {seed}: {s}");
            let e = evaluations_to_solve(rotated_ellipsoid, 10, 20_000, seed);
            assert!((4_000..=9_000).contains(&e), "ellipsoid, seed {seed}: {e}");
        }
    }

    #[test]
    fn a_stored_state_continues_bit_for_bit() {
        let mut a = Cma::new(vec![0.3; 6], 1.0).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for _ in 0..5 {
            let xs = a.ask(&mut rng);
            let s: Vec<f64> = xs.iter().map(|x| sphere(x)).collect();
            a.tell(&xs, &s);
        }
        let mut b: Cma = serde_json::from_str(&serde_json::to_string(&a).unwrap()).unwrap();
        assert_eq!(a, b);
        let (mut ra, mut rb) = (ChaCha8Rng::seed_from_u64(8), ChaCha8Rng::seed_from_u64(8));
        for _ in 0..5 {
            let (xa, xb) = (a.ask(&mut ra), b.ask(&mut rb));
            assert_eq!(xa, xb);
            let s: Vec<f64> = xa.iter().map(|x| sphere(x)).collect();
            a.tell(&xa, &s);
            b.tell(&xb, &s);
        }
        assert_eq!(a, b);
    }

    #[test]
    fn a_bad_start_is_refused() {
        assert!(Cma::new(vec![], 1.0).is_err());
        assert!(Cma::new(vec![0.0], 0.0).is_err());
        assert!(Cma::new(vec![f64::NAN], 1.0).is_err());
    }
}
