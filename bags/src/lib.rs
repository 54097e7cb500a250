//! rosbag2 bags in MCAP: a directory with `metadata.yaml` and one `.mcap` file, as ROS 2
//! (Iron and later) writes them, so `ros2 bag`, rosbags and Foxglove read them.
//!
//! The MCAP file has profile `ros2`; one `ros2msg` schema per type (the `.msg` text and its
//! dependencies), one `cdr` channel per topic with `offered_qos_profiles` and
//! `topic_type_hash` metadata; messages are CDR with the encapsulation header; zstd chunks with
//! message and chunk indexes and the statistics record. `metadata.yaml` is version 9 (Jazzy).

use msgs::{MsgType, RosMessage};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

/// A bag problem, naming the file.
#[derive(Debug, thiserror::Error)]
#[error("bag {path}: {problem}")]
pub struct BagError {
    /// The bag directory or file.
    pub path: String,
    /// What went wrong.
    pub problem: String,
}

/// Shorthand.
pub type Result<T> = std::result::Result<T, BagError>;

/// The QoS every multibrain topic offers (reliable, volatile, keep last 10), as rosbag2 9
/// writes it.
pub fn qos_profiles() -> serde_yaml::Value {
    let inf =
        serde_yaml::to_value(BTreeMap::from([("sec", 9223372036u64), ("nsec", 854775807)])).expect("plain");
    let mut m = serde_yaml::Mapping::new();
    for (k, v) in [
        ("history", serde_yaml::Value::from("keep_last")),
        ("depth", 10.into()),
        ("reliability", "reliable".into()),
        ("durability", "volatile".into()),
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
        let bad = |problem: String| BagError {
            path: path.display().to_string(),
            problem,
        };
        let text = std::fs::read_to_string(&path).map_err(|e| bad(e.to_string()))?;
        let f: MetadataFile = serde_yaml::from_str(&text).map_err(|e| bad(e.to_string()))?;
        Ok(f.rosbag2_bagfile_information)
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

/// Writes one bag directory.
pub struct BagWriter {
    dir: PathBuf,
    file: String,
    mcap: mcap::Writer<BufWriter<File>>,
    schemas: BTreeMap<&'static str, u16>,
    topics: Vec<Topic>,
    times: Option<(u64, u64)>,
    sequence: u32,
}

impl BagWriter {
    /// Creates the bag directory `dir` (it must not exist yet) with zstd chunks.
    pub fn create(dir: &Path) -> Result<Self> {
        let bad = |problem: String| BagError {
            path: dir.display().to_string(),
            problem,
        };
        if dir.exists() {
            return Err(bad("already exists; choose a new directory for the bag".into()));
        }
        std::fs::create_dir_all(dir).map_err(|e| bad(e.to_string()))?;
        let name = dir
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("bag")
            .to_string();
        let file = format!("{name}_0.mcap");
        let out = File::create(dir.join(&file)).map_err(|e| bad(e.to_string()))?;
        let mcap = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!("multibrain bags ", env!("CARGO_PKG_VERSION")))
            .compression(Some(mcap::Compression::Zstd))
            .chunk_size(Some(256 * 1024))
            .create(BufWriter::new(out))
            .map_err(|e| bad(e.to_string()))?;
        Ok(BagWriter {
            dir: dir.to_path_buf(),
            file,
            mcap,
            schemas: BTreeMap::new(),
            topics: Vec::new(),
            times: None,
            sequence: 0,
        })
    }

    fn bad(&self, e: impl std::fmt::Display) -> BagError {
        BagError {
            path: self.dir.display().to_string(),
            problem: e.to_string(),
        }
    }

    /// Adds topic `name` of type `ty`.
    pub fn add_topic(&mut self, name: &str, ty: &'static MsgType) -> Result<TopicId> {
        let schema = match self.schemas.get(ty.name) {
            Some(&s) => s,
            None => {
                let s = self
                    .mcap
                    .add_schema(ty.name, "ros2msg", ty.schema_text().as_bytes())
                    .map_err(|e| self.bad(e))?;
                self.schemas.insert(ty.name, s);
                s
            }
        };
        let qos = qos_profiles();
        let meta = TopicMetadata {
            name: name.to_string(),
            ty: ty.name.to_string(),
            serialization_format: "cdr".into(),
            offered_qos_profiles: qos.clone(),
            type_description_hash: ty.type_hash(),
        };
        let channel_meta = BTreeMap::from([
            (
                "offered_qos_profiles".to_string(),
                serde_yaml::to_string(&qos).expect("plain").trim_end().to_string(),
            ),
            ("topic_type_hash".to_string(), meta.type_description_hash.clone()),
        ]);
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
            .map_err(|e| BagError {
                path: self.dir.display().to_string(),
                problem: e.to_string(),
            })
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

    /// Finishes the MCAP file (summary, indexes, statistics) and writes `metadata.yaml`.
    pub fn finish(mut self) -> Result<BagInfo> {
        self.mcap.finish().map_err(|e| self.bad(e))?;
        let (start, end) = self.times.unwrap_or((0, 0));
        let count: u64 = self.topics.iter().map(|t| t.count).sum();
        let info = BagInfo {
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
        };
        let text = serde_yaml::to_string(&MetadataFile {
            rosbag2_bagfile_information: info.clone(),
        })
        .expect("metadata serialises");
        std::fs::write(self.dir.join("metadata.yaml"), text).map_err(|e| self.bad(e))?;
        Ok(info)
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
    for f in info.files() {
        let path = dir.join(f);
        let bad = |problem: String| BagError {
            path: path.display().to_string(),
            problem,
        };
        let bytes = match std::fs::read(&path) {
            Ok(b) => b,
            Err(e) => return Ok((out, Some(bad(e.to_string())))),
        };
        let stream = match mcap::MessageStream::new(&bytes) {
            Ok(s) => s,
            Err(e) => return Ok((out, Some(bad(e.to_string())))),
        };
        for m in stream {
            match m {
                Ok(m) => out.push(BagMessage {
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
                }),
                Err(e) => {
                    let e = bad(format!("after {} readable messages: {e}", out.len()));
                    return Ok((out, Some(e)));
                }
            }
        }
    }
    Ok((out, None))
}
