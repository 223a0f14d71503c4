//! The one error type of the reinforcement layer: the engine's and the environment's errors,
//! plus what can go wrong between them. A trial that fails returns a
//! [`TrialError`](crate::TrialError) (the error with the trial, the step and the record);
//! it converts into [`RlError::Trial`] so `?` keeps all of that.
//!
//! The dependency goes one way: a `TrialError` holds its cause, an `RlError`; an `RlError`
//! holds no `TrialError`, only the same facts in its `Trial` variant (so this module needs
//! nothing of [`crate::trial`], and the conversion lives there).

use crate::env::EnvError;
use crate::record::TrialRecord;
use tth_core::{TrainFailure, TthError};

/// Everything that can go wrong in `tth-rl`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RlError {
    /// The network refused a step or a learn (wrong widths, divergence, a cap).
    #[error(transparent)]
    Engine(#[from] TthError),
    /// Supervised training (imitation) failed; the failure holds where and the report so far.
    #[error(transparent)]
    Training(Box<TrainFailure>),
    /// The environment refused an action or failed.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// A trial failed: which trial, after how many steps, what went wrong, and its record
    /// up to there (its `end` is [`TrialEnd::Failed`](crate::TrialEnd::Failed)).
    #[error("trial {trial}, after {step} steps: {error}")]
    Trial {
        /// The trial's number.
        trial: usize,
        /// Decisions completed before the failure (0: at the reset or the first forward step).
        step: usize,
        /// What went wrong.
        error: Box<RlError>,
        /// The record of the trial up to the failure.
        record: Box<TrialRecord>,
    },
    /// The network and the environment do not fit together.
    #[error("the network has {network} {what}, the environment {env}")]
    Mismatch {
        /// `inputs` or `outputs`.
        what: &'static str,
        /// The network's count.
        network: usize,
        /// The environment's (observation components or actions).
        env: usize,
    },
    /// A demonstration that cannot be trained on.
    #[error("demonstration {demo}, event {event}: {reason}")]
    Demonstration {
        /// The demonstration, 0-based.
        demo: usize,
        /// The event within it, 0-based.
        event: usize,
        /// What is wrong.
        reason: String,
    },
    /// A parameter out of its valid range.
    #[error("invalid parameter `{field}`: {reason}")]
    InvalidConfig {
        /// The parameter.
        field: &'static str,
        /// What is wrong with its value.
        reason: String,
    },
    /// A phase that must converge before the next can start did not.
    #[error("{0}")]
    NotConverged(String),
    /// Utilities became non-finite: learning diverged (lower the learning rate).
    #[error(
        "utilities became non-finite ({network}, output {output} is {value}): learning diverged"
    )]
    NonFinite {
        /// The network (`Q-learning`, `LTM`, `STM`, `greedy`).
        network: &'static str,
        /// The first non-finite output.
        output: usize,
        /// Its value.
        value: f64,
    },
    /// A utility grew far beyond any return the rewards allow (the bound of
    /// [`UtilityBound`](crate::bound::UtilityBound)): learning diverged.
    #[error(
        "utilities diverged ({network}, output {output} is {value:e}, beyond the bound {bound:.3e}: \
         10^6 times the largest return the rewards allow): lower the learning rate"
    )]
    Diverged {
        /// The network (`Q-learning`, `LTM`, `STM`).
        network: &'static str,
        /// The first output beyond the bound.
        output: usize,
        /// Its value.
        value: f64,
        /// The bound.
        bound: f64,
    },
}

impl From<TrainFailure> for RlError {
    fn from(failure: TrainFailure) -> Self {
        RlError::Training(Box::new(failure))
    }
}

/// Results of this crate.
pub type Result<T, E = RlError> = std::result::Result<T, E>;

/// Fails on a non-finite utility of `network` instead of carrying it on.
pub(crate) fn check_utilities(outputs: &[f64], network: &'static str) -> Result<()> {
    match outputs.iter().position(|o| !o.is_finite()) {
        Some(output) => Err(RlError::NonFinite {
            network,
            output,
            value: outputs[output],
        }),
        None => Ok(()),
    }
}
