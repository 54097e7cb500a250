//! Reading all that can still be read of a damaged MCAP file.
//!
//! The file is walked record by record (opcode, length, body). A record that does not parse, an
//! opcode MCAP does not define, a length past the end, or a chunk whose decompressed records
//! fail their CRC or do not parse, is damage: the walk then moves on byte by byte until a whole
//! chunk parses and passes its CRC again, and goes on from there. So damage in the middle of a
//! file costs the chunks it touches, not everything after it. Messages are resolved against
//! every channel and schema record found anywhere (data section, chunks, summary), so a chunk
//! lost with a channel's first definition still leaves that channel's later messages readable
//! when the summary repeats it. Messages outside chunks that follow damage are not looked for
//! (the recorders here write every message into a chunk).

use mcap::records::{MessageHeader, Record, op};
use mcap::{Channel, MAGIC, Message, Schema};
use std::borrow::Cow;
use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::Arc;

/// What a walk of a file found.
#[derive(Debug, Default)]
pub(crate) struct Salvage {
    /// Every message that decodes, in file order, with its channel.
    pub messages: Vec<Message<'static>>,
    /// Byte ranges that were skipped as damaged.
    pub damaged: Vec<Range<usize>>,
    /// Messages whose channel no record defines (they cannot be placed on a topic).
    pub orphans: usize,
    /// Whether the file starts with MCAP's magic.
    pub magic: bool,
}

/// A chunk's records, decompressed and checked; `None` when any of that fails.
fn chunk_records(header: &mcap::records::ChunkHeader, data: &[u8]) -> Option<Vec<Record<'static>>> {
    // A chunk larger than 256 MiB uncompressed is damage, not a chunk (the recorders here write
    // 256 KiB, rosbag2's default is 768 KiB).
    if header.uncompressed_size > 256 << 20 {
        return None;
    }
    let raw: Cow<'_, [u8]> = match header.compression.as_str() {
        "" => Cow::Borrowed(data),
        "zstd" => Cow::Owned(zstd::bulk::decompress(data, header.uncompressed_size as usize).ok()?),
        _ => return None,
    };
    if raw.len() as u64 != header.uncompressed_size
        || (header.uncompressed_crc != 0 && crc32fast::hash(&raw) != header.uncompressed_crc)
    {
        return None;
    }
    if !holds_only_data(&raw) {
        return None;
    }
    mcap::read::LinearReader::sans_magic(&raw)
        .map(|r| r.map(Record::into_owned))
        .collect::<Result<Vec<_>, _>>()
        .ok()
}

/// Whether `raw`, a chunk's records, frames into whole schema, channel and message records,
/// the only kinds MCAP allows in a chunk. (The mcap crate parses any kind there, and one of
/// them, a short attachment, panics it.)
fn holds_only_data(raw: &[u8]) -> bool {
    let mut p = 0usize;
    while p < raw.len() {
        let Some(head) = raw.get(p..p.saturating_add(9)) else {
            return false;
        };
        let len = u64::from_le_bytes(head[1..9].try_into().expect("8 bytes"));
        let next = usize::try_from(len).ok().and_then(|l| (p + 9).checked_add(l));
        match next {
            Some(n) if n <= raw.len() && matches!(head[0], op::SCHEMA | op::CHANNEL | op::MESSAGE) => p = n,
            _ => return false,
        }
    }
    true
}

/// Whether the attachment record `body` holds its header, its data length and its CRC: the
/// mcap crate (0.26) slices it without checking and panics on a shorter one.
fn attachment_fits(body: &[u8]) -> bool {
    let u32_at = |p: usize| {
        body.get(p..p.checked_add(4)?)
            .map(|b| u32::from_le_bytes(b.try_into().expect("4 bytes")) as usize)
    };
    // log_time, create_time (16 bytes), name, media_type (each a u32 length and bytes), then
    // the data's u64 length; 4 bytes of CRC at the end.
    let header = u32_at(16)
        .and_then(|name| 20usize.checked_add(name))
        .and_then(|p| p.checked_add(4)?.checked_add(u32_at(p)?))
        .and_then(|p| p.checked_add(8 + 4));
    header.is_some_and(|h| body.len() >= h)
}

