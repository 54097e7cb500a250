//! DDS setup (see [`msgs::dds`]), plus the node named by the ROS arguments.

use crate::ros_args::RosArgs;
pub use msgs::dds::*;

/// The node named by `args` (name and namespace after remapping).
pub fn node(ctx: &ros2_client::Context, args: &RosArgs) -> Result<ros2_client::Node, DdsError> {
    msgs::dds::node(ctx, &args.namespace, &args.node)
}

/// The next message waiting on `sub`, if any. A sample that does not decode as `M` (a peer
/// sending another type under the topic's type name, or broken bytes) is skipped and counted
/// in `undecodable`; RustDDS moves its reader past such a sample, and at most 1,000 of them
/// are skipped per call, so this always returns.
pub fn take_next<M: serde::de::DeserializeOwned + 'static>(
    sub: &ros2_client::Subscription<M>,
    undecodable: &mut u64,
) -> Option<M> {
    for _ in 0..1000 {
        match sub.take() {
            Ok(Some((m, _))) => return Some(m),
            Ok(None) => return None,
            Err(_) => *undecodable += 1,
        }
    }
    None
}
