//! DDS setup the ROS 2 way: domain, discovery range, node, topics with explicit QoS.
//!
//! Discovery range: loopback only when `ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST` or
//! `ROS_LOCALHOST_ONLY=1`, and **also when neither is set**: unlike ROS 2 (whose default is the
//! subnet), multibrain's nodes never multicast onto a network unless asked to with
//! `ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET` (or `ROS_LOCALHOST_ONLY=0`).

use crate::MsgType;
pub use ros2_client::Context;
use ros2_client::qos::{Durability, History, WhenFull};
use ros2_client::{MessageTypeName, Name, Node, NodeName, NodeOptions, QosProfile};
use rustdds::no_key::{DataReader, DataWriter};
use rustdds::policy;
use std::net::{IpAddr, Ipv4Addr};

/// A DDS or naming failure, with what was being done.
#[derive(Debug, thiserror::Error)]
#[error("{what}: {problem}")]
pub struct DdsError {
    what: String,
    problem: String,
}

impl DdsError {
    /// A failure of `what`, for the reason `problem`.
    pub fn new(what: impl Into<String>, problem: impl Into<String>) -> Self {
        DdsError {
            what: what.into(),
            problem: problem.into(),
        }
    }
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

/// The domains [`DomainLease::acquire`] hands out when none is asked for: 1 to 101 (0 is
/// ROS 2's default, which other software on the machine uses; above 101 a domain's ports
/// reach Linux's ephemeral range).
pub const FREE_DOMAINS: std::ops::RangeInclusive<u16> = 1..=101;

/// A DDS domain held for one run, so that two multibrain runs on one machine (demos, main
/// jobs, tests) never share a domain: an exclusive advisory lock on
/// `$TMPDIR/multibrain-dds/domain-N.lock`, dropped with the lease or when the process ends.
#[derive(Debug)]
pub struct DomainLease {
    domain: u16,
    _lock: std::fs::File,
}

impl DomainLease {
    /// Holds `domain` (an error when another multibrain process holds it), or with `None`
    /// the first free domain of [`FREE_DOMAINS`].
    pub fn acquire(domain: Option<u16>) -> Result<DomainLease, DdsError> {
        let dir = std::env::temp_dir().join("multibrain-dds");
        std::fs::create_dir_all(&dir)
            .map_err(|e| err(format!("cannot create {}", dir.display()))(e.to_string()))?;
        let take = |d: u16| -> Result<Option<DomainLease>, DdsError> {
            let path = dir.join(format!("domain-{d}.lock"));
            let file = std::fs::OpenOptions::new()
                .create(true)
                .truncate(false)
                .write(true)
                .open(&path)
                .map_err(|e| err(format!("cannot open {}", path.display()))(e.to_string()))?;
            match file.try_lock() {
                Ok(()) => Ok(Some(DomainLease {
                    domain: d,
                    _lock: file,
                })),
                Err(std::fs::TryLockError::WouldBlock) => Ok(None),
                Err(std::fs::TryLockError::Error(e)) => {
                    Err(err(format!("cannot lock {}", path.display()))(e.to_string()))
                }
            }
        };
        match domain {
            Some(d) if d > 232 => Err(err("DDS domain")(format!("{d} is not a domain id in 0..=232"))),
            Some(d) => take(d)?.ok_or_else(|| {
                err(format!("DDS domain {d}"))(
                    "another multibrain run on this machine is using it; choose another, or leave the domain out for a free one".into(),
                )
            }),
            None => {
                for d in FREE_DOMAINS {
                    if let Some(lease) = take(d)? {
                        return Ok(lease);
                    }
                }
                Err(err("DDS domain")(format!(
                    "every domain of {FREE_DOMAINS:?} is held by another multibrain run on this machine"
                )))
            }
        }
    }

    /// The domain of a run: `domain` if given, else `ROS_DOMAIN_ID` if set, else a free one;
    /// held as [`DomainLease::acquire`] holds it.
    pub fn for_run(domain: Option<u16>) -> Result<DomainLease, DdsError> {
        let asked = match (domain, std::env::var("ROS_DOMAIN_ID")) {
            (Some(d), _) => Some(d),
            (None, Ok(v)) if !v.trim().is_empty() => Some(domain_id()?),
            _ => None,
        };
        Self::acquire(asked)
    }

