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

/// Why bytes were refused as a checkpoint: the frame's errors (see [`crate::envelope`]).
pub use crate::envelope::EnvelopeError as CheckpointError;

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

/// The magic number of a training-run checkpoint.
const MAGIC: [u8; 8] = *b"TTH-CKPT";

impl Checkpoint {
    /// The format version this build writes; it reads this version only.
    pub const FORMAT_VERSION: u32 = codec::FORMAT_VERSION;

    /// The checkpoint as bytes: header, payload, checksum.
    pub fn encode(&self) -> Result<Vec<u8>, CheckpointError> {
        crate::envelope::seal(
            &MAGIC,
            &Payload {
                network: (&self.network).into(),
                trainer: self.trainer.clone(),
                train_state: (&self.train_state).into(),
                rngs: self.rngs.clone(),
            },
        )
    }

    /// Reads a checkpoint, refusing anything that is not exactly one this build wrote.
    pub fn decode(bytes: &[u8]) -> Result<Checkpoint, CheckpointError> {
        let payload: Payload = crate::envelope::open(&MAGIC, bytes)?;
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
    use crate::envelope::fnv1a64;

    #[test]
    fn fnv1a64_known_values() {
        // Reference values of the FNV-1a 64-bit hash (Fowler, Noll, Vo).
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }
}
