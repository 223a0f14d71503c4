//! Ring's benchmark sequences: the Reber grammar, the embedded Reber grammar and Mozer's
//! variable-gap tasks, each with the protocol of the paper that published it, and an Elman
//! network as the recurrent baseline.
//!
//! - [`labelled`]: symbols, sets of legal successors, labelled sequences, Ring's criterion.
//! - [`reber`]: the Reber grammar and the embedded Reber grammar.
//! - [`gap`]: the variable-gap tasks, fixed and with random intervening symbols.
//! - [`learner`]: the predictor interface the protocols drive, and the TTH behind it.
//! - [`stream`]: Ring's continuous-stream protocol (the Reber grammar).
//! - [`reading`]: the readings of Ring's Reber experiment where his text is open.
//! - [`setup`]: a TTH and how it learns, per benchmark and per reading.
//! - [`epochs`]: the epoch protocol (the gap tasks, the embedded Reber grammar).
//! - [`elman`]: the Elman network trained by back-propagation through time.
//! - [`benchmark`]: the published experiments, run per seed.
//! - [`report`]: summaries over runs, and the published figures beside them.
//! - [`error`]: what can go wrong.

pub mod benchmark;
pub mod elman;
pub mod epochs;
pub mod error;
pub mod gap;
pub mod labelled;
pub mod learner;
pub mod reading;
pub mod reber;
pub mod report;
pub mod setup;
pub mod stream;

pub use error::SequenceError;
pub use labelled::{Criterion, LabelledSequence, SymbolSet, predicts_exactly};
pub use learner::{SequenceLearner, Targets, TthLearner};
