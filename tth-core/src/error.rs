//! The one error type of the engine. Every failure a caller can cause or meet is a variant with
//! the facts needed to explain it; panics are kept for documented programmer errors only.

/// Everything that can go wrong in `tth-core`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TthError {
    /// A configuration value is out of its valid range.
    #[error("invalid configuration: `{field}` {reason}")]
    InvalidConfig { field: String, reason: String },
    /// A configuration file could not be parsed.
    #[error("configuration: {0}")]
    ConfigParse(String),
    /// A vector handed to the network has the wrong number of components.
    #[error("{what} has {got} values, expected {expected}")]
    Length {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    /// A value handed to the network is NaN or infinite.
    #[error("{what} holds a non-finite value ({value}) at index {index}")]
    NonFinite {
        what: &'static str,
        index: usize,
        value: f64,
    },
    /// Learning produced a NaN or infinite weight: the learning rate is too large for the task.
    #[error(
        "learning diverged at learn step {step}: a weight became non-finite (lower the learning rate)"
    )]
    Diverged { step: u64 },
    /// Outputs or errors grew beyond the bound a sane run stays within (or became non-finite):
    /// the run diverged. `at` says where (epoch, sequence and step, counted from 1).
    #[error("diverged at {at}: {what}")]
    Divergence { at: String, what: String },
    /// A delayed `learn` asked for a step older than the kept input history.
    #[error("a learn delay of {lag} steps exceeds the configured maximum of {max}")]
    LagTooLarge { lag: usize, max: usize },
    /// A unit handle that does not name a unit of this network.
    #[error("no unit {0} in this network")]
    UnknownUnit(String),
    /// The weight already carries a high-level unit (a weight has at most one).
    #[error("weight {0} already has a high-level unit")]
    WeightTaken(String),
    /// A structural change that would break a cap on units or height.
    #[error("cap reached: {0}")]
    CapReached(String),
    /// A batch state that does not fit the network (it grew, or the batch was built for another).
    #[error("batch state shape mismatch: {0}")]
    BatchShape(String),
    /// Training data whose declared shape is unusable: `field` is the data file's key.
    #[error("`{field}` {reason}")]
    DataShape { field: &'static str, reason: String },
    /// Training data that does not fit the network or holds unusable values.
    #[error("sequence {sequence}, step {step}: {reason}")]
    Data {
        sequence: usize,
        step: usize,
        reason: String,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = TthError> = std::result::Result<T, E>;

/// Checks that every value of `values` is finite.
pub(crate) fn check_finite(what: &'static str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(index) => Err(TthError::NonFinite {
            what,
            index,
            value: values[index],
        }),
    }
}

/// Checks that `values` has `expected` components.
pub(crate) fn check_len(what: &'static str, values: &[f64], expected: usize) -> Result<()> {
    if values.len() == expected {
        Ok(())
    } else {
        Err(TthError::Length {
            what,
            expected,
            got: values.len(),
        })
    }
}
