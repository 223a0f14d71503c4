//! Tasks for temporal transition hierarchies.
//!
//! - [`vocab`]: the paper's sensations and actions, in the order of the network's units.
//! - [`maze`]: maze files (parser with line and column errors), the grid planner that gives
//!   the optimal path's significant events, and a seeded maze generator.
//! - [`khepera`]: the simulated Khepera robot: world (parry2d walls, lamps, robots),
//!   kinematics and collisions, IR sensors, behaviours, the teacher and the follower
//!   (imitation), the decision-level [`tth_rl::env::Environment`], SVG pictures.
//! - [`perception`]: small feed-forward and Elman networks trained on simulated readings.

pub mod khepera;
pub mod maze;
pub mod perception;
pub mod vocab;

pub use vocab::{Action, Sensation};
