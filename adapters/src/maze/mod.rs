//! Mazes: the grid, the file format, the grid planner, the basic facts of a maze, and two
//! seeded generators: perfect mazes for perception training data, and maze families of a kind
//! and a number of events with their changed versions.

pub mod facts;
pub mod family;
pub mod generate;
pub mod grid;
pub mod parse;
pub mod plan;

pub use facts::{MazeFacts, facts};
pub use generate::generate_maze;
pub use grid::{Cell, Heading, Maze, Pos};
pub use parse::{MazeError, parse_maze};
pub use plan::{GridEvent, grid_step, plan, sensation_at};
