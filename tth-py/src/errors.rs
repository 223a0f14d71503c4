//! The Python exceptions of the package and the one place Rust errors become them. Every
//! exception carries the Rust error's message unchanged; the class says what kind of trouble
//! it is, so that a caller can catch bad input apart from a diverging run.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use tth_core::{CheckpointError as CoreCheckpointError, TthError as CoreError};
use tth_rl::{EnvError as CoreEnvError, RlError};

create_exception!(
    tth,
    TthError,
    PyException,
    "Every error of the tth package (the Rust message unchanged)."
);
create_exception!(
    tth,
    ConfigError,
    TthError,
    "A configuration that cannot be parsed or has a value out of range."
);
create_exception!(
    tth,
    InputError,
    TthError,
    "Values, data, a task or a maze the engine refuses (wrong length, not finite, malformed)."
);
create_exception!(
    tth,
    DivergenceError,
    TthError,
    "Learning diverged: outputs or weights ran away (lower the learning rate)."
);
create_exception!(
    tth,
    CheckpointError,
    TthError,
    "Saved bytes that are not a network of this program, or are damaged."
);
create_exception!(
    tth,
    EnvError,
    TthError,
    "An environment refused an action or a start state, or was stepped after its end."
);

/// The engine's error as the exception of its kind.
pub fn engine(e: CoreError) -> PyErr {
    let message = e.to_string();
    match e {
        CoreError::InvalidConfig { .. } | CoreError::ConfigParse(_) => {
            ConfigError::new_err(message)
        }
        CoreError::Diverged { .. } | CoreError::Divergence { .. } => {
            DivergenceError::new_err(message)
        }
        CoreError::Length { .. }
        | CoreError::NonFinite { .. }
        | CoreError::LagTooLarge { .. }
        | CoreError::DataShape { .. }
        | CoreError::Data { .. }
        | CoreError::StateShape(_) => InputError::new_err(message),
        CoreError::UnknownUnit(_) | CoreError::WeightTaken(_) | CoreError::CapReached(_) => {
            TthError::new_err(message)
        }
    }
}

/// A checkpoint that could not be written or read back.
pub fn checkpoint(e: CoreCheckpointError) -> PyErr {
    CheckpointError::new_err(e.to_string())
}

/// An environment's refusal.
pub fn env(e: CoreEnvError) -> PyErr {
    EnvError::new_err(e.to_string())
}

/// The reinforcement layer's error: the engine's and the environment's as theirs, the rest by
/// kind.
pub fn rl(e: RlError) -> PyErr {
    match e {
        RlError::Engine(inner) => engine(inner),
        RlError::Env(inner) => env(inner),
        RlError::Trial(trial) => {
            let message = trial.to_string();
            match trial.error {
                RlError::Env(_) => EnvError::new_err(message),
                RlError::NonFinite { .. }
                | RlError::Engine(CoreError::Diverged { .. } | CoreError::Divergence { .. }) => {
                    DivergenceError::new_err(message)
                }
                _ => TthError::new_err(message),
            }
        }
        RlError::NonFinite { .. } => DivergenceError::new_err(e.to_string()),
        RlError::InvalidConfig { .. } => ConfigError::new_err(e.to_string()),
        RlError::Mismatch { .. } | RlError::Demonstration { .. } => {
            InputError::new_err(e.to_string())
        }
        RlError::Training(_) | RlError::NotConverged(_) => TthError::new_err(e.to_string()),
    }
}

/// A user's configuration value that serde refused.
pub fn config(what: &str, e: serde_json::Error) -> PyErr {
    ConfigError::new_err(format!("{what}: {e}"))
}
