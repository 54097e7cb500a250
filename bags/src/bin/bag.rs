//! `bag`: rosbag2 MCAP bags, like `ros2 bag`: `record`, `play`, `info`, `reindex`.
//!
//! DDS stays on loopback unless `ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET`; the domain is
//! `ROS_DOMAIN_ID` (see `msgs::dds`).

use bags::play::PlayOptions;
use bags::record::RecordOptions;
use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use cli_io::say;

#[derive(Parser)]
#[command(
    name = "bag",
    version,
    about = "rosbag2 MCAP bags: record, play, info, reindex"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Topics, types, counts and duration of a bag (counted from the file, not only from
    /// metadata.yaml)
    Info {
        /// The bag directory
        dir: PathBuf,
        /// Rewrite a damaged bag (a killed recorder) whole first: see `reindex`
        #[arg(long)]
        repair: bool,
    },
    /// Rewrite a bag's MCAP file and metadata.yaml from the messages that read (after a
    /// recorder was killed: everything up to the last flushed chunk)
    Reindex {
        /// The bag directory
        dir: PathBuf,
    },
    /// Record topics from DDS into a new bag until SIGINT (or --duration)
    Record {
        /// Topics to record (fully qualified or relative to /)
        topics: Vec<String>,
        /// Record every topic that has a publisher
        #[arg(short, long, conflicts_with = "topics")]
        all: bool,
        /// The bag directory to create
        #[arg(short, long)]
        output: PathBuf,
        /// Stop after this many seconds
        #[arg(long)]
        duration: Option<f64>,
        /// No progress lines
        #[arg(long)]
        quiet: bool,
    },
    /// Publish a bag's messages at their recorded timing
    Play {
        /// The bag directory
        dir: PathBuf,
        /// Speed factor (2 = twice as fast)
        #[arg(long, default_value_t = 1.0)]
        rate: f64,
        /// As fast as possible, ignoring the recorded timing
        #[arg(long)]
        fast: bool,
        /// Play again and again until SIGINT
        #[arg(long = "loop")]
        repeat: bool,
        /// Publish /clock from the bag's times at this many Hz
        #[arg(long, num_args = 0..=1, default_missing_value = "100", value_name = "HZ")]
        clock: Option<f64>,
        /// Only these topics
        #[arg(long, num_args = 1..)]
        topics: Vec<String>,
        /// Rename a topic: FROM:=TO
        #[arg(long, value_name = "FROM:=TO")]
        remap: Vec<String>,
        /// Seconds to wait after creating the publishers, so subscribers match first
        #[arg(long, default_value_t = 0.0)]
        delay: f64,
        /// No progress lines
        #[arg(long)]
        quiet: bool,
    },
}

fn main() -> ExitCode {
    match run(Cli::parse().command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bag: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn seconds(s: f64, what: &str) -> Result<Duration, Box<dyn std::error::Error>> {
    Duration::try_from_secs_f64(s).map_err(|_| format!("{what} {s} is not a number of seconds").into())
}

fn run(cmd: Command) -> Result<(), Box<dyn std::error::Error>> {
    match cmd {
        Command::Info { dir, repair } => {
            // `bag info | head`: end quietly on the closed pipe, as Unix tools do (Rust would
            // panic on the failed print). Not for record and play, which must finish their bag.
            cli_io::quiet_on_closed_pipe();
            if repair {
                reindex(&dir)?;
            }
            info(&dir)?;
        }
        Command::Reindex { dir } => reindex(&dir)?,
        Command::Record {
            topics,
            all,
            output,
            duration,
            quiet,
        } => {
            if topics.is_empty() && !all {
                return Err("name the topics to record, or --all".into());
            }
            let opts = RecordOptions {
                topics,
                duration: duration.map(|d| seconds(d, "--duration")).transpose()?,
                progress: !quiet,
            };
            let stop = cli_io::stop_flag()?;
            let r = bags::record::record(&output, &opts, &stop)?;
            eprintln!(
                "bag record: {} messages ({:.2} MB of CDR) on {} topics into {}",
                r.messages,
                r.bytes as f64 * 1e-6,
                r.topics.len(),
                output.display()
            );
        }
        Command::Play {
            dir,
            rate,
            fast,
            repeat,
            clock,
            topics,
            remap,
            delay,
            quiet,
        } => {
            let remap = remap
                .iter()
                .map(|r| bags::play::parse_remap(r))
                .collect::<Result<_, _>>()?;
            let opts = PlayOptions {
                rate,
                fast,
                repeat,
                clock_hz: clock,
                topics,
                remap,
                delay: seconds(delay, "--delay")?,
                progress: !quiet,
            };
            let stop = cli_io::stop_flag()?;
            let p = bags::play::play(&dir, &opts, &stop)?;
            eprintln!("bag play: {} messages published", p.messages);
        }
    }
    Ok(())
}

fn reindex(dir: &Path) -> bags::Result<()> {
    let r = bags::reindex(dir)?;
    match r.damage {
        Some(e) => eprintln!(
            "bag reindex: repaired: {} messages kept, every one that still decodes; the damaged original is kept beside it as .bak ({e})",
            r.info.message_count
        ),
        None => eprintln!("bag reindex: {} messages, file was whole", r.info.message_count),
    }
    Ok(())
}

fn info(dir: &Path) -> bags::Result<()> {
    let info = bags::BagInfo::read(dir)?;
    // Count what is really in the file, not only what metadata.yaml claims; a damaged file
    // is reported with what could be read before the damage.
    let (messages, damage) = bags::read_readable(dir)?;
    let secs = |ns: u64| ns as f64 * 1e-9;
    let (first, last) = messages
        .iter()
        .fold((u64::MAX, 0), |(a, b), m| (a.min(m.log_time), b.max(m.log_time)));
    let duration = if messages.is_empty() { 0 } else { last - first };
    say!("Files:             {}", info.files().join(", "));
    say!("Duration:          {:.3} s", secs(duration));
    say!(
        "Start:             {:.3} s",
        secs(if messages.is_empty() { 0 } else { first })
    );
    say!(
        "Messages:          {} (metadata.yaml: {})",
        messages.len(),
        info.message_count
    );
    say!("Topic information:");
    let mut known: Vec<String> = Vec::new();
    for t in &info.topics_with_message_count {
        let m = &t.topic_metadata;
        let n = messages.iter().filter(|x| x.topic == m.name).count();
        say!(
            "  Topic: {} | Type: {} | Count: {} | Serialization Format: {}",
            m.name,
            m.ty,
            n,
            m.serialization_format
        );
        if msgs::find(&m.ty).is_none() {
            eprintln!(
                "note: {} has type `{}`, which multibrain does not decode (it still plays and reindexes)",
                m.name, m.ty
            );
        }
        known.push(m.name.clone());
    }
    // Topics in the file that metadata.yaml does not list (a killed recorder's bag).
    let mut extra: Vec<(&str, &str)> = messages
        .iter()
        .filter(|m| !known.contains(&m.topic))
        .map(|m| (m.topic.as_str(), m.ty.as_str()))
        .collect();
    extra.sort();
    extra.dedup();
    for (topic, ty) in extra {
        let n = messages.iter().filter(|x| x.topic == topic).count();
        say!("  Topic: {topic} | Type: {ty} | Count: {n} | (not in metadata.yaml)");
    }
    if let Some(e) = damage {
        eprintln!("warning: the bag is damaged: {e}; `bag reindex` keeps what reads");
    }
    if messages.len() as u64 != info.message_count {
        eprintln!(
            "warning: the file holds {} messages, metadata.yaml says {}",
            messages.len(),
            info.message_count
        );
    }
    Ok(())
}
