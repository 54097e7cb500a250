//! NSGA-II selection time for a (100 + 50) population with 2 and 3 objectives.
//!
//! ```sh
//! cargo run --release -p trainer --example bench_selection
//! ```

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Instant;
use trainer::selection::nsga2_survivors;

fn main() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for m in [2, 3] {
        let points: Vec<Vec<f64>> = (0..150)
            .map(|_| (0..m).map(|_| rng.random_range(0.0..1.0)).collect())
            .collect();
        let reps = 2000;
        let t0 = Instant::now();
        let mut kept = 0;
        for _ in 0..reps {
            kept += nsga2_survivors(&points, 100).len();
        }
        let us = t0.elapsed().as_secs_f64() / reps as f64 * 1e6;
        println!(
            "NSGA-II survivors, 150 -> 100, {m} objectives: {us:.1} us per selection ({} kept)",
            kept / reps
        );
    }
}
