//! The frame around every saved state: a magic number naming what the file holds, a format
//! version, the payload's length, the payload, and a checksum, so that damage, truncation, a
//! file from a newer program and a file of another kind are each refused with their own
//! message instead of being misread.
//!
//! Layout (integers little-endian): 8 bytes magic, 4 bytes format version, 8 bytes payload
//! length `n`, `n` bytes payload (encoded by the one codec module), 8 bytes FNV-1a 64 of all
//! that precedes.

use serde::Serialize;
use serde::de::DeserializeOwned;

/// The payload format this build writes and reads (the codec module's: raise it there whenever
/// the encoding, or the shape of anything saved, changes).
pub const FORMAT_VERSION: u32 = crate::codec::FORMAT_VERSION;

const HEADER: usize = 8 + 4 + 8;
const TRAILER: usize = 8;

/// Why bytes were refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EnvelopeError {
    /// The bytes do not start with the expected magic number: another kind of file.
    #[error(
        "not a tth checkpoint of this kind (it does not start with the magic number `{expected}`)"
    )]
    WrongKind {
        /// The magic number looked for.
        expected: String,
    },
    /// Written by a newer program.
    #[error(
        "format version {found} is newer than this program reads (version {supported}): use a newer tth"
    )]
    FutureVersion {
        /// The file's version.
        found: u32,
        /// The version this build reads.
        supported: u32,
    },
    /// Written by an older program, in a format this one no longer reads.
    #[error("format version {found} is not supported (this program reads {supported})")]
    UnsupportedVersion {
        /// The file's version.
        found: u32,
        /// The version this build reads.
        supported: u32,
    },
    /// Shorter than its header says.
    #[error("truncated: {got} bytes, the header promises {expected}")]
    Truncated {
        /// The length the header promises.
        expected: u64,
        /// The length found.
        got: u64,
    },
    /// Longer than its header says.
    #[error("{extra} unexpected bytes after the end")]
    TrailingBytes {
        /// Bytes beyond the promised end.
        extra: u64,
    },
    /// The checksum does not match: the bytes were changed.
    #[error("damaged: checksum {computed:016x} does not match the stored {stored:016x}")]
    Checksum {
        /// The checksum in the file.
        stored: u64,
        /// The checksum of the bytes read.
        computed: u64,
    },
    /// The checksum matches but the payload does not decode.
    #[error("damaged: {0}")]
    Payload(String),
    /// The value could not be encoded (a programming error).
    #[error("cannot encode: {0}")]
    Encode(String),
}

/// FNV-1a, 64 bits: enough to catch accidental damage (no defence against forgery).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        hash ^= u64::from(b);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

/// `value` framed under `magic`.
pub fn seal<T: Serialize>(magic: &[u8; 8], value: &T) -> Result<Vec<u8>, EnvelopeError> {
    let payload = crate::codec::encode(value).map_err(EnvelopeError::Encode)?;
    let mut bytes = Vec::with_capacity(HEADER + payload.len() + TRAILER);
    bytes.extend_from_slice(magic);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&payload);
    let sum = fnv1a64(&bytes);
    bytes.extend_from_slice(&sum.to_le_bytes());
    Ok(bytes)
}

/// The value framed in `bytes` under `magic`, refusing anything that is not exactly what
/// [`seal`] wrote.
pub fn open<T: DeserializeOwned>(magic: &[u8; 8], bytes: &[u8]) -> Result<T, EnvelopeError> {
    if bytes.len() < 8 || &bytes[..8] != magic {
        return Err(EnvelopeError::WrongKind {
            expected: String::from_utf8_lossy(magic).into_owned(),
        });
    }
    let got = bytes.len() as u64;
    if bytes.len() < HEADER {
        return Err(EnvelopeError::Truncated {
            expected: (HEADER + TRAILER) as u64,
            got,
        });
    }
    let found = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if found > FORMAT_VERSION {
        return Err(EnvelopeError::FutureVersion {
            found,
            supported: FORMAT_VERSION,
        });
    }
    if found != FORMAT_VERSION {
        return Err(EnvelopeError::UnsupportedVersion {
            found,
            supported: FORMAT_VERSION,
        });
    }
    let len = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes"));
    let expected = (HEADER as u64)
        .saturating_add(len)
        .saturating_add(TRAILER as u64);
    if got < expected {
        return Err(EnvelopeError::Truncated { expected, got });
    }
    if got > expected {
        return Err(EnvelopeError::TrailingBytes {
            extra: got - expected,
        });
    }
    let end = HEADER + len as usize;
    let stored = u64::from_le_bytes(bytes[end..end + 8].try_into().expect("8 bytes"));
    let computed = fnv1a64(&bytes[..end]);
    if stored != computed {
        return Err(EnvelopeError::Checksum { stored, computed });
    }
    crate::codec::decode(&bytes[HEADER..end]).map_err(EnvelopeError::Payload)
}

#[cfg(test)]
mod tests {
    use super::*;

    const MAGIC: [u8; 8] = *b"TEST-ENV";

    #[test]
    fn round_trip_and_every_refusal() {
        let value = (vec![1.5f64, -2.0], String::from("state"));
        let bytes = seal(&MAGIC, &value).unwrap();
        let back: (Vec<f64>, String) = open(&MAGIC, &bytes).unwrap();
        assert_eq!(back, value);

        let other = open::<(Vec<f64>, String)>(b"OTHERKND", &bytes).unwrap_err();
        assert!(matches!(other, EnvelopeError::WrongKind { .. }), "{other}");
        let mut flipped = bytes.clone();
        flipped[HEADER + 2] ^= 0x10;
        let e = open::<(Vec<f64>, String)>(&MAGIC, &flipped).unwrap_err();
        assert!(matches!(e, EnvelopeError::Checksum { .. }), "{e}");
        let e = open::<(Vec<f64>, String)>(&MAGIC, &bytes[..bytes.len() - 3]).unwrap_err();
        assert!(matches!(e, EnvelopeError::Truncated { .. }), "{e}");
        let mut future = bytes.clone();
        future[8..12].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
        let e = open::<(Vec<f64>, String)>(&MAGIC, &future).unwrap_err();
        assert!(matches!(e, EnvelopeError::FutureVersion { .. }), "{e}");
        let mut longer = bytes.clone();
        longer.push(0);
        let e = open::<(Vec<f64>, String)>(&MAGIC, &longer).unwrap_err();
        assert!(
            matches!(e, EnvelopeError::TrailingBytes { extra: 1 }),
            "{e}"
        );
        let e = open::<(Vec<f64>, String)>(&MAGIC, b"hello").unwrap_err();
        assert!(matches!(e, EnvelopeError::WrongKind { .. }), "{e}");
    }
}
