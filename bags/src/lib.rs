//! rosbag2 bags in MCAP: a directory with `metadata.yaml` and one `.mcap` file, as ROS 2
//! (Iron and later) writes them, so `ros2 bag`, rosbags and Foxglove read them.
//!
//! The MCAP file has profile `ros2`; one `ros2msg` schema per type (the `.msg` text and its
//! dependencies), one `cdr` channel per topic with `offered_qos_profiles` and
//! `topic_type_hash` metadata; messages are CDR with the encapsulation header; zstd chunks with
//! message and chunk indexes and the statistics record. `metadata.yaml` is version 9 (Jazzy).

pub mod play;
pub mod record;
mod salvage;

use msgs::dds::EndpointQos;
use msgs::{MsgType, RosMessage};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

/// A bag problem, naming the file; the error behind it, if one is, as its source.
#[derive(Debug, thiserror::Error)]
#[error("bag {path}: {problem}")]
pub struct BagError {
    /// The bag directory or file.
    pub path: String,
    /// What went wrong (the source's message included).
    pub problem: String,
    /// The error behind it (the file system's, the MCAP library's, DDS's).
    #[source]
    pub source: Option<Box<dyn std::error::Error + Send + Sync>>,
}

impl BagError {
    /// A problem of the bag at `path`.
    pub fn new(path: &Path, problem: impl Into<String>) -> Self {
        BagError {
            path: path.display().to_string(),
            problem: problem.into(),
            source: None,
        }
    }

    /// The error `e` met on the bag at `path`, kept as the source.
    pub fn caused(path: &Path, e: impl std::error::Error + Send + Sync + 'static) -> Self {
        BagError {
            path: path.display().to_string(),
            problem: e.to_string(),
            source: Some(Box::new(e)),
        }
    }
}

/// Shorthand.
pub type Result<T> = std::result::Result<T, BagError>;

/// `offered_qos_profiles` as rosbag2 9 writes it, for one publisher with `qos`.
pub fn qos_profiles(qos: EndpointQos) -> serde_yaml::Value {
    let inf =
        serde_yaml::to_value(BTreeMap::from([("sec", 9223372036u64), ("nsec", 854775807)])).expect("plain");
    let mut m = serde_yaml::Mapping::new();
    for (k, v) in [
        ("history", serde_yaml::Value::from("keep_last")),
        ("depth", (qos.depth as u64).into()),
        (
            "reliability",
            if qos.reliable { "reliable" } else { "best_effort" }.into(),
        ),
        (
            "durability",
            if qos.transient_local {
                "transient_local"
            } else {
                "volatile"
            }
            .into(),
        ),
        ("deadline", inf.clone()),
        ("lifespan", inf.clone()),
        ("liveliness", "automatic".into()),
        ("liveliness_lease_duration", inf),
        ("avoid_ros_namespace_conventions", false.into()),
    ] {
        m.insert(k.into(), v);
    }
    serde_yaml::Value::Sequence(vec![serde_yaml::Value::Mapping(m)])
}

/// What a bag needs to know of a topic's type: its name, schema and RIHS01 hash.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicType {
    /// ROS type, e.g. `sensor_msgs/msg/JointState`.
    pub name: String,
    /// Schema encoding (`ros2msg` for the types of [`msgs`]).
    pub schema_encoding: String,
    /// Schema text.
    pub schema: Vec<u8>,
    /// RIHS01 type hash (empty when unknown).
    pub hash: String,
}

impl From<&MsgType> for TopicType {
    fn from(ty: &MsgType) -> Self {
        TopicType {
            name: ty.name.into(),
            schema_encoding: "ros2msg".into(),
            schema: ty.schema_text().into_bytes(),
            hash: ty.type_hash(),
        }
    }
}

/// One topic of a bag.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TopicMetadata {
    /// ROS name, e.g. `/joint_states`.
    pub name: String,
    /// ROS type, e.g. `sensor_msgs/msg/JointState`.
    #[serde(rename = "type")]
    pub ty: String,
    /// Always `cdr`.
    pub serialization_format: String,
    /// The publisher's QoS.
    pub offered_qos_profiles: serde_yaml::Value,
    /// RIHS01 type hash (absent before Iron).
    #[serde(default)]
    pub type_description_hash: String,
}

