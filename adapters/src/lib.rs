//! Tasks for temporal transition hierarchies.
//!
//! - [`sequences`]: Ring's benchmark sequences (Reber grammars, variable-gap tasks) and an
//!   Elman baseline.
//! - [`vocab`]: the paper's sensations and actions, in the order of the network's units.

pub mod sequences;
pub mod vocab;

pub use vocab::{Action, Sensation};
