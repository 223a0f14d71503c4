//! A behaviour the learner gains in mid-life, as a plan asks for it: `add_action = { action =
//! "turn_back", before = 2 }` in a `[[files]]` table.

use serde::{Deserialize, Serialize};
use tth_maze::AddedAction;

/// A new output of the learner's networks just before task `before` (0-based, as the records
/// count tasks) is learned, every earlier task's greedy path checked unchanged to the bit
/// (`tth_rl::midlife`). The run's tasks are the maze grids then, under either trial rule:
/// only the grid knows the new behaviour (the no-progress rule's path task has the paper's
/// four actions and nothing between the decisions of the right path).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MidlifeAction {
    pub action: AddedAction,
    pub before: usize,
}

impl MidlifeAction {
    /// Whether it fits a sequence of `tasks` tasks: a task learned before it (whose path is
    /// kept) and one with it.
    pub fn check(&self, tasks: usize) -> Result<(), String> {
        if self.before == 0 || self.before >= tasks {
            return Err(format!(
                "add_action's `before` is {}: it must be a task of the sequence after the first \
                 (1 to {} here, counted from 0), so that something learned before it is kept",
                self.before,
                tasks.saturating_sub(1)
            ));
        }
        Ok(())
    }
}