    /// The domain held.
    pub fn domain(&self) -> u16 {
        self.domain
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

/// The node `name` in `namespace` (e.g. `/` and `controller_node`).
pub fn node(ctx: &Context, namespace: &str, name: &str) -> Result<Node, DdsError> {
    let fqn = format!("{}/{name}", namespace.trim_end_matches('/'));
    let node_name =
        NodeName::new(namespace, name).map_err(|e| err(format!("node name {fqn}"))(format!("{e:?}")))?;
    ctx.new_node(node_name, NodeOptions::new().enable_rosout(false))
        .map_err(|e| err(format!("creating node {fqn}"))(format!("{e:?}")))
}

/// ROS 2's default QoS for topics: reliable, volatile, keep last `depth`.
pub fn reliable(depth: usize) -> QosProfile {
    EndpointQos {
        depth,
        ..EndpointQos::DEFAULT
    }
    .profile()
}

/// The topic with fully qualified ROS name `full` (e.g. `/robot1/joint_commands`) and type `ty`.
pub fn topic(
    node: &mut Node,
    full: &str,
    ty: &MsgType,
    qos: &QosProfile,
) -> Result<rustdds::Topic, DdsError> {
    let name = topic_name(full)?;
    node.create_topic(&name, MessageTypeName::new(ty.package(), ty.type_name()), qos)
        .map_err(|e| err(format!("topic {full}"))(format!("{e:?}")))
}

/// The ROS 2 name of the topic `full` (fully qualified: `/ns/name`), or why it is not one
/// (ROS 2's rules: letters, digits and `_` in tokens that do not start with a digit, separated
/// by single `/`). Every node and `bag play` check names with it, so they refuse the same ones.
pub fn topic_name(full: &str) -> Result<Name, DdsError> {
    let (ns, base) = full.rsplit_once('/').unwrap_or(("", full));
    let ns = if ns.is_empty() { "/" } else { ns };
    Name::new(ns, base).map_err(|e| err(format!("topic name {full}"))(format!("{e:?}")))
}

/// A publisher of `T` on the topic with fully qualified name `full`.
pub fn publisher<T: crate::RosMessage>(
    node: &mut Node,
    full: &str,
    qos: &QosProfile,
) -> Result<ros2_client::Publisher<T>, DdsError> {
    let t = topic(node, full, T::TYPE, qos)?;
    node.create_publisher::<T>(&t, None)
        .map_err(|e| err(format!("publisher on {full}"))(format!("{e:?}")))
}

/// A subscription to `T` on the topic with fully qualified name `full`.
pub fn subscription<T: crate::RosMessage + 'static>(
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

/// The DDS type name of ROS type `pkg/msg/Type`: `pkg::msg::dds_::Type_`.
pub fn dds_type_name(ros_type: &str) -> Option<String> {
    let mut parts = ros_type.split('/');
    match (parts.next(), parts.next(), parts.next(), parts.next()) {
        (Some(pkg), Some(kind), Some(ty), None) if !pkg.is_empty() && !ty.is_empty() => {
            Some(format!("{pkg}::{kind}::dds_::{ty}_"))
        }
        _ => None,
    }
}

/// The ROS type of DDS type `pkg::msg::dds_::Type_`: `pkg/msg/Type`.
pub fn ros_type_name(dds_type: &str) -> Option<String> {
    let mut parts = dds_type.split("::");
    match (
        parts.next(),
        parts.next(),
        parts.next(),
        parts.next(),
        parts.next(),
    ) {
        (Some(pkg), Some(kind), Some("dds_"), Some(ty), None) if !pkg.is_empty() => {
            Some(format!("{pkg}/{kind}/{}", ty.strip_suffix('_')?))
        }
        _ => None,
    }
}

/// A message as it travels: CDR with the 4-byte encapsulation header in front, of any type.
/// For recording and playing topics whose type the program does not decode.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RawCdr(pub Vec<u8>);

/// The (de)serialiser adapter of [`RawCdr`] for RustDDS: keeps the bytes as they are.
pub struct RawAdapter;

/// A [`RawCdr`] that cannot go on the wire: too short, or not little-endian plain CDR.
#[derive(Debug, thiserror::Error)]
#[error("not a little-endian plain CDR message (encapsulation header {0:02x?})")]
pub struct RawError(Vec<u8>);

const RAW_ENCODINGS: [rustdds::RepresentationIdentifier; 2] = [
    rustdds::RepresentationIdentifier::CDR_LE,
    rustdds::RepresentationIdentifier::CDR_BE,
];

impl rustdds::no_key::DeserializerAdapter<RawCdr> for RawAdapter {
    type Error = RawError;
    type Decoded = RawCdr;
    fn supported_encodings() -> &'static [rustdds::RepresentationIdentifier] {
        &RAW_ENCODINGS
    }
    fn transform_decoded(decoded: RawCdr) -> RawCdr {
        decoded
    }
}

/// The decoder behind [`RawAdapter`]: puts the encapsulation header back in front.
#[derive(Clone)]
pub struct RawDecoder;

impl<'de> rustdds::no_key::Decode<'de, RawCdr> for RawDecoder {
    type Error = RawError;
    fn decode_bytes(
        self,
        input: &'de [u8],
        encoding: rustdds::RepresentationIdentifier,
    ) -> Result<RawCdr, RawError> {
        let mut v = Vec::with_capacity(input.len() + 4);
        v.extend_from_slice(&encoding.to_bytes());
        v.extend_from_slice(&[0, 0]);
        v.extend_from_slice(input);
        Ok(RawCdr(v))
    }
}

impl rustdds::no_key::DefaultDecoder<RawCdr> for RawAdapter {
    type Decoder = RawDecoder;
    const DECODER: RawDecoder = RawDecoder;
}

impl rustdds::no_key::SerializerAdapter<RawCdr> for RawAdapter {
    type Error = RawError;
    fn output_encoding() -> rustdds::RepresentationIdentifier {
        rustdds::RepresentationIdentifier::CDR_LE
    }
    fn to_bytes(value: &RawCdr) -> Result<rustdds::bytes::Bytes, RawError> {
        match value.0.get(..2) {
            Some(h) if *h == crate::ENCAPSULATION[..2] && value.0.len() >= 4 => {
                Ok(rustdds::bytes::Bytes::copy_from_slice(&value.0[4..]))
            }
            _ => Err(RawError(value.0.iter().take(4).copied().collect())),
        }
    }
}

/// The QoS of one endpoint, as far as recording and playing need it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EndpointQos {
    /// Reliable (else best effort).
    pub reliable: bool,
    /// Transient local (else volatile).
    pub transient_local: bool,
    /// Keep-last depth.
    pub depth: usize,
}

impl EndpointQos {
    /// ROS 2's default: reliable, volatile, keep last 10.
    pub const DEFAULT: EndpointQos = EndpointQos {
        reliable: true,
        transient_local: false,
        depth: 10,
    };

