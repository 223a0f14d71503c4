//! Tasks for temporal transition hierarchies.
//!
//! - [`vocab`]: the paper's sensations and actions, in the order of the network's units.

pub mod vocab;

pub use vocab::{Action, Sensation};
pub mod maze;
pub mod khepera;
pub mod perception;
