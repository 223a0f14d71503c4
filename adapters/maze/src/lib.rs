//! The paper's maze world, which the decision-level path task and the simulated robot both
//! build on:
//!
//! - [`vocab`]: the paper's sensations and actions, in the order of the network's units;
//!   [`added`]: behaviours the robot gains in mid-life, after those; [`sense`]: sensations it
//!   gains, after the lamp's; [`sensed_phases`]: the paper's phases with one joined where a
//!   conflict is found, on the grid or in the simulator.
//! - [`rule`]: how a trial in a maze ends (the paper's rule or `no-progress`) and the names of
//!   its endings.
//! - the grid ([`grid`]), the file format ([`parse`], errors with line and column) and its
//!   loader ([`input`]), the grid planner ([`plan`](mod@plan): the optimal path's significant
//!   events), the grid-level environment ([`env`](mod@env), a [`tth_rl::Environment`]), the
//!   basic facts of a maze ([`facts`](mod@facts)), whether several mazes can be solved by one
//!   network on the events ([`aliasing`]), the fewest units such a network needs for them
//!   ([`fewest`](mod@fewest)), and the seeded generator of maze families of a kind
//!   and a number of events with their changed versions ([`family`]; perception trains on them
//!   too).

pub mod added;
pub mod aliasing;
pub mod env;
pub mod facts;
pub mod family;
pub mod fewest;
pub mod grid;
pub mod input;
pub mod parse;
pub mod plan;
pub mod rule;
pub mod sense;
pub mod sensed_phases;
pub mod vocab;

pub use added::AddedAction;
pub use aliasing::{Aliasing, Conflict, PathEvent, path_events};
pub use env::{GridEnv, Timing};
pub use facts::{MazeFacts, facts};
pub use fewest::fewest_for_mazes;
pub use grid::{Cell, Heading, Maze, Pos};
pub use parse::{MazeError, parse_maze};
pub use plan::{GridEvent, grid_step, plan, sensation_at};
pub use rule::{TrialEnding, TrialRule};
pub use sense::AddedSense;
pub use vocab::{Action, Sensation};
