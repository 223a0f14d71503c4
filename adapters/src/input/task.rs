//! Decision-level tasks (`tth paper --env abstract`): task files, JSON as
//! `data/tasks/fig1.json`, or maze grids reduced to their optimal path's significant events.

use super::json::syntax_error;
use super::{InputError, Limits, text};
use crate::path::{PathTask, TaskError};

/// The task of a file: JSON when it starts with `{`, else a maze grid.
pub fn load(file: &str, bytes: &[u8], limits: &Limits) -> Result<PathTask, InputError> {
    limits.check_size(file, bytes.len() as u64)?;
    let text = text::decode(file, bytes)?;
    if !text.trim_start().starts_with('{') {
        let maze = super::maze::parse(file, text)?;
        return PathTask::from_maze(&maze)
            .ok_or_else(|| InputError::file(file, "no way from the start to a goal"));
    }
    let task: PathTask = serde_json::from_str(text).map_err(|e| syntax_error(file, text, &e))?;
    task.validate(file).map_err(|e| match e {
        TaskError::Invalid { event, reason, .. } => {
            InputError::file(file, format!("event {event}: {reason}"))
        }
        other => InputError::file(file, other.to_string()),
    })?;
    Ok(task)
}
