//! The multi-brain controller as a ROS 2 node, and a simulated robot to drive, both over
//! ros2-client + RustDDS (no ROS installation).

pub mod controller;
pub mod dds;
pub mod demo;
pub mod log;
pub mod logic;
pub mod param_server;
pub mod ros_args;
pub mod runtime;
pub mod sim;
pub mod viz;

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// What a node's `main` does with its result: exit 0, or print the error and exit 1.
pub fn exit(node: &str, result: Result<(), Box<dyn std::error::Error>>) -> std::process::ExitCode {
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{node}: error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// A flag raised by SIGINT or SIGTERM, or when the launcher named by [`PARENT_ENV`] is gone,
/// for a clean stop.
pub fn stop_flag() -> std::io::Result<Arc<AtomicBool>> {
    let stop = cli_io::stop_flag()?;
    if let Some(parent) = std::env::var(PARENT_ENV).ok().and_then(|v| v.parse::<u32>().ok()) {
        let flag = stop.clone();
        std::thread::spawn(move || {
            while std::os::unix::process::parent_id() == parent {
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
            eprintln!("the parent process {parent} is gone: stopping");
            flag.store(true, std::sync::atomic::Ordering::Relaxed);
        });
    }
    Ok(stop)
}

/// The environment variable by which a launcher (`demo`, the main job) gives a node its own
/// process id: the node stops, as on SIGINT, as soon as its parent is no longer that process
/// (the parent died and the node was re-parented), so no node outlives its launcher.
pub const PARENT_ENV: &str = "MULTIBRAIN_PARENT_PID";

#[cfg(test)]
mod tests {
    #[test]
    fn the_ros2_guide_lists_every_parameter_as_help_prints_it() {
        let readme = include_str!("../../docs/guide/ros2.md");
        for (node, help) in [
            ("controller_node", crate::controller::help()),
            ("sim_robot", crate::sim::help()),
        ] {
            assert!(
                readme.contains(&help),
                "docs/guide/ros2.md lacks `{node} --help` as it is now:\n{help}"
            );
        }
    }
}