/// A topic and its message count.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TopicCount {
    /// The topic.
    pub topic_metadata: TopicMetadata,
    /// Messages on it.
    pub message_count: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Nanos {
    nanoseconds: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Since {
    nanoseconds_since_epoch: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct FileInfo {
    path: String,
    starting_time: Since,
    duration: Nanos,
    message_count: u64,
}

/// `metadata.yaml`'s content.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BagInfo {
    version: u32,
    storage_identifier: String,
    duration: Nanos,
    starting_time: Since,
    /// All messages.
    pub message_count: u64,
    /// Topics with their counts.
    pub topics_with_message_count: Vec<TopicCount>,
    #[serde(default)]
    compression_format: String,
    #[serde(default)]
    compression_mode: String,
    relative_file_paths: Vec<String>,
    #[serde(default)]
    files: Vec<FileInfo>,
    #[serde(default)]
    custom_data: serde_yaml::Value,
    #[serde(default)]
    ros_distro: String,
}

#[derive(Serialize, Deserialize)]
struct MetadataFile {
    rosbag2_bagfile_information: BagInfo,
}

impl BagInfo {
    /// Reads `dir/metadata.yaml`.
    pub fn read(dir: &Path) -> Result<Self> {
        let path = dir.join("metadata.yaml");
        let text = yaml_guard::read(&path).map_err(|e| BagError::caused(&path, e))?;
        Self::parse(&path, &text)
    }

    /// Parses `text`, the contents of the `metadata.yaml` at `path`.
    pub fn parse(path: &Path, text: &str) -> Result<Self> {
        let f: MetadataFile = yaml_guard::from_str(text).map_err(|e| BagError::caused(path, e))?;
        let info = f.rosbag2_bagfile_information;
        // A bag's files lie in its directory: `/dev/zero` or `../other` is no file of the bag.
        let inside = |f: &str| {
            let p = Path::new(f);
            p.components().count() > 0
                && p.components()
                    .all(|c| matches!(c, std::path::Component::Normal(_)))
        };
        if let Some(f) = info.relative_file_paths.iter().find(|f| !inside(f)) {
            return Err(BagError::new(
                path,
                format!("relative_file_paths: `{f}` is not a path inside the bag's directory"),
            ));
        }
        // A file listed twice would be read (and its messages counted) twice: a 21 MB list of one
        // file took 12 GB (issue 45, defect 6).
        let files = &info.relative_file_paths;
        if let Some((_, f)) = files.iter().enumerate().find(|(k, f)| files[..*k].contains(f)) {
            return Err(BagError::new(
                path,
                format!("relative_file_paths: `{f}` is listed twice"),
            ));
        }
        Ok(info)
    }

    /// First message time (ns).
    pub fn start_ns(&self) -> u64 {
        self.starting_time.nanoseconds_since_epoch
    }

    /// Last minus first message time (ns).
    pub fn duration_ns(&self) -> u64 {
        self.duration.nanoseconds
    }

    /// The MCAP files, relative to the bag directory.
    pub fn files(&self) -> &[String] {
        &self.relative_file_paths
    }
}

/// Handle of a topic in a [`BagWriter`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TopicId(usize);

struct Topic {
    meta: TopicMetadata,
    channel: u16,
    count: u64,
}

/// Writes one bag directory. `metadata.yaml` is written at creation (no messages yet) and
/// again by [`BagWriter::finish`]. The current chunk goes to the file at least every
/// [`FLUSH_PERIOD`] of wall time while messages come, so a writer that never finishes (a killed
/// recorder or node) leaves an MCAP file without its summary that reads up to the last flushed
/// chunk and is made whole again by [`reindex`].
pub struct BagWriter {
    dir: PathBuf,
    file: String,
    writing: PathBuf,
    mcap: mcap::Writer<BufWriter<File>>,
    schemas: BTreeMap<String, u16>,
    topics: Vec<Topic>,
    times: Option<(u64, u64)>,
    sequence: u32,
    flushed: std::time::Instant,
}

/// How often a writer ends its chunk and hands it to the operating system, at most: what a
/// killed writer can lose.
pub const FLUSH_PERIOD: std::time::Duration = std::time::Duration::from_secs(1);

impl BagWriter {
    /// Creates the bag directory `dir` (it must not exist yet) with zstd chunks.
    pub fn create(dir: &Path) -> Result<Self> {
        let bad = |problem: String| BagError::new(dir, problem);
        if dir.exists() {
            return Err(bad("already exists; choose a new directory for the bag".into()));
        }
        std::fs::create_dir_all(dir).map_err(|e| BagError::caused(dir, e))?;
        let name = dir
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("bag")
            .to_string();
        let file = format!("{name}_0.mcap");
        let w = Self::open(dir, file.clone(), dir.join(&file))?;
        w.write_metadata()?;
        Ok(w)
    }

    fn open(dir: &Path, file: String, writing: PathBuf) -> Result<Self> {
        let out = File::create(&writing).map_err(|e| BagError::caused(&writing, e))?;
        // Held while the file is written, so that `reindex` refuses a bag being recorded.
        out.try_lock()
            .map_err(|e| BagError::new(&writing, format!("cannot lock it for writing: {e}")))?;
        let mcap = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!("multibrain bags ", env!("CARGO_PKG_VERSION")))
            .compression(Some(mcap::Compression::Zstd))
            .chunk_size(Some(256 * 1024))
            .create(BufWriter::new(out))
            .map_err(|e| BagError::caused(&writing, e))?;
        Ok(BagWriter {
            dir: dir.to_path_buf(),
            file,
            writing,
            mcap,
            schemas: BTreeMap::new(),
            topics: Vec::new(),
            times: None,
            sequence: 0,
            flushed: std::time::Instant::now(),
        })
    }

    fn bad(&self, e: impl std::error::Error + Send + Sync + 'static) -> BagError {
        BagError::caused(&self.dir, e)
    }

    /// Adds topic `name` of type `ty`, offered with ROS 2's default QoS.
    pub fn add_topic(&mut self, name: &str, ty: &'static MsgType) -> Result<TopicId> {
        self.add_topic_with(name, &ty.into(), &qos_profiles(EndpointQos::DEFAULT))
    }

    /// Adds topic `name` of type `ty`, with its publishers' `offered_qos_profiles`.
    pub fn add_topic_with(&mut self, name: &str, ty: &TopicType, qos: &serde_yaml::Value) -> Result<TopicId> {
        let schema = match self.schemas.get(&ty.name) {
            Some(&s) => s,
            None => {
                let s = self
                    .mcap
                    .add_schema(&ty.name, &ty.schema_encoding, &ty.schema)
                    .map_err(|e| self.bad(e))?;
                self.schemas.insert(ty.name.clone(), s);
                s
            }
        };
        let meta = TopicMetadata {
            name: name.to_string(),
            ty: ty.name.clone(),
            serialization_format: "cdr".into(),
            offered_qos_profiles: qos.clone(),
            type_description_hash: ty.hash.clone(),
        };
        let mut channel_meta = BTreeMap::from([(
            "offered_qos_profiles".to_string(),
            serde_yaml::to_string(qos).expect("plain").trim_end().to_string(),
        )]);
        if !ty.hash.is_empty() {
            channel_meta.insert("topic_type_hash".to_string(), ty.hash.clone());
        }
        let channel = self
            .mcap
            .add_channel(schema, name, "cdr", &channel_meta)
            .map_err(|e| self.bad(e))?;
        self.topics.push(Topic {
            meta,
            channel,
            count: 0,
        });
        Ok(TopicId(self.topics.len() - 1))
    }

    /// Writes one message already in CDR (with its encapsulation header); times in ns.
    pub fn write_cdr(&mut self, topic: TopicId, log_time: u64, publish_time: u64, cdr: &[u8]) -> Result<()> {
        let t = &mut self.topics[topic.0];
        t.count += 1;
        self.sequence += 1;
        let header = mcap::records::MessageHeader {
            channel_id: t.channel,
            sequence: self.sequence,
            log_time,
            publish_time,
        };
        self.times = Some(match self.times {
            None => (log_time, log_time),
            Some((a, b)) => (a.min(log_time), b.max(log_time)),
        });
        self.mcap
            .write_to_known_channel(&header, cdr)
            .map_err(|e| BagError::caused(&self.dir, e))?;
        if self.flushed.elapsed() >= FLUSH_PERIOD {
            self.flush()?;
        }
        Ok(())
    }

    /// Writes one message.
    pub fn write<T: RosMessage>(
        &mut self,
        topic: TopicId,
        log_time: u64,
        publish_time: u64,
        msg: &T,
    ) -> Result<()> {
        self.write_cdr(topic, log_time, publish_time, &msgs::encode(msg))
    }

    /// Ends the current chunk and hands everything written so far to the operating system: if
    /// the process dies after this, those messages survive (see [`reindex`]).
    pub fn flush(&mut self) -> Result<()> {
        self.flushed = std::time::Instant::now();
        self.mcap.flush().map_err(|e| self.bad(e))
    }

    /// Messages written so far.
    pub fn message_count(&self) -> u64 {
        self.topics.iter().map(|t| t.count).sum()
    }

    fn info(&self) -> BagInfo {
        let (start, end) = self.times.unwrap_or((0, 0));
        let count = self.message_count();
        BagInfo {
            version: 9,
            storage_identifier: "mcap".into(),
            duration: Nanos {
                nanoseconds: end - start,
            },
            starting_time: Since {
                nanoseconds_since_epoch: start,
            },
            message_count: count,
            topics_with_message_count: self
                .topics
                .iter()
                .map(|t| TopicCount {
                    topic_metadata: t.meta.clone(),
                    message_count: t.count,
                })
                .collect(),
            compression_format: String::new(),
            compression_mode: String::new(),
            relative_file_paths: vec![self.file.clone()],
            files: vec![FileInfo {
                path: self.file.clone(),
                starting_time: Since {
                    nanoseconds_since_epoch: start,
                },
                duration: Nanos {
                    nanoseconds: end - start,
                },
                message_count: count,
            }],
            custom_data: serde_yaml::Value::Mapping(Default::default()),
            ros_distro: "jazzy".into(),
        }
    }

    fn write_metadata(&self) -> Result<BagInfo> {
        let info = self.info();
        let text = serde_yaml::to_string(&MetadataFile {
            rosbag2_bagfile_information: info.clone(),
        })
        .expect("metadata serialises");
        // Written under a temporary name and renamed, so metadata.yaml is never half there.
        let tmp = self.dir.join(".metadata.yaml.tmp");
        std::fs::write(&tmp, text).map_err(|e| self.bad(e))?;
        std::fs::rename(&tmp, self.dir.join("metadata.yaml")).map_err(|e| self.bad(e))?;
        Ok(info)
    }

    /// Finishes the MCAP file (summary, indexes, statistics) and writes `metadata.yaml`.
    pub fn finish(mut self) -> Result<BagInfo> {
        self.mcap.finish().map_err(|e| self.bad(e))?;
        let target = self.dir.join(&self.file);
        if self.writing != target {
            std::fs::rename(&self.writing, &target).map_err(|e| self.bad(e))?;
        }
        self.write_metadata()
    }
}

