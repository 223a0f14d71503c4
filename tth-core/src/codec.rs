//! The one place that knows how a checkpoint's payload is encoded: bincode 2 with serde.
//!
//! bincode is flagged unmaintained (RUSTSEC-2025-0141). Switching to another compact serde
//! format (postcard, say) changes this file only: the two functions and `FORMAT_VERSION`, so
//! that old checkpoints are refused with a clear message rather than misread.

use serde::Serialize;
use serde::de::DeserializeOwned;

/// The payload format this build writes and reads. Raise it whenever the encoding or the
/// checkpoint's shape changes. Version 2: trial records say how a trial ended and how many
/// steps it took (the `tth paper` checkpoints carry them). Version 3: a network's
/// configuration has its step size (fixed or normalised), and the network its step scales.
/// Version 4: a Q-learner carries its utility bound, and the continual learner its search
/// memory, kept successes and bounded replays (`tth paper` checkpoints). Version 5: trial
/// records say in the task's words how a trial ended, a paper run names its environment,
/// replay reports carry their sizes and the loops erased, and the continual learner's
/// configuration whether it erases loops. Version 7: a network's configuration has its clock
/// (every step, or on input changes) and the network which recent steps moved it, and the
/// continual learner's search memory keeps the places where an action ended a trial (and the
/// start its trials are reset to); 6 was never released. Version 8: the continual learner's
/// configuration has `successes_aside`, and the learner the contradicted successes it set
/// aside and which of them it has tried. Version 9: the imitation's and the continual
/// learner's configurations have `retry_statistics` (`tth paper` checkpoints). Version 10:
/// the continual learner's configuration has `keep_followed` and `cut_detours`, and its replay
/// reports may end `followed` and report the decisions cut as detours and the episodes run to
/// find the cuts. Version 11: bootstrapping's configuration has `retry_statistics`, and its
/// outcome counts the second budgets run with them (`tth paper` checkpoints).
pub(crate) const FORMAT_VERSION: u32 = 11;

fn config() -> bincode::config::Configuration {
    bincode::config::standard()
}

/// Encodes `value`; fails only for types the format cannot represent (a programming error).
pub(crate) fn encode<T: Serialize>(value: &T) -> Result<Vec<u8>, String> {
    bincode::serde::encode_to_vec(value, config()).map_err(|e| e.to_string())
}

/// Decodes a value that must fill `bytes` exactly.
///
/// The decoder allocates a string or byte field at the length it declares before reading it,
/// so a few damaged bytes could ask for gigabytes. A limit on the bytes decoded (bincode counts
/// every value at its size in memory) stops that: 16 times the payload, at least 1 MiB, in
/// steps, which a real payload (at most 8 bytes in memory per byte encoded) never reaches.
pub(crate) fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, String> {
    let (value, used) = match bytes.len() {
        n if n <= 1 << 16 => limited::<T, { 1 << 20 }>(bytes),
        n if n <= 1 << 20 => limited::<T, { 1 << 24 }>(bytes),
        n if n <= 1 << 24 => limited::<T, { 1 << 28 }>(bytes),
        n if n <= 1 << 28 => limited::<T, { 1 << 32 }>(bytes),
        _ => limited::<T, { 1 << 36 }>(bytes),
    }
    .map_err(readable)?;
    if used != bytes.len() {
        return Err(format!("{} bytes left over", bytes.len() - used));
    }
    Ok(value)
}

fn limited<T: DeserializeOwned, const LIMIT: usize>(
    bytes: &[u8],
) -> Result<(T, usize), bincode::error::DecodeError> {
    bincode::serde::decode_from_slice(bytes, config().with_limit::<LIMIT>())
}

/// A decoding error as a person reads it: the checks of the decoded types speak for
/// themselves; bincode's own errors are named by what they mean.
fn readable(e: bincode::error::DecodeError) -> String {
    use bincode::error::DecodeError as E;
    match e {
        E::OtherString(message) => message,
        E::UnexpectedEnd { additional } => {
            format!("the content ends early ({additional} more bytes wanted)")
        }
        E::UnexpectedVariant {
            type_name, found, ..
        } => format!("{found} names no variant of {type_name}"),
        E::Utf8 { .. } => "a name is not UTF-8".into(),
        E::LimitExceeded => "a length far beyond the content".into(),
        other => format!("{other:?}"),
    }
}
