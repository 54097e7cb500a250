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
//! machine goes), `ROS_DOMAIN_ID` if set, else a DDS domain no other multibrain run on this
//! machine holds (`msgs::dds::DomainLease`), and a trajectory file of this run's own.

use clap::Parser;
use controller_node::demo::{DemoOptions, run};
use std::path::PathBuf;
use std::process::{Command, ExitCode};

#[derive(Parser)]
#[command(
    name = "demo",
    about = "Search and chase through ROS 2: sim_robot and controller_node on loopback"
)]
struct Cli {
    /// The robot artifact
    #[arg(long, default_value = concat!(env!("CARGO_MANIFEST_DIR"), "/../params/robots/quick.yaml"))]
    artifact: PathBuf,
    /// `one`, `two` or a scenario YAML file
    #[arg(long, default_value = "one")]
    scenario: String,
    /// Most simulated seconds (the run ends when every target is reached)
    #[arg(long, default_value_t = 400.0)]
    seconds: f64,
    /// Real time instead of lockstep
    #[arg(long)]
    realtime: bool,
    /// DDS domain (loopback only) [default: ROS_DOMAIN_ID, else a free one]
    #[arg(long)]
    domain: Option<u16>,
    /// Where the simulated robot writes the run (JSON) [default: in the temp directory, named
    /// after this process]
    #[arg(long)]
    trajectory: Option<PathBuf>,
    /// A bag of the whole run, recorded by the simulated robot
    #[arg(long)]
    record: Option<PathBuf>,
    /// A bag of the controller node's own messages
    #[arg(long)]
    record_controller: Option<PathBuf>,
    /// Physics steps per control period of the simulated robot (default 1)
    #[arg(long)]
    physics_substeps: Option<u32>,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let lease = match msgs::dds::DomainLease::for_run(cli.domain) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("demo: error: {e}");
            return ExitCode::from(2);
        }
    };
    let opts = DemoOptions {
        artifact: cli.artifact,
        scenario: cli.scenario,
        seconds: cli.seconds,
        realtime: cli.realtime,
        domain: lease.domain(),
        trajectory: cli.trajectory.unwrap_or_else(|| {
            std::env::temp_dir().join(format!("multibrain_demo_{}.json", std::process::id()))
        }),
        record: cli.record,
        record_controller: cli.record_controller,
        physics_substeps: cli.physics_substeps,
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
            eprintln!("demo: error: {e}");
            ExitCode::FAILURE
        }
    }
}
