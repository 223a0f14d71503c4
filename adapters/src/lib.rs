//! Tasks for temporal transition hierarchies, each a module on top of `tth-core` and `tth-rl`:
//!
//! - [`input`]: the user's files (sequence data, configurations, mazes, tasks, checkpoints),
//!   one loader each with its checks, its limits and its placed messages.
//! - [`vocab`]: the paper's sensations and actions, in the order of the network's units.
//! - [`maze`]: maze files (parser with line and column errors), the grid planner that gives
//!   the optimal path's significant events, and a seeded maze generator.
//! - [`khepera`]: the simulated Khepera robot: world (parry2d walls, lamps, robots),
//!   kinematics and collisions, IR sensors, behaviours, the teacher and the follower
//!   (imitation), the decision-level [`tth_rl::env::Environment`], SVG pictures, and the
//!   paper's three phases in the simulator.
//! - [`nets`]: small feed-forward and Elman networks: the robot's perception, the sequence
//!   baseline.
//! - [`path`]: the decision-level path task (the paper's mazes as decision points).
//! - [`rule`]: how a trial in a maze ends (the paper's rule or `no-progress`) and the names of
//!   its endings.
//! - [`sequences`]: Ring's benchmark sequences (Reber grammars, variable-gap tasks) and an
//!   Elman baseline.
//! - [`cheese`], [`tmaze`], [`tiger`]: hidden-state reinforcement benchmarks (McCallum's
//!   cheese maze, Bakker's T-maze, the Tiger problem), each an environment with its exact
//!   optimum.

pub mod cheese;
pub mod hidden;
pub mod input;
pub mod khepera;
pub mod maze;
pub mod nets;
pub mod path;
pub mod rule;
pub mod sequences;
pub mod tiger;
pub mod tmaze;
pub mod vocab;

pub use rule::{TrialEnding, TrialRule};
pub use vocab::{Action, Sensation};
