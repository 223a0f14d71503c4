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
//! let mut net = TthConfig { inputs: 3, outputs: 1, ..TthConfig::default() }.build()?;
//! let trainer = SupervisedTrainer::new(TrainerConfig { max_epochs: 200, ..Default::default() });
//! let report = trainer.train(&mut net, &data, &mut TrainState::default(), |_| {})?;
//! assert!(report.converged);
//! assert!(report.high_level_units >= 1); // the context needed a unit
//! # Ok::<(), tth_core::TthError>(())
//! ```

pub mod batch;
pub mod checkpoint;
mod codec;
pub mod config;
pub mod data;
pub mod envelope;
pub mod error;
pub mod export;
pub mod growth;
mod history;
pub mod learn;
pub mod matrix;
pub mod network;
pub mod prune;
mod snapshot;
mod structure;
pub mod trainer;
pub mod unit;

pub use batch::BatchState;
pub use checkpoint::{Checkpoint, CheckpointError, RngStream};
pub use config::{InitialWeights, KernelChoice, Preset, TthConfig};
pub use data::{Dataset, Step};
pub use error::{Result, TthError};
pub use export::{InputRecord, LinkRecord, NetworkRecord, UnitRecord};
pub use growth::{
    GrowthConfig, GrowthEvent, GrowthPolicy, GrowthRule, StatisticsMode, UnitsPerStep,
};
pub use learn::LearnOutcome;
pub use matrix::Matrix;
pub use network::Tth;
pub use prune::{PruneCandidate, PrunePolicy, PruneReason, PruneReport, PruneRule, PrunedUnit};
pub use trainer::{
    CreatedUnit, EpochRecord, Evaluation, StreamMode, SupervisedTrainer, TrainReport, TrainState,
    TrainerConfig, UpdateMode, step_correct,
};
pub use unit::{InputId, Link, Node, NodeId, NodeKind};

/// The types most programs need.
pub mod prelude {
    pub use crate::{
        Dataset, GrowthPolicy, GrowthRule, InputId, Link, NodeId, Step, StreamMode,
        SupervisedTrainer, TrainState, TrainerConfig, Tth, TthConfig, TthError, UpdateMode,
    };
}

/// The README's code examples, compiled and run as doctests so that they stay true.
#[doc = include_str!("../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
