//! Simulation throughput, as `trainer bench` reports it.

use crate::error::Result;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::prelude::*;

/// What one benchmark measured.
#[derive(Debug, Clone, Copy)]
pub struct SimulationBench {
    /// Median thread CPU seconds per evaluation.
    pub cpu_seconds: f64,
    /// Whether the simulation was valid.
    pub valid: bool,
}

/// Simulates `body` with a random (seed 42) Revolve2-style CPG for `seconds`, `repeat` times,
/// on this thread; the median CPU time.
pub fn simulation(body: &Body, seconds: f64, repeat: usize) -> Result<SimulationBench> {
    let weights = CpgWeights::random(body, &mut ChaCha8Rng::seed_from_u64(42), 1.0);
    let controller = MultiBrain::single(
        "gait",
        robot::controller::Brain {
            weights,
            steering: None,
        },
    );
    let scenario = Scenario {
        targets: Vec::new(),
        ..Scenario::one_target()
    };
    let mut times = Vec::with_capacity(repeat);
    let mut valid = true;
    for _ in 0..repeat.max(1) {
        let t0 = cpu_time::ThreadTime::now();
        let traj = simulate(body, &controller, &scenario, seconds, &PhysicsConfig::default())?;
        times.push(t0.elapsed().as_secs_f64());
        valid &= traj.is_valid();
    }
    times.sort_by(f64::total_cmp);
    Ok(SimulationBench {
        cpu_seconds: times[times.len() / 2],
        valid,
    })
}
