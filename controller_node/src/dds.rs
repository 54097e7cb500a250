//! DDS setup the ROS 2 way: domain, discovery range, node, topics with explicit QoS.
//!
//! Discovery range: loopback only when `ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST` or
//! `ROS_LOCALHOST_ONLY=1`, and **also when neither is set**: unlike ROS 2 (whose default is the
//! subnet), multibrain's nodes never multicast onto a network unless asked to with
//! `ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET` (or `ROS_LOCALHOST_ONLY=0`).

use crate::ros_args::RosArgs;
use msgs::MsgType;
use ros2_client::qos::{Durability, History, WhenFull};
use ros2_client::{Context, MessageTypeName, Name, Node, NodeName, NodeOptions, QosProfile};
use std::net::{IpAddr, Ipv4Addr};

/// A DDS or naming failure, with what was being done.
#[derive(Debug, thiserror::Error)]
#[error("{what}: {problem}")]
pub struct DdsError {
    what: String,
    problem: String,
}

fn err(what: impl Into<String>) -> impl FnOnce(String) -> DdsError {
    let what = what.into();
    move |problem| DdsError { what, problem }
}

/// Whether discovery stays on 127.0.0.1 (see the module docs).
pub fn loopback_only() -> bool {
    let range = std::env::var("ROS_AUTOMATIC_DISCOVERY_RANGE").unwrap_or_default();
    let only = std::env::var("ROS_LOCALHOST_ONLY").unwrap_or_default();
    match range.to_ascii_uppercase().as_str() {
        "LOCALHOST" => true,
        "SUBNET" | "SYSTEM_DEFAULT" => false,
        _ => only != "0",
    }
}

/// `ROS_DOMAIN_ID` (default 0).
pub fn domain_id() -> Result<u16, DdsError> {
    match std::env::var("ROS_DOMAIN_ID") {
        Ok(v) if !v.trim().is_empty() => v
            .trim()
            .parse::<u16>()
            .ok()
            .filter(|d| *d <= 232)
            .ok_or_else(|| err("ROS_DOMAIN_ID")(format!("`{v}` is not a domain id in 0..=232"))),
        _ => Ok(0),
    }
}

/// A ROS 2 context on the configured domain (`ROS_DOMAIN_ID`) and discovery range.
pub fn context() -> Result<Context, DdsError> {
    context_in(domain_id()?)
}

/// A ROS 2 context on `domain` and the configured discovery range.
pub fn context_in(domain: u16) -> Result<Context, DdsError> {
    let mut b = rustdds::DomainParticipantBuilder::new(domain);
    if loopback_only() {
        b = b.with_only_networks([IpAddr::V4(Ipv4Addr::LOCALHOST)]);
    }
    let dp = b
        .build()
        .map_err(|e| err("creating the DDS participant")(e.to_string()))?;
    Context::from_domain_participant(dp).map_err(|e| err("creating the ROS 2 context")(e.to_string()))
}

/// The node named by `args` (name and namespace after remapping).
pub fn node(ctx: &Context, args: &RosArgs) -> Result<Node, DdsError> {
    let name = NodeName::new(&args.namespace, &args.node)
        .map_err(|e| err(format!("node name {}", args.fqn()))(format!("{e:?}")))?;
    ctx.new_node(name, NodeOptions::new().enable_rosout(false))
        .map_err(|e| err(format!("creating node {}", args.fqn()))(format!("{e:?}")))
}

/// ROS 2's default QoS for topics: reliable, volatile, keep last `depth`.
pub fn reliable(depth: usize) -> QosProfile {
    QosProfile::publisher_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}

/// The topic with fully qualified ROS name `full` (e.g. `/robot1/joint_commands`) and type `ty`.
pub fn topic(
    node: &mut Node,
    full: &str,
    ty: &MsgType,
    qos: &QosProfile,
) -> Result<rustdds::Topic, DdsError> {
    let (ns, base) = full.rsplit_once('/').unwrap_or(("", full));
    let ns = if ns.is_empty() { "/" } else { ns };
    let name = Name::new(ns, base).map_err(|e| err(format!("topic name {full}"))(format!("{e:?}")))?;
    node.create_topic(&name, MessageTypeName::new(ty.package(), ty.type_name()), qos)
        .map_err(|e| err(format!("topic {full}"))(format!("{e:?}")))
}

/// A publisher of `T` on the topic with fully qualified name `full`.
pub fn publisher<T: msgs::RosMessage>(
    node: &mut Node,
    full: &str,
    qos: &QosProfile,
) -> Result<ros2_client::Publisher<T>, DdsError> {
    let t = topic(node, full, T::TYPE, qos)?;
    node.create_publisher::<T>(&t, None)
        .map_err(|e| err(format!("publisher on {full}"))(format!("{e:?}")))
}

/// A subscription to `T` on the topic with fully qualified name `full`.
pub fn subscription<T: msgs::RosMessage + 'static>(
    node: &mut Node,
    full: &str,
    qos: &QosProfile,
) -> Result<ros2_client::Subscription<T>, DdsError> {
    let t = topic(node, full, T::TYPE, qos)?;
    node.create_subscription::<T>(&t, None)
        .map_err(|e| err(format!("subscription to {full}"))(format!("{e:?}")))
}

/// Waits up to `timeout` for a registered reader to have data; a signal interrupting the wait
/// is a normal wake-up (the caller checks its stop flag).
pub fn wait(
    poll: &mut rustdds::mio1::Poll,
    events: &mut rustdds::mio1::Events,
    timeout: std::time::Duration,
) -> std::io::Result<()> {
    match poll.poll(events, Some(timeout)) {
        Err(e) if e.kind() == std::io::ErrorKind::Interrupted => Ok(()),
        r => r,
    }
}
