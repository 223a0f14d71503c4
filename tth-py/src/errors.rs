//! The Python exceptions of the package and the one place Rust errors become them. Every
//! exception carries the Rust error's message unchanged; the class says what kind of trouble
//! it is, so that a caller can catch bad input apart from a diverging run.

use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyTypeError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyTuple, PyType};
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

/// `tth.ArgumentError`: an argument of the wrong type (an action given as `1.7`, `"1"` or
/// `True`, a maze text given as a number). It is both a `TthError`, so that one `except`
/// catches everything the package refuses, and a `TypeError`, which is what Python code
/// expects of a wrong type. `create_exception!` takes one base, so the class is made once by
/// calling `type` with both.
static ARGUMENT_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// The class `tth.ArgumentError` (made on first use).
pub fn argument_error_type(py: Python<'_>) -> PyResult<&Bound<'_, PyType>> {
    ARGUMENT_ERROR
        .get_or_try_init(py, || {
            let bases = PyTuple::new(
                py,
                [py.get_type::<TthError>(), py.get_type::<PyTypeError>()],
            )?;
            let namespace = PyDict::new(py);
            namespace.set_item("__module__", "tth")?;
            namespace.set_item(
                "__doc__",
                "An argument of the wrong type (a TthError and a TypeError).",
            )?;
            let made = py
                .get_type::<PyType>()
                .call1(("ArgumentError", bases, namespace))?;
            Ok(made.cast_into::<PyType>()?.unbind())
        })
        .map(|t| t.bind(py))
}

/// An `ArgumentError` with `message`.
pub fn wrong_type(py: Python<'_>, message: impl Into<String>) -> PyErr {
    match argument_error_type(py) {
        Ok(class) => PyErr::from_type(class.clone(), message.into()),
        Err(e) => e,
    }
}

/// Makes an exception of one class from a message.
type Raise = fn(String) -> PyErr;

/// The class of an engine error.
fn engine_class(e: &CoreError) -> Raise {
    match e {
        CoreError::InvalidConfig { .. } | CoreError::ConfigParse(_) => ConfigError::new_err,
        CoreError::Diverged { .. } | CoreError::Divergence { .. } => DivergenceError::new_err,
        CoreError::Length { .. }
        | CoreError::NonFinite { .. }
        | CoreError::LagTooLarge { .. }
        | CoreError::DataShape { .. }
        | CoreError::Data { .. }
        | CoreError::StateShape(_) => InputError::new_err,
        CoreError::UnknownUnit(_) | CoreError::WeightTaken(_) | CoreError::CapReached(_) => {
            TthError::new_err
        }
    }
}

/// The class of a reinforcement-layer error (a failed trial's is its cause's).
fn rl_class(e: &RlError) -> Raise {
    match e {
        RlError::Engine(inner) => engine_class(inner),
        RlError::Trial { error, .. } => rl_class(error),
        RlError::Env(_) => EnvError::new_err,
        RlError::NonFinite { .. } | RlError::Diverged { .. } => DivergenceError::new_err,
        RlError::InvalidConfig { .. } => ConfigError::new_err,
        RlError::Mismatch { .. } | RlError::Demonstration { .. } => InputError::new_err,
        RlError::Training(_) | RlError::NotConverged(_) => TthError::new_err,
    }
}

/// The engine's error as the exception of its kind.
pub fn engine(e: CoreError) -> PyErr {
    engine_class(&e)(e.to_string())
}

/// The reinforcement layer's error as the exception of its kind, with its whole message
/// (a failed trial's names the trial and the step).
pub fn rl(e: RlError) -> PyErr {
    rl_class(&e)(e.to_string())
}

/// A checkpoint that could not be written or read back.
pub fn checkpoint(e: CoreCheckpointError) -> PyErr {
    CheckpointError::new_err(e.to_string())
}

/// An environment's refusal.
pub fn env(e: CoreEnvError) -> PyErr {
    EnvError::new_err(e.to_string())
}

/// A user's configuration value that serde refused.
pub fn config(what: &str, e: serde_json::Error) -> PyErr {
    ConfigError::new_err(format!("{what}: {e}"))
}
