//! `bag play`: republishes a bag's messages over DDS at their recorded timing (scaled by a
//! rate, or as fast as possible), optionally with `/clock` from the bag's times.
//!
//! Messages go out as they are stored (raw CDR), so any type plays, known to `msgs` or not,
//! as long as the topic's type is a ROS name (`pkg/msg/Type`) and the message is
//! little-endian CDR. Each topic is offered with the reliability and durability its
//! recorded publishers offered (`offered_qos_profiles`).

use crate::{BagError, BagInfo, BagMessage, Result, read_readable};
use msgs::dds::{self, Context, EndpointQos, RawAdapter, RawCdr};
use rustdds::no_key::DataWriter;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// One `--remap FROM:=TO` of `bag play`: both names normalised as `bag record` writes them,
/// the new one checked as a ROS topic name (the check `controller_node -r` makes), else why not.
pub fn parse_remap(r: &str) -> std::result::Result<(String, String), String> {
    let (from, to) = r
        .split_once(":=")
        .map(|(a, b)| (crate::record::normalise(a), crate::record::normalise(b)))
        .ok_or_else(|| format!("--remap {r}: expected FROM:=TO"))?;
    dds::topic_name(&to).map_err(|e| format!("--remap {r}: {e}"))?;
    Ok((from, to))
}

/// How to play.
#[derive(Debug, Clone)]
pub struct PlayOptions {
    /// Speed factor on the recorded timing (2 = twice as fast).
    pub rate: f64,
    /// No waiting between messages.
    pub fast: bool,
    /// Play again from the start until stopped.
    pub repeat: bool,
    /// Publish `/clock` (`rosgraph_msgs/msg/Clock`) at this many Hz of wall time, from the
    /// bag's times.
    pub clock_hz: Option<f64>,
    /// Only these topics (empty: all).
    pub topics: Vec<String>,
    /// Topic renames `from` -> `to`.
    pub remap: BTreeMap<String, String>,
    /// Wait this long after creating the publishers, so subscribers can match first.
    pub delay: Duration,
    /// Progress lines on stderr.
    pub progress: bool,
}

/// What a play did.
#[derive(Debug)]
pub struct Played {
    /// Messages published.
    pub messages: u64,
}

/// The reliability and durability of the first offered profile (defaults where missing).
fn offered(qos: &serde_yaml::Value) -> EndpointQos {
    let first = qos.as_sequence().and_then(|s| s.first());
    let get = |k: &str| first.and_then(|p| p.get(k));
    // rosbag2 9 writes strings, 8 and earlier integers (1 = reliable / transient local).
    let is = |k: &str, word: &str, code: u64| match get(k) {
        Some(serde_yaml::Value::String(s)) => s == word,
        Some(v) => v.as_u64() == Some(code),
        None => false,
    };
    EndpointQos {
        reliable: get("reliability").is_none() || is("reliability", "reliable", 1),
        transient_local: is("durability", "transient_local", 1),
        depth: 1000,
    }
}

/// A DDS writer of raw CDR.
type Writer = DataWriter<RawCdr, RawAdapter>;

/// Plays the bag in `dir` on the current domain (see [`msgs::dds`]) until its end (or, with
/// `repeat`, until `stop`).
pub fn play(dir: &Path, opts: &PlayOptions, stop: &AtomicBool) -> Result<Played> {
    let bad = |problem: String| BagError::new(dir, problem);
    // A bag of a day played at the slowest rate lasts at most a thousand days; anything slower
    // is a typo, and its times would not fit a Duration.
    if !(opts.rate.is_finite() && (1e-3..=1e6).contains(&opts.rate)) {
        return Err(bad(format!(
            "rate {} is not between 0.001 and 1000000",
            opts.rate
        )));
    }
    let info = BagInfo::read(dir)?;
    let (mut messages, damage) = read_readable(dir)?;
    if let Some(e) = damage {
        eprintln!(
            "bag play: warning: {e}; playing the {} messages before it",
            messages.len()
        );
    }
    let ctx = dds::context().map_err(|e| BagError::caused(dir, e))?;
    let writers = writers(&ctx, &info, opts).map_err(bad)?;
    let clock = match opts.clock_hz {
        Some(hz) if hz > 0.0 && hz.is_finite() => Some((
            dds::raw_writer(&ctx, "/clock", msgs::CLOCK.name, EndpointQos::DEFAULT)
                .map_err(|e| BagError::caused(dir, e))?,
            Duration::from_secs_f64(1.0 / hz),
        )),
        Some(hz) => return Err(bad(format!("clock rate {hz} Hz is not a positive number"))),
        None => None,
    };
    messages.retain(|m| writers.contains_key(&m.topic));
    messages.sort_by_key(|m| m.log_time); // stable: file order among equal times
    std::thread::sleep(opts.delay);
    let start = messages.first().map_or(info.start_ns(), |m| m.log_time);
    let player = Player {
        writers,
        clock,
        opts,
        start,
    };
    let played = player.run(&messages, stop).map_err(bad)?;
    // Give reliable readers a moment to fetch the last messages before the writers go.
    std::thread::sleep(Duration::from_millis(300));
    Ok(Played { messages: played })
}

