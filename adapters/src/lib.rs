//! Tasks for temporal transition hierarchies, each a module on top of `tth-core` and `tth-rl`:
//!
//! - [`vocab`]: the paper's sensations and actions, in the order of the network's units.
//! - [`maze`]: maze files, the grid planner (optimal path and significant events), a generator.
//! - [`khepera`]: the simulated Khepera robot: world, sensors, behaviours, teacher and
//!   follower, the decision-level environment on the simulator, pictures.
//! - [`perception`]: the small feed-forward and Elman networks the robot perceives with.
//! - [`path`]: the decision-level path task (the paper's mazes as decision points).
//! - [`sequences`]: Ring's benchmark sequences (Reber grammars, variable-gap tasks) and an
//!   Elman baseline.

pub mod khepera;
pub mod maze;
pub mod path;
pub mod perception;
pub mod sequences;
pub mod vocab;

pub use vocab::{Action, Sensation};
