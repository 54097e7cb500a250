//! What both nodes (`controller_node`, `sim_robot`) do the same way around their own loops,
//! written once: the start of `main` (the ROS arguments or `--help`, the settings, the stop
//! flag, the DDS context and node) and the recorder (the node's bag with its named channels,
//! one `log` for every message, one `finish` that says what it wrote).

use crate::ros_args::RosArgs;
use bags::{BagError, BagWriter, TopicId};
use msgs::dds::EndpointQos;
use std::error::Error;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// A node started: its arguments and settings, its stop flag and its DDS node.
pub struct Started<S> {
    /// The ROS arguments.
    pub args: RosArgs,
    /// The node's settings, read from them.
    pub settings: S,
    /// Raised by SIGINT, SIGTERM or the launcher's end ([`crate::stop_flag`]).
    pub stop: Arc<AtomicBool>,
    /// The DDS node (dropped before the context it was made in).
    pub node: ros2_client::Node,
    /// Kept for as long as the `Started` value: destructure it from a named binding, not from
    /// `start(..)` directly, or the context is dropped at the end of that statement.
    _ctx: ros2_client::Context,
}

/// Parses `argv` (without the program name) as `name`'s ROS arguments, or prints `help` and
/// gives `None`; reads the settings with `settings` before anything opens DDS, so that bad
/// parameters fail first; then raises the stop flag and opens the node.
pub fn start<S>(
    name: &str,
    help: &str,
    argv: &[String],
    settings: impl FnOnce(&RosArgs) -> Result<S, Box<dyn Error>>,
) -> Result<Option<Started<S>>, Box<dyn Error>> {
    let Some(args) = crate::ros_args::help_or_parse(name, help, argv)? else {
        return Ok(None);
    };
    let settings = settings(&args)?;
    let stop = crate::stop_flag()?;
    let ctx = crate::dds::context()?;
    let node = crate::dds::node(&ctx, &args)?;
    Ok(Some(Started {
        args,
        settings,
        stop,
        node,
        _ctx: ctx,
    }))
}

/// A node's bag when it records (`record:=DIR`), with the node's named channels `C`.
pub struct Recorder<C> {
    bag: Option<(BagWriter, C)>,
    dir: String,
}

impl<C> Recorder<C> {
    /// The bag of a run recorded into a new directory `dir` with `topics` (names resolved by
    /// the node's ROS arguments, so remaps show in the bag; each with the QoS it is published
    /// with), whose ids `name` turns into the node's channels; nothing without `dir`.
    pub fn open<const N: usize>(
        dir: Option<&str>,
        args: &RosArgs,
        topics: &[(&str, &'static msgs::MsgType, EndpointQos); N],
        name: impl FnOnce([TopicId; N]) -> C,
    ) -> Result<Self, BagError> {
        let Some(dir) = dir else {
            return Ok(Recorder {
                bag: None,
                dir: String::new(),
            });
        };
        let mut w = BagWriter::create(std::path::Path::new(dir))?;
        let mut ids = Vec::with_capacity(N);
        for &(topic, ty, qos) in topics {
            ids.push(w.add_topic_with(&args.resolve(topic), &ty.into(), &bags::qos_profiles(qos))?);
        }
        let ids = ids
            .try_into()
            .unwrap_or_else(|_| unreachable!("one id per topic"));
        Ok(Recorder {
            bag: Some((w, name(ids))),
            dir: dir.into(),
        })
    }

    /// Writes `msg` stamped `t_ns` on the channel `ch` picks, when recording.
    pub fn log<T: msgs::RosMessage>(
        &mut self,
        ch: fn(&C) -> TopicId,
        t_ns: u64,
        msg: &T,
    ) -> Result<(), BagError> {
        match &mut self.bag {
            Some((w, c)) => w.write(ch(c), t_ns, t_ns, msg),
            None => Ok(()),
        }
    }

    /// Finishes the bag (when recording) and says on `log` what `node` recorded.
    pub fn finish(&mut self, node: &str, log: &crate::log::Logger) -> Result<(), BagError> {
        if let Some((w, _)) = self.bag.take() {
            let info = w.finish()?;
            log.info(&format!(
                "{node}: recorded {} messages on {} topics into {}",
                info.message_count,
                info.topics_with_message_count.len(),
                self.dir
            ));
        }
        Ok(())
    }
}