/// One stored message.
#[derive(Debug, Clone, PartialEq)]
pub struct BagMessage {
    /// Topic name.
    pub topic: String,
    /// ROS type name.
    pub ty: String,
    /// Receive time (ns).
    pub log_time: u64,
    /// Send time (ns).
    pub publish_time: u64,
    /// CDR with the encapsulation header.
    pub data: Vec<u8>,
}

/// Every message of the bag in `dir`, in file order; an error if any part does not read.
pub fn read_messages(dir: &Path) -> Result<Vec<BagMessage>> {
    let (messages, error) = read_readable(dir)?;
    match error {
        Some(e) => Err(e),
        None => Ok(messages),
    }
}

/// The messages of the bag in `dir` up to the first unreadable record (a truncated or damaged
/// file), and the error that stopped the reading, if any. `metadata.yaml` must read.
pub fn read_readable(dir: &Path) -> Result<(Vec<BagMessage>, Option<BagError>)> {
    let info = BagInfo::read(dir)?;
    let mut out = Vec::new();
    let files: Vec<PathBuf> = info.files().iter().map(|f| dir.join(f)).collect();
    let error = scan(&files, |m| out.push(bag_message(m)));
    Ok((out, error))
}

/// A message as [`read_messages`] gives it.
fn bag_message(m: mcap::Message<'_>) -> BagMessage {
    BagMessage {
        topic: m.channel.topic.clone(),
        ty: m
            .channel
            .schema
            .as_ref()
            .map(|s| s.name.clone())
            .unwrap_or_default(),
        log_time: m.log_time,
        publish_time: m.publish_time,
        data: m.data.into_owned(),
    }
}

