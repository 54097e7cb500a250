//! The multi-brain controller as a ROS 2 node, and a simulated robot to drive, both over
//! ros2-client + RustDDS (no ROS installation).

pub mod dds;
pub mod logic;
pub mod ros_args;
