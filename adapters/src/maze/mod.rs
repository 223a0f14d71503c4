//! Mazes: the grid, the file format, the grid planner, the grid-level environment, the basic
//! facts of a maze, whether several mazes can be solved by one network on the events
//! (`aliasing`), and the seeded generator of maze families of a kind and a number of events
//! with their changed versions (perception trains on them too).

pub mod aliasing;
pub mod env;
pub mod facts;
pub mod family;
pub mod grid;
pub mod parse;
pub mod plan;

pub use aliasing::{Aliasing, Conflict, PathEvent, path_events};
pub use env::{GridEnv, Timing};
pub use facts::{MazeFacts, facts};
pub use grid::{Cell, Heading, Maze, Pos};
pub use parse::{MazeError, parse_maze};
pub use plan::{GridEvent, grid_step, plan, sensation_at};
