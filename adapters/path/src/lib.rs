//! The decision-level path task: the paper's mazes reduced to their decision points, for
//! learning without the simulator (`tth paper --env abstract`).
//!
//! - [`task`]: a path as data (`data/tasks/*.json`), its parser and the paper's two tasks.
//! - [`env`](mod@env): the task as an [`Environment`](tth_rl::Environment).
//! - [`paper`]: the three phases of the paper on path tasks, with the paper's vocabulary.
//! - [`added`]: the same on the maze grids, then a behaviour added in mid-life and a maze
//!   that needs it learned after.
//! - [`sensed`]: the same with a sensation added before adaptation where the two mazes'
//!   demonstrations conflict.
//! - [`input`]: the loader of task files (JSON, or a maze grid reduced to its events).

pub mod added;
pub mod env;
pub mod input;
pub mod paper;
pub mod sensed;
pub mod task;

pub use env::PathEnv;
pub use task::{Event, PathTask, TaskError};