/// The record at `p` (a chunk unpacked into its records) and the offset after it, or `None`
/// when there is no whole, valid record there. While `resyncing`, only a chunk counts: its
/// CRC makes a false start in damaged bytes all but impossible.
fn record_at(buf: &[u8], p: usize, resyncing: bool) -> Option<(Vec<Record<'static>>, usize)> {
    let head = buf.get(p..p.checked_add(9)?)?;
    let opcode = head[0];
    let len = usize::try_from(u64::from_le_bytes(head[1..9].try_into().ok()?)).ok()?;
    let body = buf.get(p + 9..(p + 9).checked_add(len)?)?;
    if !(op::HEADER..=op::DATA_END).contains(&opcode)
        || (resyncing && opcode != op::CHUNK)
        || (opcode == op::ATTACHMENT && !attachment_fits(body))
    {
        return None;
    }
    let records = match mcap::parse_record(opcode, body).ok()? {
        Record::Chunk { header, data } => chunk_records(&header, &data)?,
        other => vec![other.into_owned()],
    };
    Some((records, p + 9 + len))
}

/// Walks `bytes`, an MCAP file, and returns every message that can still be decoded.
pub(crate) fn salvage(bytes: &[u8]) -> Salvage {
    let start = if bytes.starts_with(MAGIC) { MAGIC.len() } else { 0 };
    let end = if bytes.len() >= start + MAGIC.len() && bytes.ends_with(MAGIC) {
        bytes.len() - MAGIC.len()
    } else {
        bytes.len()
    };
    let buf = &bytes[..end];
    let mut out = Salvage {
        magic: start > 0,
        ..Salvage::default()
    };
    let mut schemas: BTreeMap<u16, (String, String, Vec<u8>)> = BTreeMap::new();
    let mut channels: BTreeMap<u16, mcap::records::Channel> = BTreeMap::new();
    let mut raw: Vec<(MessageHeader, Vec<u8>)> = Vec::new();
    let mut bad_since: Option<usize> = None;
    let mut p = start;
    while p < buf.len() {
        let Some((records, next)) = record_at(buf, p, bad_since.is_some()) else {
            bad_since.get_or_insert(p);
            p += 1;
            continue;
        };
        if let Some(s) = bad_since.take() {
            out.damaged.push(s..p);
        }
        for r in records {
            match r {
                Record::Schema { header, data } => {
                    schemas.insert(header.id, (header.name, header.encoding, data.into_owned()));
                }
                Record::Channel(c) => {
                    channels.insert(c.id, c);
                }
                Record::Message { header, data } => raw.push((header, data.into_owned())),
                _ => {}
            }
        }
        p = next;
    }
    if let Some(s) = bad_since {
        out.damaged.push(s..buf.len());
    }
    let schema = |id: u16| {
        schemas.get(&id).map(|(name, encoding, data)| {
            Arc::new(Schema {
                id,
                name: name.clone(),
                encoding: encoding.clone(),
                data: Cow::Owned(data.clone()),
            })
        })
    };
    let resolved: BTreeMap<u16, Arc<Channel<'static>>> = channels
        .into_iter()
        .map(|(id, c)| {
            let channel = Channel {
                id,
                topic: c.topic,
                schema: schema(c.schema_id),
                message_encoding: c.message_encoding,
                metadata: c.metadata,
            };
            (id, Arc::new(channel))
        })
        .collect();
    for (h, data) in raw {
        match resolved.get(&h.channel_id) {
            Some(channel) => out.messages.push(Message {
                channel: channel.clone(),
                sequence: h.sequence,
                log_time: h.log_time,
                publish_time: h.publish_time,
                data: Cow::Owned(data),
            }),
            None => out.orphans += 1,
        }
    }
    out
}