/// Every message that decodes in `bytes`, the contents of the MCAP file `path`, and the
/// damage found, if any (as [`read_readable`] reads each file of a bag).
pub fn read_mcap(path: &Path, bytes: &[u8]) -> (Vec<BagMessage>, Option<BagError>) {
    let mut out = Vec::new();
    let damage = scan_bytes(path, bytes, &mut |m| out.push(bag_message(m)));
    (out, damage)
}

/// Feeds every message of `files` that decodes to `f`, in file order ([`scan_bytes`]). The
/// first damage found, if any.
fn scan(files: &[PathBuf], mut f: impl FnMut(mcap::Message<'_>)) -> Option<BagError> {
    let mut damage = None;
    for path in files {
        let found = match std::fs::read(path) {
            Ok(bytes) => scan_bytes(path, &bytes, &mut f),
            Err(e) => Some(BagError::caused(path, e)),
        };
        if let Some(e) = found {
            damage.get_or_insert(e);
        }
    }
    damage
}

/// Feeds every message of `bytes` (the MCAP file `path`) that decodes to `f`, in file order:
/// a whole file through the MCAP reader, a damaged one through [`salvage`] (every chunk that
/// still decodes, after the damage too). The damage, if any.
fn scan_bytes(path: &Path, bytes: &[u8], f: &mut impl FnMut(mcap::Message<'_>)) -> Option<BagError> {
    // The walk first: the mcap crate's reader reserves whatever length a record inside a
    // chunk claims (a forged one aborted `bag info`), so it only reads files whose every
    // chunk the walk has unpacked and checked.
    let found = salvage::salvage(bytes);
    let failure = if found.damaged.is_empty() && found.magic && found.orphans == 0 {
        let whole: std::result::Result<Vec<_>, _> = mcap::MessageStream::new(bytes).and_then(|s| s.collect());
        match whole {
            Ok(messages) => {
                messages.into_iter().for_each(f);
                return None;
            }
            Err(e) => e.to_string(),
        }
    } else {
        "a record or chunk does not decode".to_string()
    };
    let n = found.messages.len();
    found.messages.into_iter().for_each(f);
    let ranges: Vec<String> = found
        .damaged
        .iter()
        .map(|r| format!("{}-{}", r.start, r.end))
        .collect();
    let mut problem = format!(
        "damaged ({failure}): {n} messages read, {} damaged byte range(s) skipped ({})",
        found.damaged.len(),
        ranges.join(", ")
    );
    if !found.magic {
        problem += "; no MCAP magic at the start";
    }
    if found.orphans > 0 {
        problem += &format!("; {} messages of channels no record defines", found.orphans);
    }
    Some(BagError::new(path, problem))
}

/// What [`reindex`] did.
#[derive(Debug)]
pub struct Reindexed {
    /// The bag as it is now.
    pub info: BagInfo,
    /// Why the old file ended early (a recorder killed mid-write), if it did.
    pub damage: Option<BagError>,
}

/// Rewrites the bag in `dir` whole: every message of its MCAP file (named by `metadata.yaml`,
/// or else the directory's only `.mcap` file) that still decodes, after damage too (see
/// [`salvage`]), into a new file with summary, indexes and statistics, and a new
/// `metadata.yaml` that counts them. A damaged original is kept beside it as `NAME.bak` (and
/// `metadata.yaml.bak`); a file with nothing readable is refused and left as it is.
pub fn reindex(dir: &Path) -> Result<Reindexed> {
    let bad = |problem: String| BagError::new(dir, problem);
    let file = reindex_file(dir).map_err(bad)?;
    let _recorder_out = not_being_written(&dir.join(&file))?;
    let writing = dir.join(format!(".{file}.reindex"));
    let mut w = BagWriter::open(dir, file.clone(), writing.clone())?;
    let mut ids: BTreeMap<u16, TopicId> = BTreeMap::new();
    let mut failed: Option<BagError> = None;
    let damage = scan(&[dir.join(&file)], |m| {
        if failed.is_none()
            && let Err(e) = copy_message(&mut w, &mut ids, &m)
        {
            failed = Some(e);
        }
    });
    let kept = match (failed, &damage) {
        (Some(e), _) => Err(e),
        (None, Some(d)) if ids.is_empty() => Err(bad(format!(
            "nothing in {file} can be read, so it is left as it is: {}",
            d.problem
        ))),
        // Keep what was there: the damaged file and its metadata, beside the repaired bag.
        (None, Some(_)) => keep_backups(dir, &file).map_err(bad),
        (None, None) => Ok(()),
    };
    if let Err(e) = kept {
        let _ = std::fs::remove_file(&writing);
        return Err(e);
    }
    let info = w.finish()?;
    Ok(Reindexed { info, damage })
}

/// The MCAP file at `path`, locked: refused while a [`BagWriter`] (a recorder, in this or
/// another process) still writes it, since a repair then would copy what is written so far and
/// the recorder's metadata would count what the repair lost (issue 45, defect 5).
fn not_being_written(path: &Path) -> Result<File> {
    let file = File::open(path).map_err(|e| BagError::caused(path, e))?;
    match file.try_lock() {
        Ok(()) => Ok(file),
        Err(std::fs::TryLockError::WouldBlock) => Err(BagError::new(
            path,
            "is being recorded (a recorder holds it open for writing); reindex it once the \
             recording has ended",
        )),
        Err(std::fs::TryLockError::Error(e)) => Err(BagError::caused(path, e)),
    }
}

/// The MCAP file [`reindex`] rewrites: the one `metadata.yaml` names, or else the
/// directory's only `.mcap` file.
fn reindex_file(dir: &Path) -> std::result::Result<String, String> {
    match BagInfo::read(dir) {
        Ok(info) if info.files().len() == 1 => Ok(info.files()[0].clone()),
        Ok(_) => Err("reindex handles bags of one MCAP file".into()),
        Err(_) => {
            let mut found: Vec<String> = std::fs::read_dir(dir)
                .map_err(|e| e.to_string())?
                .filter_map(|e| e.ok()?.file_name().into_string().ok())
                .filter(|n| n.ends_with(".mcap"))
                .collect();
            match found.len() {
                1 => Ok(found.remove(0)),
                0 => Err("no metadata.yaml and no .mcap file".into()),
                _ => Err("no metadata.yaml and several .mcap files".into()),
            }
        }
    }
}

/// Copies one message read back into `w`, adding its channel's topic (type, hash, QoS as
/// recorded) the first time the channel is seen.
fn copy_message(w: &mut BagWriter, ids: &mut BTreeMap<u16, TopicId>, m: &mcap::Message<'_>) -> Result<()> {
    let id = match ids.get(&m.channel.id) {
        Some(&id) => id,
        None => {
            let meta = &m.channel.metadata;
            let ty = m.channel.schema.as_ref().map_or_else(
                || TopicType {
                    name: String::new(),
                    schema_encoding: String::new(),
                    schema: Vec::new(),
                    hash: String::new(),
                },
                |s| TopicType {
                    name: s.name.clone(),
                    schema_encoding: s.encoding.clone(),
                    schema: s.data.to_vec(),
                    hash: meta.get("topic_type_hash").cloned().unwrap_or_default(),
                },
            );
            let qos = meta
                .get("offered_qos_profiles")
                .and_then(|q| yaml_guard::from_str(q).ok())
                .unwrap_or(serde_yaml::Value::Sequence(Vec::new()));
            let id = w.add_topic_with(&m.channel.topic, &ty, &qos)?;
            ids.insert(m.channel.id, id);
            id
        }
    };
    w.write_cdr(id, m.log_time, m.publish_time, &m.data)
}

/// Copies the damaged `file` and `metadata.yaml` to `NAME.bak` beside the repair; refuses to
/// overwrite an earlier repair's backup.
fn keep_backups(dir: &Path, file: &str) -> std::result::Result<(), String> {
    for name in [file.to_string(), "metadata.yaml".to_string()] {
        let (from, to) = (dir.join(&name), dir.join(format!("{name}.bak")));
        if to.exists() {
            return Err(format!(
                "{} exists (an earlier repair's backup): move it away first",
                to.display()
            ));
        }
        if from.exists()
            && let Err(e) = std::fs::copy(&from, &to)
        {
            // No partial backup left behind (a full disk, say): neither this one nor the first.
            let _ = std::fs::remove_file(&to);
            let _ = std::fs::remove_file(dir.join(format!("{file}.bak")));
            return Err(format!("cannot keep {}: {e}", to.display()));
        }
    }
    Ok(())
}
