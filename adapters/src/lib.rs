//! Tasks for temporal transition hierarchies.
//!
//! - [`path`]: the decision-level path task (the paper's mazes as decision points).
//! - [`vocab`]: the paper's sensations and actions, in the order of the network's units.

pub mod path;
pub mod vocab;

pub use vocab::{Action, Sensation};
pub mod khepera;
pub mod maze;
pub mod perception;
