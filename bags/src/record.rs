//! `bag record`: subscribes over DDS to the chosen topics (or all), as their publishers
//! appear, and writes every message as it arrived into a new bag.
//!
//! A topic is recorded once a publisher of it is discovered; the recorder's reader asks for
//! what that publisher offers (reliable or best effort, volatile or transient local), like
//! `ros2 bag record`. Messages go to the bag as they arrived (raw CDR, not decoded), with the
//! receive time as log time and the writer's source timestamp as publish time. Chunks go to
//! the file every second ([`crate::FLUSH_PERIOD`]), so a recorder killed with SIGKILL loses at
//! most the last second (see [`crate::reindex`]).

use crate::{BagError, BagWriter, Result, TopicId, TopicType, qos_profiles};
use msgs::dds::{self, EndpointQos, RawAdapter, RawCdr};
use rustdds::mio1::{Events, Interest, Poll, Token};
use rustdds::no_key::DataReader;
use std::collections::BTreeSet;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant, SystemTime};

/// What to record.
#[derive(Debug, Clone)]
pub struct RecordOptions {
    /// Fully qualified topic names; empty means every topic (`--all`).
    pub topics: Vec<String>,
    /// Stop after this much wall time (`None`: until `stop`).
    pub duration: Option<Duration>,
    /// Progress lines on stderr every few seconds.
    pub progress: bool,
}

/// What a recording holds at its end.
#[derive(Debug)]
pub struct Recorded {
    /// Messages written.
    pub messages: u64,
    /// Bytes of CDR written (before compression).
    pub bytes: u64,
    /// Topics recorded.
    pub topics: Vec<String>,
}

struct Sub {
    reader: DataReader<RawCdr, RawAdapter>,
    id: TopicId,
}

fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(SystemTime::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64)
}

/// Records into the new bag directory `out` on the current domain (`ROS_DOMAIN_ID`, loopback
/// unless asked otherwise; see [`msgs::dds`]) until `stop` is raised or the duration is over.
pub fn record(out: &Path, opts: &RecordOptions, stop: &AtomicBool) -> Result<Recorded> {
    let mut r = Recorder {
        ctx: dds::context().map_err(|e| dds_err(out, e))?,
        bag: BagWriter::create(out)?,
        poll: Poll::new().map_err(|e| io(out, e))?,
        subs: Vec::new(),
        seen: BTreeSet::new(),
        wanted: opts.topics.iter().map(|t| normalise(t)).collect(),
        out,
        progress: opts.progress,
    };
    let mut events = Events::with_capacity(64);
    let (mut bytes, t0) = (0u64, Instant::now());
    let mut last_discovery = None::<Instant>;
    let mut last_progress = Instant::now();
    while !stop.load(Ordering::Relaxed) && opts.duration.is_none_or(|d| t0.elapsed() < d) {
        if last_discovery.is_none_or(|t| t.elapsed() >= Duration::from_millis(100)) {
            last_discovery = Some(Instant::now());
            r.discover()?;
        }
        dds::wait(&mut r.poll, &mut events, Duration::from_millis(50)).map_err(|e| io(out, e))?;
        bytes += r.drain()?;
        if opts.progress && last_progress.elapsed() >= Duration::from_secs(5) {
            last_progress = Instant::now();
            eprintln!(
                "bag record: {} messages on {} topics, {:.1} MB, {:.0} s",
                r.bag.message_count(),
                r.subs.len(),
                bytes as f64 * 1e-6,
                t0.elapsed().as_secs_f64()
            );
        }
    }
    let info = r.bag.finish()?;
    Ok(Recorded {
        messages: info.message_count,
        bytes,
        topics: info
            .topics_with_message_count
            .iter()
            .map(|t| t.topic_metadata.name.clone())
            .collect(),
    })
}

/// A recording in progress: the DDS context, the bag, a reader per topic recorded.
struct Recorder<'a> {
    ctx: dds::Context,
    bag: BagWriter,
    poll: Poll,
    subs: Vec<Sub>,
    /// Topics already considered (recorded or refused).
    seen: BTreeSet<String>,
    /// The topics asked for (empty: all).
    wanted: BTreeSet<String>,
    out: &'a Path,
    progress: bool,
}

impl Recorder<'_> {
    /// Subscribes to every newly discovered ROS topic asked for whose type `msgs` describes,
    /// with the QoS its writer offers.
    fn discover(&mut self) -> Result<()> {
        for w in self.ctx.domain_participant().discovered_writers() {
            let t = &w.publication_topic_data;
            let Some(topic) = t.topic_name.strip_prefix("rt") else {
                continue; // not a ROS topic (DDS built-ins, services)
            };
            if self.seen.contains(topic) || !(self.wanted.is_empty() || self.wanted.contains(topic)) {
                continue;
            }
            self.seen.insert(topic.to_string());
            let Some(ty) = dds::ros_type_name(&t.type_name).and_then(|n| msgs::find(&n)) else {
                eprintln!(
                    "bag record: not recording {topic}: type `{}` has no description in multibrain's msgs crate, so its bag schema cannot be written",
                    t.type_name
                );
                continue;
            };
            let offered = EndpointQos::of_writer(&w, 10);
            let reader_qos = EndpointQos {
                depth: 1000,
                ..offered
            };
            let mut reader =
                dds::raw_reader(&self.ctx, topic, ty.name, reader_qos).map_err(|e| dds_err(self.out, e))?;
            let id = self
                .bag
                .add_topic_with(topic, &TopicType::from(ty), &qos_profiles(offered))?;
            self.poll
                .registry()
                .register(&mut reader, Token(self.subs.len()), Interest::READABLE)
                .map_err(|e| io(self.out, e))?;
            if self.progress {
                let how = if offered.reliable {
                    "reliable"
                } else {
                    "best effort"
                };
                eprintln!("bag record: recording {topic} ({}, {how})", ty.name);
            }
            self.subs.push(Sub { reader, id });
        }
        Ok(())
    }

    /// Writes every sample waiting into the bag; the bytes written.
    fn drain(&mut self) -> Result<u64> {
        let mut bytes = 0;
        for s in &mut self.subs {
            while let Ok(Some(sample)) = s.reader.take_next_sample() {
                let log = now_ns();
                let publish = sample
                    .sample_info()
                    .source_timestamp()
                    .map_or(log, dds::timestamp_nanos);
                let data = &sample.value().0;
                bytes += data.len() as u64;
                self.bag.write_cdr(s.id, log, publish, data)?;
            }
        }
        Ok(bytes)
    }
}

fn dds_err(out: &Path, e: dds::DdsError) -> BagError {
    BagError::caused(out, e)
}

/// `joint_states` -> `/joint_states`.
pub fn normalise(topic: &str) -> String {
    if topic.starts_with('/') {
        topic.to_string()
    } else {
        format!("/{topic}")
    }
}

fn io(out: &Path, e: std::io::Error) -> BagError {
    BagError::caused(out, e)
}
