//! Ring's temporal transition hierarchies (TTH): a constructive, high-order network for
//! sequences. Every non-input unit is a linear sum of the inputs; a *high-level unit* sits on
//! one weight and adds its previous activation to it, so the weight varies with the recent past.
//! Units are added when a weight is pulled both ways, and stack to any height.
//!
//! ```
//! use tth_core::prelude::*;
//!
//! // The paper's imitation network: 4 sensations in, 4 actions out (the default config).
//! let mut net = TthConfig::default().build()?;
//! let no_light = [1.0, 0.0, 0.0, 0.0];
//! let outputs = net.step(&no_light)?;
//! assert_eq!(outputs, &[0.0; 4]); // zero initial weights
//! net.learn_targets(&[1.0, 0.0, 0.0, 0.0])?; // move_forward
//! net.reset();
//! assert!(net.step(&no_light)?[0] > 0.0);
//! # Ok::<(), tth_core::TthError>(())
//! ```
//!
//! Training on sequences:
//!
//! ```
//! use tth_core::prelude::*;
//!
//! // A task with hidden state: after input A the answer to C is 0, after B it is 1.
//! let step = |i: [f64; 3], t: f64| Step { input: i.to_vec(), target: Some(vec![t]) };
//! let (a, b, c) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
//! let data = Dataset {
//!     inputs: 3,
//!     outputs: 1,
//!     sequences: vec![vec![step(a, 0.0), step(c, 0.0)], vec![step(b, 0.0), step(c, 1.0)]],
//! };
//! let mut net = TthConfig::new(3, 1).build()?; // the paper's parameters, 3 inputs, 1 output
//! let trainer = SupervisedTrainer::new(TrainerConfig { max_epochs: 200, ..Default::default() });
//! let report = trainer.train(&mut net, &data, &mut TrainState::default(), |_| {})?;
//! assert!(report.converged);
//! assert!(report.high_level_units >= 1); // the context needed a unit
//! let saved = net.to_bytes()?; // the network alone; `net.save(path)` writes a file
//! assert_eq!(Tth::from_bytes(&saved)?, net);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Where to look: [`TthConfig`] (parameters, input encoding, learning rates) and [`Preset`];
//! [`Tth`] (stepping, learning, structure, [`ForwardState`] for runs that leave the network
//! alone); [`SupervisedTrainer`]; [`checkpoint`] and [`io`] for saving; [`rng`] for the
//! seeded streams; [`unit`](mod@unit) for the unit numbering people read. Reinforcement learning on
//! top of this is the `tth-rl` crate.

#![warn(missing_docs)]

mod aligned;
pub mod batch;
mod batch_fused;
mod batch_kernels;
pub mod checkpoint;
pub mod clock;
mod codec;
pub mod config;
pub mod data;
pub mod envelope;
pub mod error;
pub mod export;
pub mod growth;
mod history;
pub mod input;
pub mod io;
pub mod learn;
pub mod matrix;
pub mod network;
pub mod output;
pub mod preset;
pub mod prune;
mod refresh;
pub mod rng;
mod snapshot;
mod structure;
pub mod trainer;
pub mod unit;
mod window;

/// The linear-algebra crate behind [`Matrix`] and the batched path ([`Tth::step_batch`]
/// takes and returns faer matrices), re-exported so that its users get the same version.
pub use faer;
/// The random-number traits (`RngExt::random`, `SeedableRng`) for drawing from an [`rng::Rng`].
pub use rand;
/// The ChaCha generators behind [`rng::Rng`].
pub use rand_chacha;

pub use batch::BatchState;
pub use checkpoint::{Checkpoint, CheckpointError, RngStream};
pub use clock::Clock;
pub use config::{InitialWeights, KernelChoice, StepSize, TthConfig};
pub use data::{Dataset, Step};
pub use envelope::EnvelopeError;
pub use error::{Result, TthError};
pub use export::{InputRecord, LinkRecord, NetworkRecord, UnitRecord};
pub use growth::{
    GrowthConfig, GrowthEvent, GrowthPolicy, GrowthRule, StatisticsMode, UnitsPerStep,
};
pub use io::{DirLock, FileAction, FileError, LockError};
pub use learn::LearnOutcome;
pub use matrix::Matrix;
pub use network::{ForwardState, Tth};
pub use output::OutputLayer;
pub use preset::Preset;
pub use prune::{PruneCandidate, PrunePolicy, PruneReason, PruneReport, PruneRule, PrunedUnit};
pub use rng::Rng;
pub use trainer::{
    CreatedUnit, EpochRecord, Evaluation, StreamMode, SupervisedTrainer, TrainFailure, TrainReport,
    TrainState, TrainerConfig, UpdateMode, step_correct,
};
pub use unit::{InputId, Link, Node, NodeId, NodeKind, NumberedLink};

/// The types most programs need: `use tth_core::prelude::*;`.
pub mod prelude {
    pub use crate::{
        Checkpoint, CheckpointError, Dataset, Evaluation, ForwardState, GrowthConfig, GrowthEvent,
        GrowthPolicy, GrowthRule, InitialWeights, InputId, LearnOutcome, Link, NodeId, OutputLayer,
        Preset, Rng, StatisticsMode, Step, StreamMode, SupervisedTrainer, TrainFailure,
        TrainReport, TrainState, TrainerConfig, Tth, TthConfig, TthError, UpdateMode, rng::stream,
    };
}
