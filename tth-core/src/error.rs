//! The one error type of the engine. Every failure a caller can cause or meet is a variant with
//! the facts needed to explain it; panics are kept for documented programmer errors only.

/// Everything that can go wrong in `tth-core`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TthError {
    /// A configuration value is out of its valid range.
    #[error("invalid configuration: `{field}` {reason}")]
    InvalidConfig {
        /// The parameter, as named in TOML (`growth.sigma`).
        field: String,
        /// What is wrong with its value.
        reason: String,
    },
    /// A configuration file could not be parsed.
    #[error("configuration: {0}")]
    ConfigParse(String),
    /// A vector handed to the network has the wrong number of components.
    #[error("{what} has {got} values, expected {expected}")]
    Length {
        /// The vector (`input`, `targets`, `errors`).
        what: &'static str,
        /// The length the network needs.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A value handed to the network is NaN or infinite.
    #[error("{what} holds a non-finite value ({value}) at index {index}")]
    NonFinite {
        /// The vector (`input`, `targets`, `errors`).
        what: &'static str,
        /// The first non-finite component.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// Learning produced a NaN or infinite weight: the learning rate is too large for the task.
    #[error(
        "learning diverged at learn step {step}: a weight became non-finite (lower the learning rate)"
    )]
    Diverged {
        /// The network's learn-step counter when it happened.
        step: u64,
    },
    /// Outputs or errors grew beyond the bound a sane run stays within (or became non-finite):
    /// the run diverged. `at` says where (epoch, sequence and step, counted from 1).
    #[error("diverged at {at}: {what}")]
    Divergence {
        /// Where: epoch, sequence and step, counted from 1.
        at: String,
        /// What grew: the output or weight and its value.
        what: String,
    },
    /// A delayed `learn` asked for a step older than the kept input history.
    #[error("a learn delay of {lag} steps exceeds the configured maximum of {max}")]
    LagTooLarge {
        /// The delay asked for.
        lag: usize,
        /// The configured `max_lag`.
        max: usize,
    },
    /// A unit handle that does not name a unit of this network (named by its unit number).
    #[error("no unit {0} in this network")]
    UnknownUnit(String),
    /// The weight already carries a high-level unit (a weight has at most one).
    #[error("weight {0} already has a high-level unit")]
    WeightTaken(String),
    /// A structural change that would break a cap on units or height.
    #[error("cap reached: {0}")]
    CapReached(String),
    /// A batch or forward state that does not fit the network (it grew, or the state was made
    /// for another).
    #[error("state shape mismatch: {0}")]
    StateShape(String),
    /// Training data whose declared shape is unusable: `field` is the data file's key.
    #[error("`{field}` {reason}")]
    DataShape {
        /// The data file's key (`inputs`, `outputs`, `sequences`).
        field: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// Training data that does not fit the network or holds unusable values.
    #[error("sequence {sequence}, step {step}: {reason}")]
    Data {
        /// The sequence, 0-based.
        sequence: usize,
        /// The step within it, 0-based.
        step: usize,
        /// What is wrong.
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
