//! DDS setup (see [`msgs::dds`]), plus the node named by the ROS arguments.

use crate::ros_args::RosArgs;
pub use msgs::dds::*;

/// The node named by `args` (name and namespace after remapping).
pub fn node(ctx: &ros2_client::Context, args: &RosArgs) -> Result<ros2_client::Node, DdsError> {
    msgs::dds::node(ctx, &args.namespace, &args.node)
}
