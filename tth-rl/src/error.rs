//! The one error type of the reinforcement layer: the engine's and the environment's errors,
//! plus what can go wrong between them.

use crate::env::EnvError;
use tth_core::TthError;

/// Everything that can go wrong in `tth-rl`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RlError {
    /// The network refused a step or a learn (wrong widths, divergence, a cap).
    #[error(transparent)]
    Engine(#[from] TthError),
    /// The environment refused an action or failed.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// The network and the environment do not fit together.
    #[error("the network has {network} {what}, the environment {env}")]
    Mismatch {
        what: &'static str,
        network: usize,
        env: usize,
    },
    /// A demonstration that cannot be trained on.
    #[error("demonstration {demo}, event {event}: {reason}")]
    Demonstration {
        demo: usize,
        event: usize,
        reason: String,
    },
    /// A parameter out of its valid range.
    #[error("invalid parameter `{field}`: {reason}")]
    InvalidConfig { field: &'static str, reason: String },
    /// A phase that must converge before the next can start did not.
    #[error("{0}")]
    NotConverged(String),
    /// Utilities became non-finite: learning diverged.
    #[error("utilities became non-finite ({0}): learning diverged")]
    NonFinite(String),
}

/// Results of this crate.
pub type Result<T> = std::result::Result<T, RlError>;
