//! The one place that knows how a checkpoint's payload is encoded: bincode 2 with serde.
//!
//! bincode is flagged unmaintained (RUSTSEC-2025-0141). Switching to another compact serde
//! format (postcard, say) changes this file only: the two functions and `FORMAT_VERSION`, so
//! that old checkpoints are refused with a clear message rather than misread.

use serde::Serialize;
use serde::de::DeserializeOwned;

/// The payload format this build writes and reads. Raise it whenever the encoding or the
/// checkpoint's shape changes.
pub(crate) const FORMAT_VERSION: u32 = 2;

fn config() -> bincode::config::Configuration {
    bincode::config::standard()
}

/// Encodes `value`; fails only for types the format cannot represent (a programming error).
pub(crate) fn encode<T: Serialize>(value: &T) -> Result<Vec<u8>, String> {
    bincode::serde::encode_to_vec(value, config()).map_err(|e| e.to_string())
}

/// Decodes a value that must fill `bytes` exactly.
pub(crate) fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, String> {
    let (value, used) =
        bincode::serde::decode_from_slice(bytes, config()).map_err(|e| e.to_string())?;
    if used != bytes.len() {
        return Err(format!("{} bytes left over", bytes.len() - used));
    }
    Ok(value)
}
