//! The multi-brain controller as a ROS 2 node, and a simulated robot to drive, both over
//! ros2-client + RustDDS (no ROS installation).

pub mod controller;
pub mod dds;
pub mod demo;
pub mod logic;
pub mod ros_args;
pub mod sim;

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

/// A flag raised by SIGINT or SIGTERM, for a clean stop.
pub fn stop_flag() -> std::io::Result<Arc<AtomicBool>> {
    let stop = Arc::new(AtomicBool::new(false));
    signal_hook::flag::register(signal_hook::consts::SIGINT, stop.clone())?;
    signal_hook::flag::register(signal_hook::consts::SIGTERM, stop.clone())?;
    Ok(stop)
}

/// The bag a node records its run into: a new directory `dir` with `topics` (names resolved by
/// the node's ROS arguments, so remaps show in the bag), or nothing without `dir`.
pub fn open_bag(
    dir: Option<&str>,
    args: &ros_args::RosArgs,
    topics: &[(&str, &'static msgs::MsgType)],
) -> Result<Option<(bags::BagWriter, Vec<bags::TopicId>)>, bags::BagError> {
    let Some(dir) = dir else { return Ok(None) };
    let mut w = bags::BagWriter::create(std::path::Path::new(dir))?;
    let ids = topics
        .iter()
        .map(|(name, ty)| w.add_topic(&args.resolve(name), ty))
        .collect::<Result<_, _>>()?;
    Ok(Some((w, ids)))
}
