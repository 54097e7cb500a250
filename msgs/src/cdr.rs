//! CDR (XCDR1, little endian) with the 4-byte encapsulation header, as DDS sends ROS 2
//! messages and rosbag2 stores them.

use byteorder::LittleEndian;
use serde::{Serialize, de::DeserializeOwned};

/// The encapsulation header of little-endian plain CDR: `00 01 00 00`.
pub const ENCAPSULATION: [u8; 4] = [0, 1, 0, 0];

/// A message that does not decode.
#[derive(Debug, thiserror::Error)]
pub enum CdrError {
    /// Shorter than the encapsulation header.
    #[error("{0} bytes: too short for a CDR message")]
    TooShort(usize),
    /// An encapsulation other than little-endian plain CDR.
    #[error("encapsulation {0:02x?} is not little-endian plain CDR (00 01)")]
    Encapsulation([u8; 2]),
    /// The body does not match the type.
    #[error("CDR body does not decode: {0}")]
    Body(String),
    /// Bytes left over beyond alignment padding.
    #[error("{0} bytes left over after the message")]
    Trailing(usize),
}

/// The message as DDS and rosbag2 carry it: header + CDR body.
pub fn encode<T: Serialize>(msg: &T) -> Vec<u8> {
    let mut out = ENCAPSULATION.to_vec();
    out.extend(cdr_encoding::to_vec::<T, LittleEndian>(msg).expect("message types always serialise"));
    out
}

/// Decodes header + CDR body. Up to 3 bytes of trailing padding are allowed (DDS pads
/// payloads to 4 bytes).
pub fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, CdrError> {
    if bytes.len() < 4 {
        return Err(CdrError::TooShort(bytes.len()));
    }
    if bytes[0..2] != ENCAPSULATION[0..2] {
        return Err(CdrError::Encapsulation([bytes[0], bytes[1]]));
    }
    let (msg, used) = cdr_encoding::from_bytes::<T, LittleEndian>(&bytes[4..])
        .map_err(|e| CdrError::Body(e.to_string()))?;
    let left = bytes.len() - 4 - used;
    if left > 3 {
        return Err(CdrError::Trailing(left));
    }
    Ok(msg)
}
