//! Simulation throughput: the gecko and snakes of 5, 10 and 20 hinges, 50 s each, driven by a
//! fixed random CPG (seed 42, weights uniform in [-1, 1]).
//!
//! ```sh
//! cargo run --release -p robot --example bench -- [--json] [--repeat N] [--steps-per-control K]
//!     [--solver-iterations I] [--no-self-collision]
//! ```
//! Prints CPU seconds per 50 s evaluation (this thread's CPU time, median of N runs) and
//! simulated seconds per CPU second.

use cpu_time::ThreadTime;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::body::standard;
use robot::prelude::*;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let json = args.iter().any(|a| a == "--json");
    let value = |flag: &str, default: usize| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .map(|v| v.parse().unwrap_or_else(|_| panic!("{flag} takes a number")))
            .unwrap_or(default)
    };
    let repeat = value("--repeat", 3).max(1);
    let physics = PhysicsConfig {
        steps_per_control: value("--steps-per-control", 1) as u32,
        solver_iterations: value("--solver-iterations", 4),
        self_collision: !args.iter().any(|a| a == "--no-self-collision"),
        ..Default::default()
    };
    let duration = 50.0;
    let bodies = [
        ("gecko", standard::gecko()),
        ("snake5", standard::snake(5)),
        ("snake10", standard::snake(10)),
        ("snake20", standard::snake(20)),
    ];
    let mut rows = Vec::new();
    for (name, body) in &bodies {
        let mut rng = ChaCha8Rng::seed_from_u64(42);
        let brain = Brain {
            weights: CpgWeights::random(body, &mut rng, 1.0),
            steering: None,
        };
        let controller = MultiBrain::single("gait", brain);
        let mut times = Vec::new();
        let mut traj = None;
        for _ in 0..repeat {
            let t0 = ThreadTime::now();
            let t = simulate(body, &controller, &Scenario::one_target(), duration, &physics)
                .expect("valid inputs");
            times.push(t0.elapsed().as_secs_f64());
            traj = Some(t);
        }
        times.sort_by(f64::total_cmp);
        let cpu = times[times.len() / 2];
        let traj = traj.expect("at least one run");
        rows.push(serde_json::json!({
            "robot": name,
            "hinges": body.hinge_count(),
            "cpu_s_per_eval": cpu,
            "sim_s_per_cpu_s": duration / cpu,
            "valid": traj.is_valid(),
            "invalid": traj.invalid.as_ref().map(|(t, why)| format!("{why:?} at {t:.2} s")),
            "displacement_m": traj.displacement(),
            "steps_per_control_used": traj.steps_per_control,
        }));
    }
    let report = serde_json::json!({
        "duration_s": duration,
        "control_hz": 1.0 / physics.control_period,
        "physics_dt_s": physics.control_period / physics.steps_per_control as f64,
        "solver_iterations": physics.solver_iterations,
        "self_collision": physics.self_collision,
        "repeat": repeat,
        "results": rows,
    });
    if json {
        println!("{}", serde_json::to_string_pretty(&report).expect("json"));
    } else {
        for r in report["results"].as_array().expect("rows") {
            println!(
                "{:8} {:2} hinges  {:.3} CPU-s per {duration} s  {:6.1} sim-s/CPU-s  valid {}  moved {:.2} m",
                r["robot"].as_str().unwrap_or(""),
                r["hinges"],
                r["cpu_s_per_eval"].as_f64().unwrap_or(0.0),
                r["sim_s_per_cpu_s"].as_f64().unwrap_or(0.0),
                r["valid"],
                r["displacement_m"].as_f64().unwrap_or(0.0),
            );
        }
    }
}
