//! Mazes: the grid, the file format, the grid planner and a seeded generator.

pub mod generate;
pub mod grid;
pub mod parse;
pub mod plan;

pub use generate::generate_maze;
pub use grid::{Cell, Heading, Maze, Pos};
pub use parse::{MazeError, parse_maze};
pub use plan::{GridEvent, grid_step, plan, sensation_at};
