//! The compiled core of the Python package `tth` (built by maturin from `tth-py/`; the
//! pure-Python part, with the Gymnasium environments, is `tth-py/python/tth/`).
//!
//! - [`engine`]: `tth.Tth`, the network (numpy in and out, bytes in the engine's frame);
//! - [`trainer`]: `tth.SupervisedTrainer` on lists of numpy sequences;
//! - [`learners`]: `tth.QLearner` and `tth.ContinualLearner`;
//! - [`envs`]: the Rust side of `tth.gym`'s environments;
//! - [`sequences`]: the data of `tth sequences` for learners in Python (the PyTorch peers);
//! - [`convert`]: Python data to serde values and back, numpy arrays as slices;
//! - [`errors`]: the exceptions, carrying the Rust messages;
//! - [`files`]: the user's files, regular and at most 64 MiB;
//! - [`checks`]: a network's widths and unit cap held to the command line's limits.
//!
//! Nothing in the workspace depends on this crate; it depends on `tth-core`, `tth-rl` and the
//! task crates (`tth-input`, `tth-maze`, `tth-path`, `tth-khepera`, `tth-sequences`,
//! `tth-hidden`) only through their public APIs.

pub mod checks;
pub mod convert;
pub mod engine;
pub mod envs;
pub mod errors;
pub mod files;
pub mod learners;
pub mod sequences;
pub mod trainer;

use pyo3::prelude::*;

/// Temporal transition hierarchies: the engine, its supervised trainer, the Q-learner and the
/// continual learner, and the cores of the Gymnasium environments.
#[pymodule(name = "_tth")]
mod module {
    #[pymodule_export]
    use super::engine::PyTth;
    #[pymodule_export]
    use super::envs::PyEnv;
    #[pymodule_export]
    use super::errors::{
        CheckpointError, ConfigError, DivergenceError, EnvError, InputError, TthError,
    };
    #[pymodule_export]
    use super::files::read_input;
    #[pymodule_export]
    use super::learners::{PyContinualLearner, PyQLearner};
    #[pymodule_export]
    use super::sequences::sequence_data;
    #[pymodule_export]
    use super::trainer::PyTrainer;

    /// Adds `ArgumentError`, the one exception made at run time (two bases).
    #[pymodule_init]
    fn init(m: &pyo3::Bound<'_, pyo3::types::PyModule>) -> pyo3::PyResult<()> {
        use pyo3::types::PyModuleMethods;
        m.add("ArgumentError", super::errors::argument_error_type(m.py())?)
    }

    /// The package's version (the workspace's).
    #[pymodule_export]
    const VERSION: &str = env!("CARGO_PKG_VERSION");
}

pub use module::*;
