//! `demo`: search and chase through ROS 2. Starts `sim_robot` and `controller_node` on
//! loopback (their own processes, talking only over DDS), runs a scenario to its end, stops
//! both, and prints what happened.
//!
//! ```sh
//! cargo run --release -p controller_node --bin demo -- [--artifact FILE] [--scenario one|two|FILE]
//!     [--seconds S] [--realtime] [--domain N] [--trajectory FILE] [--record BAG_DIR]
//! ```
//!
//! Defaults: the quick-preset robot `params/robots/quick.yaml`, the paper's one-target scenario
//! (target at (0, 5) m), at most 400 s of simulated time (the run ends when every target is
//! reached: about 168 s for this robot), lockstep (deterministic, as fast as the
//! machine goes), domain 42.

use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let artifact = flag("--artifact").unwrap_or_else(|| format!("{root}/params/robots/quick.yaml"));
    let scenario = flag("--scenario").unwrap_or_else(|| "one".into());
    let seconds = flag("--seconds").unwrap_or_else(|| "400".into());
    let domain = flag("--domain").unwrap_or_else(|| "42".into());
    let realtime = args.iter().any(|a| a == "--realtime");
    let record = flag("--record");
    let trajectory = flag("--trajectory").unwrap_or_else(|| {
        std::env::temp_dir()
            .join("multibrain_demo.json")
            .display()
            .to_string()
    });
    let dir = std::env::current_exe()
        .expect("own path")
        .parent()
        .expect("bin dir")
        .to_path_buf();
    let spawn = |bin: &str, extra: Vec<String>| {
        let mut c = Command::new(dir.join(bin));
        c.arg("--ros-args")
            .args(extra)
            .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
            .env("ROS_LOCALHOST_ONLY", "1")
            .env("ROS_DOMAIN_ID", &domain)
            .stdout(Stdio::inherit())
            .stderr(Stdio::inherit());
        c.spawn().unwrap_or_else(|e| {
            panic!("cannot start {bin} (build with `cargo build --release -p controller_node`): {e}")
        })
    };
    let lockstep = (!realtime).to_string();
    println!(
        "demo: {artifact} in scenario `{scenario}` for {seconds} s, {} on loopback (domain {domain})",
        if realtime { "real time" } else { "lockstep" }
    );
    let mut ctl = spawn(
        "controller_node",
        vec![
            "-p".into(),
            format!("artifact:={artifact}"),
            "-p".into(),
            format!("lockstep:={lockstep}"),
        ],
    );
    let t0 = Instant::now();
    let sim = spawn(
        "sim_robot",
        vec![
            "-p".into(),
            format!("artifact:={artifact}"),
            "-p".into(),
            format!("scenario:={scenario}"),
            "-p".into(),
            format!("duration:={seconds}"),
            "-p".into(),
            format!("lockstep:={lockstep}"),
            "-p".into(),
            format!("trajectory_out:={trajectory}"),
        ]
        .into_iter()
        .chain(
            record
                .iter()
                .flat_map(|r| ["-p".to_string(), format!("record:={r}")]),
        )
        .collect(),
    );
    let out = sim.wait_with_output().expect("sim_robot runs");
    let _ = Command::new("kill")
        .args(["-INT", &ctl.id().to_string()])
        .status();
    let deadline = Instant::now() + Duration::from_secs(10);
    while ctl.try_wait().ok().flatten().is_none() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
    }
    if ctl.try_wait().ok().flatten().is_none() {
        let _ = ctl.kill();
    }
    let _ = ctl.wait();
    println!(
        "demo: done in {:.1} s wall; the run is in {trajectory}",
        t0.elapsed().as_secs_f64()
    );
    if out.status.success() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
