//! Decision-level task files (`tth paper --env abstract`): JSON as `data/tasks/fig1.json`.

use super::json::syntax_error;
use super::{InputError, Limits, text};
use crate::path::{PathTask, TaskError};

/// The task of a file.
pub fn load(file: &str, bytes: &[u8], limits: &Limits) -> Result<PathTask, InputError> {
    limits.check_size(file, bytes.len() as u64)?;
    let text = text::decode(file, bytes)?;
    if !text.trim_start().starts_with('{') {
        return Err(InputError::at(
            file,
            (1, 1),
            "not a task file (JSON, as data/tasks/fig1.json); maze grids need --env khepera",
        ));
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
