//! Maze files (`tth sim`, `tth paper`): the grid format of `crate`, decoded as text by
//! the one text reader, parsed, and checked to have a way from the start to a goal.

use crate::{Maze, parse_maze, plan};
use tth_input::{InputError, Limits, text};

/// The maze of a file, and its text (a simulated run keeps the text in its checkpoints).
pub fn load(file: &str, bytes: &[u8], limits: &Limits) -> Result<(Maze, String), InputError> {
    limits.check_size(file, bytes.len() as u64)?;
    let text = text::decode(file, bytes)?;
    let maze = parse(file, text)?;
    Ok((maze, text.to_string()))
}

/// Parses maze text (from a file or a checkpoint) that must have a way to a goal.
pub fn parse(file: &str, text: &str) -> Result<Maze, InputError> {
    let maze = parse_maze(text).map_err(|e| InputError::at(file, (e.line, e.col), &e.message))?;
    if plan(&maze).is_none() {
        return Err(InputError::file(file, "no way from the start to a goal"));
    }
    Ok(maze)
}