/// A writer per topic to play (renamed as `opts.remap` says), with its recorded publishers'
/// QoS; topics of a type this player cannot publish are skipped with a warning.
fn writers(
    ctx: &Context,
    info: &BagInfo,
    opts: &PlayOptions,
) -> std::result::Result<BTreeMap<String, Writer>, String> {
    let wanted: Vec<String> = opts.topics.iter().map(|t| crate::record::normalise(t)).collect();
    let mut writers = BTreeMap::new();
    for t in &info.topics_with_message_count {
        let m = &t.topic_metadata;
        if !wanted.is_empty() && !wanted.contains(&m.name) {
            continue;
        }
        if m.serialization_format != "cdr" || dds::dds_type_name(&m.ty).is_none() {
            eprintln!(
                "bag play: skipping {}: type `{}` in `{}` serialisation is not a ROS message this player can publish",
                m.name, m.ty, m.serialization_format
            );
            continue;
        }
        let to = opts.remap.get(&m.name).cloned().unwrap_or_else(|| m.name.clone());
        let w =
            dds::raw_writer(ctx, &to, &m.ty, offered(&m.offered_qos_profiles)).map_err(|e| e.to_string())?;
        if opts.progress {
            eprintln!(
                "bag play: {} -> {to} ({}, {} messages)",
                m.name, m.ty, t.message_count
            );
        }
        writers.insert(m.name.clone(), w);
    }
    for from in opts.remap.keys() {
        if !info
            .topics_with_message_count
            .iter()
            .any(|t| &t.topic_metadata.name == from)
        {
            return Err(format!("remap {from}: the bag has no such topic"));
        }
    }
    Ok(writers)
}

/// The playing: writers, the `/clock` writer and its period, the bag time of the first message.
struct Player<'a> {
    writers: BTreeMap<String, Writer>,
    clock: Option<(Writer, Duration)>,
    opts: &'a PlayOptions,
    start: u64,
}

impl Player<'_> {
    /// Publishes `messages` at their times (again and again with `repeat`) until the end or
    /// `stop`; the messages published.
    fn run(&self, messages: &[BagMessage], stop: &AtomicBool) -> std::result::Result<u64, String> {
        let (mut played, mut last_progress) = (0u64, Instant::now());
        loop {
            let (t0, mut next_clock) = (Instant::now(), Instant::now());
            for m in messages {
                if !self.wait_for(m.log_time, t0, &mut next_clock, stop) {
                    return Ok(played);
                }
                if let Err(e) = self.writers[&m.topic].write(RawCdr(m.data.clone()), None) {
                    return Err(format!("publishing on {}: {e:?}", m.topic));
                }
                played += 1;
                if self.opts.progress && last_progress.elapsed() >= Duration::from_secs(5) {
                    last_progress = Instant::now();
                    eprintln!("bag play: {played} messages published");
                }
            }
            if !self.opts.repeat || messages.is_empty() {
                return Ok(played);
            }
        }
    }

    /// Waits until the message of bag time `log_time` is due (at once with `fast`), publishing
    /// `/clock` on its period meanwhile; false when stopped.
    fn wait_for(&self, log_time: u64, t0: Instant, next_clock: &mut Instant, stop: &AtomicBool) -> bool {
        let opts = self.opts;
        let due = Duration::from_secs_f64((log_time - self.start) as f64 * 1e-9 / opts.rate);
        loop {
            if stop.load(Ordering::Relaxed) {
                return false;
            }
            let now = t0.elapsed();
            if let Some((w, period)) = &self.clock
                && Instant::now() >= *next_clock
            {
                let bag_now = if opts.fast {
                    log_time
                } else {
                    self.start + (now.as_secs_f64() * opts.rate * 1e9) as u64
                };
                let c = msgs::Clock {
                    clock: msgs::Time::from_nanos(bag_now.min(log_time)),
                };
                let _ = w.write(RawCdr(msgs::encode(&c)), None);
                *next_clock += *period;
            }
            if opts.fast || now >= due {
                return true;
            }
            let mut wait = due - now;
            if self.clock.is_some() {
                wait = wait.min(next_clock.saturating_duration_since(Instant::now()));
            }
            std::thread::sleep(wait.min(Duration::from_millis(50)));
        }
    }
}
