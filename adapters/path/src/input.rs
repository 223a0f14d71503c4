//! Decision-level tasks (`tth paper --env abstract`): task files, JSON as
//! `data/tasks/fig1.json`, or maze grids reduced to their optimal path's significant events.

use crate::{PathTask, TaskError};
use tth_input::json::{locate_element, locate_key, syntax_error};
use tth_input::{InputError, Limits, text};
use tth_maze::Maze;

/// The task of a file: JSON when it starts with `{`, else a maze grid.
pub fn load(file: &str, bytes: &[u8], limits: &Limits) -> Result<PathTask, InputError> {
    load_with_maze(file, bytes, limits).map(|(task, _)| task)
}

/// The task of a file, and the maze when the file is a maze grid (the grid environment and
/// the paper's trial rule need it; a task file has only the right path's decisions).
pub fn load_with_maze(
    file: &str,
    bytes: &[u8],
    limits: &Limits,
) -> Result<(PathTask, Option<Maze>), InputError> {
    limits.check_size(file, bytes.len() as u64)?;
    let text = text::decode(file, bytes)?;
    if !text.trim_start().starts_with('{') {
        let maze = tth_maze::input::parse(file, text)?;
        let task = PathTask::from_maze(&maze)
            .ok_or_else(|| InputError::file(file, "no way from the start to a goal"))?;
        return Ok((task, Some(maze)));
    }
    let task: PathTask = serde_json::from_str(text).map_err(|e| syntax_error(file, text, &e))?;
    task.validate(file).map_err(|e| match e {
        TaskError::Invalid { event, reason, .. } => {
            // Event 0 is the task as a whole (no events): placed at its `events` key.
            let place = match event {
                0 => locate_key(text, "events"),
                n => locate_element(text, "events", n - 1, None),
            };
            let message = format!("event {event}: {reason}");
            match place {
                Some(place) => InputError::at(file, place, message),
                None => InputError::file(file, message),
            }
        }
        other => InputError::file(file, other.to_string()),
    })?;
    Ok((task, None))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(text: &str) -> String {
        load("t.json", text.as_bytes(), &Limits::DEFAULT)
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn invalid_events_are_placed() {
        let early = "{\"name\": \"events\", \"events\": [\n  {\"sensation\": \"no_light\", \"action\": \"move_forward\"},\n  {\"sensation\": \"light_left\", \"action\": \"stop\"},\n  {\"sensation\": \"no_light\", \"action\": \"stop\"}]}";
        assert_eq!(
            error(early),
            "t.json:3:3: event 2: stop before the last event would end the path"
        );
        let no_stop = "{\"name\": \"x\",\n \"events\": [{\"sensation\": \"no_light\", \"action\": \"turn_left\"}]}";
        assert!(
            error(no_stop)
                .starts_with("t.json:2:13: event 1: the last event's action must be stop"),
            "{}",
            error(no_stop)
        );
        assert_eq!(
            error("{\"name\": \"é\", \"events\": []}"),
            "t.json:1:15: event 0: the task has no events"
        );
    }
}