    /// A latched topic's (`/robot_description`, `/tf_static`): reliable, transient local, keep
    /// last 1, so that a subscriber that comes later still gets the last message.
    pub const LATCHED: EndpointQos = EndpointQos {
        reliable: true,
        transient_local: true,
        depth: 1,
    };

    /// As a ros2-client QoS profile, for the nodes' publishers and subscriptions.
    pub fn profile(&self) -> QosProfile {
        let p = QosProfile::publisher_default();
        let p = if self.reliable {
            p.reliability_reliable(WhenFull::DEFAULT)
        } else {
            p.reliability_best_effort()
        };
        p.durability(if self.transient_local {
            Durability::TransientLocal
        } else {
            Durability::Volatile
        })
        .history(History::KeepLast { depth: self.depth })
    }

    /// What a discovered writer offers (unset policies read as the DDS defaults: best effort,
    /// volatile), with keep-last `depth`.
    pub fn of_writer(w: &rustdds::discovery::DiscoveredWriterData, depth: usize) -> Self {
        let t = &w.publication_topic_data;
        EndpointQos {
            reliable: matches!(t.reliability, Some(policy::Reliability::Reliable { .. })),
            transient_local: matches!(
                t.durability,
                Some(
                    policy::Durability::TransientLocal
                        | policy::Durability::Transient
                        | policy::Durability::Persistent
                )
            ),
            depth,
        }
    }

