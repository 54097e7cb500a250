//! Per-generation costs of the evolution library next to one simulation: decoding 150
//! genomes (body CPPN -> body, brain CPPN -> CPG weights), making 50 children (crossover and
//! mutation of both genomes) and NSGA-II selection 150 -> 100 with 2 and 3 objectives.
//! Thread CPU time per operation, median of `--repeat` runs (default 200).
//!
//! ```sh
//! cargo run --release -p trainer --example bench_trainer
//! ```

use evo::neat::*;
use evo::selection::nsga2_survivors;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use trainer::encoding::*;

fn median_cpu_seconds(repeat: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..repeat)
        .map(|_| {
            let t0 = cpu_time::ThreadTime::now();
            f();
            t0.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[repeat / 2]
}

fn main() {
    let repeat: usize = std::env::args()
        .skip_while(|a| a != "--repeat")
        .nth(1)
        .map(|v| v.parse().expect("--repeat takes a count"))
        .unwrap_or(200);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let params = NeatParams::default();
    let mut body_tracker = InnovationTracker::new(BODY_INPUTS, BODY_OUTPUTS);
    let mut brain_tracker = InnovationTracker::new(BRAIN_INPUTS, BRAIN_OUTPUTS);
    // A population as it looks after some generations: random genomes, 30 more mutations each.
    let grow = |tracker: &mut InnovationTracker, out, rng: &mut ChaCha8Rng| {
        let mut g = Genome::random(tracker, &params, out, rng);
        for _ in 0..30 {
            g.mutate(tracker, &params, rng);
        }
        g
    };
    let population: Vec<(Genome, Genome)> = (0..150)
        .map(|_| {
            (
                grow(&mut body_tracker, BODY_OUTPUT_ACTIVATION, &mut rng),
                grow(&mut brain_tracker, BRAIN_OUTPUT_ACTIVATION, &mut rng),
            )
        })
        .collect();
    let (body_enc, brain_enc) = (BodyEncoding::default(), BrainEncoding::default());
    let mut hinges = 0;
    let decode = median_cpu_seconds(repeat, || {
        hinges = 0;
        for (b, w) in &population {
            let body = body_enc.develop(b);
            hinges += brain_enc.develop(w, &body).oscillators.len();
        }
    });
    println!(
        "decode 150 genomes (body + brain, {:.1} hinges on average): {:.3} ms",
        hinges as f64 / 150.0,
        decode * 1e3
    );
    let breed = median_cpu_seconds(repeat, || {
        for _ in 0..50 {
            let (a, b) = (rng.random_range(0..150), rng.random_range(0..150));
            let mut body = population[a].0.crossover(&population[b].0, &mut rng);
            let mut brain = population[a].1.crossover(&population[b].1, &mut rng);
            body.mutate(&mut body_tracker, &params, &mut rng);
            brain.mutate(&mut brain_tracker, &params, &mut rng);
        }
    });
    println!(
        "50 children (crossover + mutation of both genomes): {:.3} ms",
        breed * 1e3
    );
    for m in [2, 3] {
        let points: Vec<Vec<f64>> = (0..150)
            .map(|_| (0..m).map(|_| rng.random_range(0.0..1.0)).collect())
            .collect();
        let select = median_cpu_seconds(repeat, || {
            assert_eq!(nsga2_survivors(&points, 100).len(), 100);
        });
        println!(
            "NSGA-II survivors 150 -> 100, {m} objectives: {:.3} ms",
            select * 1e3
        );
    }
    println!(
        "(one 50 s gecko simulation: about 160 ms with the default physics; see `cargo run --release -p trainer -- bench`)"
    );
}
