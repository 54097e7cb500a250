//! Simulates a body file with the paper's two-brain controller (Fig. 3) in a scenario and prints
//! what the robot did. Until the trainer exists the brains are random (seeded), so the robot
//! wanders rather than chases; the run shows the whole pipeline working.
//!
//! ```sh
//! cargo run --release -p robot --example simulate -- [BODY.yaml] [--seconds S] [--seed N] [--two]
//! ```

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::prelude::*;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let seconds: f64 = flag("--seconds").map_or(50.0, |v| v.parse().expect("--seconds takes a number"));
    let seed: u64 = flag("--seed").map_or(1, |v| v.parse().expect("--seed takes an integer"));
    let body = match args.first().filter(|a| !a.starts_with("--")) {
        Some(path) => {
            let text =
                std::fs::read_to_string(path).unwrap_or_else(|e| fail(&format!("cannot read {path}: {e}")));
            Body::from_yaml(&text).unwrap_or_else(|e| fail(&format!("{path}: {e}")))
        }
        None => robot::body::standard::gecko(),
    };
    let scenario = if args.iter().any(|a| a == "--two") {
        Scenario::two_targets()
    } else {
        Scenario::one_target()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let controller = MultiBrain::fig3(
        CpgWeights::random(&body, &mut rng, 1.0),
        CpgWeights::random(&body, &mut rng, 1.0),
    );
    let d = Descriptors::of(&body);
    println!(
        "body: {} modules ({} hinges, {} bricks), class {:?}; targets {:?}; {seconds} s",
        d.modules,
        d.hinges,
        d.bricks,
        d.class(),
        scenario.targets
    );
    let t0 = std::time::Instant::now();
    let traj = simulate(&body, &controller, &scenario, seconds, &PhysicsConfig::default())
        .unwrap_or_else(|e| fail(&e.to_string()));
    let wall = t0.elapsed().as_secs_f64();
    let mut last_state = usize::MAX;
    let every = (10.0 / PhysicsConfig::default().control_period).round() as usize;
    for (i, s) in traj.samples.iter().enumerate() {
        if s.state as usize != last_state || i.is_multiple_of(every) {
            println!(
                "t = {:6.2} s  state {:7}  core at ({:6.3}, {:6.3}) m  heading {:6.1} deg",
                s.time,
                traj.states[s.state as usize],
                s.position[0],
                s.position[1],
                s.yaw.to_degrees()
            );
            last_state = s.state as usize;
        }
    }
    let headings = robot::fitness::sample_headings(&traj, 0.2);
    let path = robot::fitness::sample_path(&traj, 0.2);
    let follow = robot::fitness::follow_target(&path, scenario.targets[0], &Default::default());
    println!(
        "done in {wall:.2} s wall ({:.0}x real time): moved {:.2} m, turned {:.2} rad (net {:.2}), follow-target fitness {:.3}, targets reached {}/{}{}",
        seconds / wall,
        traj.displacement(),
        robot::fitness::rotation(&headings),
        robot::fitness::net_rotation(&headings),
        follow.value,
        traj.reached.len(),
        scenario.targets.len(),
        traj.invalid
            .as_ref()
            .map(|(t, w)| format!("; INVALID at {t:.2} s: {w:?}"))
            .unwrap_or_default()
    );
}

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    std::process::exit(2)
}