    fn policies(&self) -> rustdds::QosPolicies {
        rustdds::QosPolicyBuilder::new()
            .reliability(if self.reliable {
                policy::Reliability::Reliable {
                    max_blocking_time: rustdds::Duration::from_millis(100),
                }
            } else {
                policy::Reliability::BestEffort
            })
            .durability(if self.transient_local {
                policy::Durability::TransientLocal
            } else {
                policy::Durability::Volatile
            })
            .history(policy::History::KeepLast {
                depth: self.depth as i32,
            })
            .build()
    }
}

fn raw_topic(
    ctx: &Context,
    ros_topic: &str,
    ros_type: &str,
    qos: &rustdds::QosPolicies,
) -> Result<rustdds::Topic, DdsError> {
    let dds_type = dds_type_name(ros_type).ok_or_else(|| {
        err(format!("topic {ros_topic}"))(format!("`{ros_type}` is not a ROS type name (pkg/msg/Type)"))
    })?;
    if !ros_topic.starts_with('/') {
        return Err(err(format!("topic {ros_topic}"))(
            "a fully qualified name starts with `/`".into(),
        ));
    }
    ctx.domain_participant()
        .create_topic(format!("rt{ros_topic}"), dds_type, qos, rustdds::TopicKind::NoKey)
        .map_err(|e| err(format!("topic {ros_topic}"))(e.to_string()))
}

/// A reader of whatever arrives on ROS topic `ros_topic` (fully qualified) of ROS type
/// `ros_type`, kept as raw CDR.
pub fn raw_reader(
    ctx: &Context,
    ros_topic: &str,
    ros_type: &str,
    qos: EndpointQos,
) -> Result<DataReader<RawCdr, RawAdapter>, DdsError> {
    let q = qos.policies();
    let topic = raw_topic(ctx, ros_topic, ros_type, &q)?;
    let what = || err(format!("reader of {ros_topic}"));
    ctx.domain_participant()
        .create_subscriber(&q)
        .map_err(|e| what()(e.to_string()))?
        .create_datareader_no_key::<RawCdr, RawAdapter>(&topic, Some(q))
        .map_err(|e| what()(e.to_string()))
}

/// A writer of raw CDR messages on ROS topic `ros_topic` (fully qualified) of ROS type `ros_type`.
pub fn raw_writer(
    ctx: &Context,
    ros_topic: &str,
    ros_type: &str,
    qos: EndpointQos,
) -> Result<DataWriter<RawCdr, RawAdapter>, DdsError> {
    let q = qos.policies();
    let topic = raw_topic(ctx, ros_topic, ros_type, &q)?;
    let what = || err(format!("writer on {ros_topic}"));
    ctx.domain_participant()
        .create_publisher(&q)
        .map_err(|e| what()(e.to_string()))?
        .create_datawriter_no_key::<RawCdr, RawAdapter>(&topic, Some(q))
        .map_err(|e| what()(e.to_string()))
}

/// Nanoseconds since the Unix epoch of a DDS timestamp.
pub fn timestamp_nanos(t: rustdds::Timestamp) -> u64 {
    let ticks = t.to_ticks();
    let (sec, frac) = (ticks >> 32, ticks & 0xffff_ffff);
    sec * 1_000_000_000 + ((frac * 1_000_000_000) >> 32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn type_names_map_both_ways() {
        assert_eq!(
            dds_type_name("std_msgs/msg/Float64MultiArray").as_deref(),
            Some("std_msgs::msg::dds_::Float64MultiArray_")
        );
        assert_eq!(
            ros_type_name("rosgraph_msgs::msg::dds_::Clock_").as_deref(),
            Some("rosgraph_msgs/msg/Clock")
        );
        for t in crate::ALL {
            assert_eq!(dds_type_name(t.name), Some(t.dds_name()));
            assert_eq!(ros_type_name(&t.dds_name()).as_deref(), Some(t.name));
        }
        assert_eq!(dds_type_name("Float64"), None);
        assert_eq!(ros_type_name("Float64_"), None);
        assert_eq!(ros_type_name("a::msg::Float64_"), None);
    }

    #[test]
    fn raw_messages_keep_their_bytes() {
        use rustdds::no_key::{DeserializerAdapter, SerializerAdapter};
        let msg = crate::encode(&crate::Float64Msg { data: 1.5 });
        let wire = RawAdapter::to_bytes(&RawCdr(msg.clone())).unwrap();
        assert_eq!(&wire[..], &msg[4..]);
        let back = RawAdapter::from_bytes(&wire, rustdds::RepresentationIdentifier::CDR_LE).unwrap();
        assert_eq!(back.0, msg);
        assert!(RawAdapter::to_bytes(&RawCdr(vec![0, 0, 0, 0, 1])).is_err());
        assert!(RawAdapter::to_bytes(&RawCdr(vec![0])).is_err());
    }

    #[test]
    fn dds_timestamps_convert_to_nanoseconds() {
        // 2 s and a quarter: fraction 2^30 of 2^32.
        let t = rustdds::Timestamp::from_ticks((2u64 << 32) | (1 << 30));
        assert_eq!(timestamp_nanos(t), 2_250_000_000);
    }
}
