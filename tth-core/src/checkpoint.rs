//! Saved state, in two kinds:
//!
//! - a **network** alone ([`Tth::to_bytes`], [`Tth::save`]): everything of the network
//!   (weights, units, growth statistics, activations and input history, configuration), so a
//!   loaded network continues exactly; what an RL user or a Python program saves;
//! - a **training run** ([`Checkpoint`]): the network, the supervised trainer's configuration
//!   and counters, and the run's random streams, so a run stopped at any point continues as if
//!   it never stopped (`tth fit --save`).
//!
//! Both are framed by [`crate::envelope`] under their own magic number (`TTH-NETW`,
//! `TTH-CKPT`): the format version, the length and a checksum are checked before anything is
//! decoded, and the decoded network's tables are checked against each other before it is
//! returned, so a damaged file is refused with a message rather than misread. Files are written
//! with [`crate::io::write_atomic`]: a crash mid-write keeps the previous file.
//!
//! ```
//! use tth_core::prelude::*;
//!
//! let mut net = TthConfig::default().build()?;
//! net.step(&[1.0, 0.0, 0.0, 0.0])?;
//! net.learn_targets(&[1.0, 0.0, 0.0, 0.0])?;
//! let bytes = net.to_bytes()?;
//! assert_eq!(Tth::from_bytes(&bytes)?, net);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::envelope::EnvelopeError;
use crate::io::FileError;
use crate::network::Tth;
use crate::rng::Rng;
use crate::snapshot::{NetworkImage, TrainStateImage};
use crate::trainer::{TrainState, TrainerConfig};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Why saved state could not be written or was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CheckpointError {
    /// The frame refused the bytes: another kind of file, another format version, truncated,
    /// damaged (checksum), or a payload that does not decode.
    #[error(transparent)]
    Frame(#[from] EnvelopeError),
    /// The bytes decoded, but the network in them is not self-consistent (a damaged or
    /// hand-made file).
    #[error("damaged: {0}")]
    Invalid(String),
    /// The file could not be read or written.
    #[error(transparent)]
    File(#[from] FileError),
}

/// A named random stream of a run (one per component that draws), saved mid-stream.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RngStream {
    /// The component that draws from it.
    pub name: String,
    /// The generator, at its current position.
    pub rng: Rng,
}

/// Everything needed to continue a training run exactly: the network (weights, units, growth
/// statistics, activations and input history, and its configuration), the trainer's
/// configuration and counters, and the random streams. A network without a training run is
/// saved alone with [`Tth::to_bytes`] or [`Tth::save`].
#[derive(Debug, Clone, PartialEq)]
pub struct Checkpoint {
    /// The network.
    pub network: Tth,
    /// How it was being trained.
    pub trainer: TrainerConfig,
    /// How far training has gone.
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
const RUN_MAGIC: [u8; 8] = *b"TTH-CKPT";
/// The magic number of a network saved alone.
const NETWORK_MAGIC: [u8; 8] = *b"TTH-NETW";

fn network_of(image: NetworkImage) -> Result<Tth, CheckpointError> {
    image.into_network().map_err(CheckpointError::Invalid)
}

impl Checkpoint {
    /// The format version this build writes; it reads this version only.
    pub const FORMAT_VERSION: u32 = crate::envelope::FORMAT_VERSION;

    /// The checkpoint as bytes: header, payload, checksum.
    pub fn encode(&self) -> Result<Vec<u8>, CheckpointError> {
        Ok(crate::envelope::seal(
            &RUN_MAGIC,
            &Payload {
                network: (&self.network).into(),
                trainer: self.trainer.clone(),
                train_state: (&self.train_state).into(),
                rngs: self.rngs.clone(),
            },
        )?)
    }

    /// Reads a checkpoint, refusing anything that is not exactly one this build wrote.
    pub fn decode(bytes: &[u8]) -> Result<Checkpoint, CheckpointError> {
        let payload: Payload = crate::envelope::open(&RUN_MAGIC, bytes)?;
        Ok(Checkpoint {
            network: network_of(payload.network)?,
            trainer: payload.trainer,
            train_state: payload.train_state.into(),
            rngs: payload.rngs,
        })
    }

    /// Writes the checkpoint to `path` atomically.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), CheckpointError> {
        Ok(crate::io::write_atomic(path, &self.encode()?)?)
    }

    /// Reads the checkpoint in `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<Checkpoint, CheckpointError> {
        Checkpoint::decode(&crate::io::read(path)?)
    }
}

impl Tth {
    /// The network alone as bytes (header, payload, checksum): every bit of its state, so
    /// [`from_bytes`](Tth::from_bytes) gives a network equal to this one that continues
    /// exactly as it would have.
    pub fn to_bytes(&self) -> Result<Vec<u8>, CheckpointError> {
        Ok(crate::envelope::seal(
            &NETWORK_MAGIC,
            &NetworkImage::from(self),
        )?)
    }

    /// Reads a network saved with [`to_bytes`](Tth::to_bytes), refusing anything else (a
    /// training-run checkpoint is [`Checkpoint::decode`]'s).
    pub fn from_bytes(bytes: &[u8]) -> Result<Tth, CheckpointError> {
        network_of(crate::envelope::open(&NETWORK_MAGIC, bytes)?)
    }

    /// Writes the network alone to `path` atomically.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), CheckpointError> {
        Ok(crate::io::write_atomic(path, &self.to_bytes()?)?)
    }

    /// Reads a network saved with [`save`](Tth::save).
    pub fn load(path: impl AsRef<Path>) -> Result<Tth, CheckpointError> {
        Tth::from_bytes(&crate::io::read(path)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::TthConfig;
    use crate::envelope::fnv1a64;

    #[test]
    fn fnv1a64_known_values() {
        // Reference values of the FNV-1a 64-bit hash (Fowler, Noll, Vo).
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn a_network_and_a_run_are_different_kinds() {
        let net = TthConfig::default().build().unwrap();
        let run = Checkpoint {
            network: net.clone(),
            trainer: TrainerConfig::default(),
            train_state: TrainState::default(),
            rngs: Vec::new(),
        };
        let run_bytes = run.encode().unwrap();
        let net_bytes = net.to_bytes().unwrap();
        assert!(matches!(
            Tth::from_bytes(&run_bytes),
            Err(CheckpointError::Frame(EnvelopeError::WrongKind { .. }))
        ));
        assert!(matches!(
            Checkpoint::decode(&net_bytes),
            Err(CheckpointError::Frame(EnvelopeError::WrongKind { .. }))
        ));
        assert_eq!(Tth::from_bytes(&net_bytes).unwrap(), net);
        assert_eq!(Checkpoint::decode(&run_bytes).unwrap(), run);
    }
}
