//! `demo`: search and chase through ROS 2. Starts `sim_robot` and `controller_node` on
//! loopback (their own processes, talking only over DDS), runs a scenario to its end, stops
//! both, and prints what happened (see [`controller_node::demo`]).
//!
//! ```sh
//! cargo run --release -p controller_node --bin demo -- [--artifact FILE] [--scenario one|two|FILE]
//!     [--seconds S] [--realtime] [--domain N] [--trajectory FILE] [--record BAG_DIR]
//!     [--record-controller BAG_DIR]
//! ```
//!
//! Defaults: the quick-preset robot `params/robots/quick.yaml`, the paper's one-target scenario
//! (target at (0, 5) m), at most 400 s of simulated time (the run ends when every target is
//! reached: about 168 s for this robot), lockstep (deterministic, as fast as the
//! machine goes), domain 42.

use controller_node::demo::{DemoOptions, run};
use std::process::{Command, ExitCode};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let parse = |name: &str, default: &str| {
        let v = flag(name).unwrap_or_else(|| default.into());
        v.parse::<f64>().map_err(|_| format!("{name} {v}: not a number"))
    };
    let opts = (|| -> Result<DemoOptions, String> {
        Ok(DemoOptions {
            artifact: flag("--artifact")
                .unwrap_or_else(|| format!("{root}/params/robots/quick.yaml"))
                .into(),
            scenario: flag("--scenario").unwrap_or_else(|| "one".into()),
            seconds: parse("--seconds", "400")?,
            realtime: args.iter().any(|a| a == "--realtime"),
            domain: parse("--domain", "42")? as u16,
            trajectory: flag("--trajectory")
                .map(Into::into)
                .unwrap_or_else(|| std::env::temp_dir().join("multibrain_demo.json")),
            record: flag("--record").map(Into::into),
            record_controller: flag("--record-controller").map(Into::into),
        })
    })();
    let opts = match opts {
        Ok(o) => o,
        Err(e) => {
            eprintln!("demo: error: {e}");
            return ExitCode::from(2);
        }
    };
    let dir = std::env::current_exe()
        .expect("own path")
        .parent()
        .expect("bin dir")
        .to_path_buf();
    println!(
        "demo: {} in scenario `{}` for {} s, {} on loopback (domain {})",
        opts.artifact.display(),
        opts.scenario,
        opts.seconds,
        if opts.realtime { "real time" } else { "lockstep" },
        opts.domain
    );
    let launch = |bin: &str| Command::new(dir.join(bin));
    match run(&opts, &launch) {
        Ok(r) => {
            println!(
                "demo: done in {:.1} s wall: {} steps, targets reached at {:?} s, final state {}; the run is in {}",
                r.wall,
                r.steps,
                r.reached,
                r.final_state,
                opts.trajectory.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("demo: error: {e} (build the nodes with `cargo build --release -p controller_node`)");
            ExitCode::FAILURE
        }
    }
}
