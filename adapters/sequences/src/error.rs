//! What can go wrong while running a sequence benchmark.

use tth_core::TthError;

/// A failure of a benchmark run: the engine refused something, or a learner diverged.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SequenceError {
    #[error(transparent)]
    Engine(#[from] TthError),
    /// A learner's weights or outputs became non-finite.
    #[error("{model} diverged after {presentations} presentations")]
    Diverged {
        model: &'static str,
        presentations: u64,
    },
    /// A parameter of a protocol or a model is unusable.
    #[error("invalid parameter `{name}`: {reason}")]
    InvalidParameter { name: &'static str, reason: String },
}
