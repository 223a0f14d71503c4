//! Checkpoints: the whole state of a training run as bytes, so that a run stopped at any point
//! continues as if it never stopped.
//!
//! Layout (integers little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic number `TTH-CKPT` |
//! | 4 | format version ([`Checkpoint::FORMAT_VERSION`]) |
//! | 8 | payload length `n` |
//! | n | payload: the state, encoded by the codec module (bincode 2 today) |
//! | 8 | FNV-1a 64 checksum of everything before it |
//!
//! Reading checks the magic number, then the version (so a file from a newer program is named
//! as such rather than as damage), the length, the checksum, and finally that the decoded
//! network is self-consistent. Files are the caller's business: write the bytes to a temporary
//! file and rename it over the old checkpoint, so a crash mid-write keeps the previous one.

use crate::codec;
use crate::network::Tth;
use crate::snapshot::{NetworkImage, TrainStateImage};
use crate::trainer::{TrainState, TrainerConfig};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Why bytes were refused as a checkpoint.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CheckpointError {
    #[error("not a tth checkpoint (it does not start with the magic number `TTH-CKPT`)")]
    NotACheckpoint,
    #[error(
        "checkpoint format version {found} is newer than this program reads (version {supported}): use a newer tth"
    )]
    FutureVersion { found: u32, supported: u32 },
    #[error("checkpoint format version {found} is not supported (this program reads {supported})")]
    UnsupportedVersion { found: u32, supported: u32 },
    #[error("checkpoint is truncated: {got} bytes, the header promises {expected}")]
    Truncated { expected: u64, got: u64 },
    #[error("checkpoint has {extra} unexpected bytes after its end")]
    TrailingBytes { extra: u64 },
    #[error(
        "checkpoint is damaged: checksum {computed:016x} does not match the stored {stored:016x}"
    )]
    Checksum { stored: u64, computed: u64 },
    #[error("checkpoint is damaged: {0}")]
    Payload(String),
    #[error("cannot encode the checkpoint: {0}")]
    Encode(String),
}

/// A named random stream of a run (one per component that draws), saved mid-stream.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RngStream {
    pub name: String,
    pub rng: ChaCha8Rng,
}

/// Everything needed to continue a training run exactly: the network (weights, units, growth
/// statistics, activations and input history, and its configuration), the trainer's
/// configuration and counters, and the random streams.
#[derive(Debug, Clone, PartialEq)]
pub struct Checkpoint {
    pub network: Tth,
    pub trainer: TrainerConfig,
    pub train_state: TrainState,
    /// The run's random streams; empty for a run that draws nothing (supervised training is
    /// deterministic), filled by reinforcement runs.
    pub rngs: Vec<RngStream>,
}

#[derive(Serialize, Deserialize)]
struct Payload {
    network: NetworkImage,
    trainer: TrainerConfig,
    train_state: TrainStateImage,
    rngs: Vec<RngStream>,
}

const MAGIC: &[u8; 8] = b"TTH-CKPT";
const HEADER: usize = 8 + 4 + 8;
const TRAILER: usize = 8;

/// FNV-1a, 64 bits: enough to catch accidental damage (it is no defence against forgery).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        hash ^= u64::from(b);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

fn u32_at(bytes: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(bytes[at..at + 4].try_into().expect("4 bytes"))
}

fn u64_at(bytes: &[u8], at: usize) -> u64 {
    u64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"))
}

impl Checkpoint {
    /// The format version this build writes; it reads this version only.
    pub const FORMAT_VERSION: u32 = codec::FORMAT_VERSION;

    /// The checkpoint as bytes: header, payload, checksum.
    pub fn encode(&self) -> Result<Vec<u8>, CheckpointError> {
        let payload = codec::encode(&Payload {
            network: (&self.network).into(),
            trainer: self.trainer.clone(),
            train_state: (&self.train_state).into(),
            rngs: self.rngs.clone(),
        })
        .map_err(CheckpointError::Encode)?;
        let mut bytes = Vec::with_capacity(HEADER + payload.len() + TRAILER);
        bytes.extend_from_slice(MAGIC);
        bytes.extend_from_slice(&Self::FORMAT_VERSION.to_le_bytes());
        bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&payload);
        let sum = fnv1a64(&bytes);
        bytes.extend_from_slice(&sum.to_le_bytes());
        Ok(bytes)
    }

    /// Reads a checkpoint, refusing anything that is not exactly one this build wrote.
    pub fn decode(bytes: &[u8]) -> Result<Checkpoint, CheckpointError> {
        if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
            return Err(CheckpointError::NotACheckpoint);
        }
        let got = bytes.len() as u64;
        if bytes.len() < HEADER {
            return Err(CheckpointError::Truncated {
                expected: (HEADER + TRAILER) as u64,
                got,
            });
        }
        let found = u32_at(bytes, 8);
        let supported = Self::FORMAT_VERSION;
        if found > supported {
            return Err(CheckpointError::FutureVersion { found, supported });
        }
        if found != supported {
            return Err(CheckpointError::UnsupportedVersion { found, supported });
        }
        let expected = u64_at(bytes, 12)
            .checked_add((HEADER + TRAILER) as u64)
            .ok_or(CheckpointError::Truncated {
                expected: u64::MAX,
                got,
            })?;
        if got < expected {
            return Err(CheckpointError::Truncated { expected, got });
        }
        if got > expected {
            return Err(CheckpointError::TrailingBytes {
                extra: got - expected,
            });
        }
        let end = bytes.len() - TRAILER;
        let stored = u64_at(bytes, end);
        let computed = fnv1a64(&bytes[..end]);
        if stored != computed {
            return Err(CheckpointError::Checksum { stored, computed });
        }
        let payload: Payload =
            codec::decode(&bytes[HEADER..end]).map_err(CheckpointError::Payload)?;
        Ok(Checkpoint {
            network: payload
                .network
                .into_network()
                .map_err(CheckpointError::Payload)?,
            trainer: payload.trainer,
            train_state: payload.train_state.into(),
            rngs: payload.rngs,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_known_values() {
        // Reference values of the FNV-1a 64-bit hash (Fowler, Noll, Vo).
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }
}
