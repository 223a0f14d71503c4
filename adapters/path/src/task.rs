//! A decision-level task: the sequence of decision points along the right path, each with the
//! sensation perceived there and the action that goes on. Stored as JSON data files
//! (`data/tasks/*.json`); the paper's two tasks are built in.

use serde::{Deserialize, Serialize};
use tth_maze::vocab::{Action, Sensation};
use tth_maze::{Maze, plan};
use tth_rl::{DemoStep, Demonstration};

/// One decision point: what is perceived there and what is right.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Event {
    pub sensation: Sensation,
    pub action: Action,
}

/// A path through a maze at the level of decisions.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathTask {
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub events: Vec<Event>,
}

/// Why a task file could not be used; the message names the file and the place.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TaskError {
    /// Not JSON, or not the task format (serde_json gives line and column).
    #[error("{file}:{line}:{column}: {reason}")]
    Syntax {
        file: String,
        line: usize,
        column: usize,
        reason: String,
    },
    /// Well-formed, but not a task a learner can solve as stated.
    #[error("{file}: event {event}: {reason}")]
    Invalid {
        file: String,
        /// 1-based, as in the paper's tables (`t=1` is the first event).
        event: usize,
        reason: String,
    },
}

/// The Fig. 1 task as shipped.
pub const FIG1_JSON: &str = include_str!("../../../data/tasks/fig1.json");
/// The Fig. 5 task (goal moved) as shipped.
pub const FIG5_JSON: &str = include_str!("../../../data/tasks/fig5.json");

impl PathTask {
    /// Parses a task file's text; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<PathTask, TaskError> {
        let task: PathTask = serde_json::from_str(text).map_err(|e| TaskError::Syntax {
            file: file.to_string(),
            line: e.line(),
            column: e.column(),
            reason: e.to_string(),
        })?;
        task.validate(file)?;
        Ok(task)
    }

    /// A task has at least one event, ends with `stop`, and has no `stop` before the end (it
    /// would end the trial there).
    pub fn validate(&self, file: &str) -> Result<(), TaskError> {
        let invalid = |event: usize, reason: &str| TaskError::Invalid {
            file: file.to_string(),
            event,
            reason: reason.to_string(),
        };
        let Some(last) = self.events.last() else {
            return Err(invalid(0, "the task has no events"));
        };
        if last.action != Action::Stop {
            return Err(invalid(
                self.events.len(),
                "the last event's action must be stop (the goal)",
            ));
        }
        if let Some(i) = self.events[..self.events.len() - 1]
            .iter()
            .position(|e| e.action == Action::Stop)
        {
            return Err(invalid(
                i + 1,
                "stop before the last event would end the path",
            ));
        }
        Ok(())
    }

    /// The paper's Fig. 1 task (seven events).
    pub fn fig1() -> PathTask {
        PathTask::parse(FIG1_JSON, "data/tasks/fig1.json").expect("the shipped task is valid")
    }

    /// The paper's Fig. 5 task (eight events, the seventh a new left turn).
    pub fn fig5() -> PathTask {
        PathTask::parse(FIG5_JSON, "data/tasks/fig5.json").expect("the shipped task is valid")
    }

    /// The decision-level task of a maze grid: the significant events of its optimal path, as
    /// the grid planner gives them; `None` when no goal can be reached.
    pub fn from_maze(maze: &Maze) -> Option<PathTask> {
        let events = plan(maze)?
            .iter()
            .map(|e| Event {
                sensation: e.sensation,
                action: e.action,
            })
            .collect();
        Some(PathTask {
            name: maze.name.clone(),
            description: "the optimal path's significant events on the grid".to_string(),
            events,
        })
    }

    /// The teacher's demonstration of this path: one-hot sensations and action indices.
    pub fn demonstration(&self) -> Demonstration {
        Demonstration {
            steps: self
                .events
                .iter()
                .map(|e| DemoStep {
                    observation: e.sensation.one_hot().to_vec(),
                    action: e.action.index(),
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_tasks_are_the_papers() {
        let fig1 = PathTask::fig1();
        assert_eq!(fig1.events.len(), 7);
        let fig5 = PathTask::fig5();
        assert_eq!(fig5.events.len(), 8);
        assert_eq!(fig1.events[..6], fig5.events[..6]);
        assert_eq!(
            fig5.events[6],
            Event {
                sensation: Sensation::NoLight,
                action: Action::TurnLeft
            }
        );
        let n = |e: &Event| (e.sensation.index(), e.action.index());
        let pairs: Vec<_> = fig1.events.iter().map(n).collect();
        assert_eq!(
            pairs,
            [(0, 0), (2, 2), (0, 2), (2, 2), (1, 1), (0, 1), (3, 3)]
        );
    }

    #[test]
    fn the_shipped_grids_give_the_shipped_tasks() {
        let grid = |text: &str| tth_maze::parse_maze(text).unwrap();
        let fig1 = PathTask::from_maze(&grid(include_str!("../../../mazes/fig1.maze"))).unwrap();
        let fig5 = PathTask::from_maze(&grid(include_str!("../../../mazes/fig5.maze"))).unwrap();
        assert_eq!(fig1.events, PathTask::fig1().events);
        assert_eq!(fig5.events, PathTask::fig5().events);
        fig5.validate("fig5.maze").unwrap();
        let walled_off = grid("heading = east\n---\n#######\n#S.#.G#\n#######\n");
        assert_eq!(PathTask::from_maze(&walled_off), None);
    }

    #[test]
    fn errors_name_file_and_position() {
        let text =
            "{\"name\": \"x\", \"events\": [\n {\"sensation\": \"dark\", \"action\": \"stop\"}]}";
        let e = PathTask::parse(text, "bad.json").unwrap_err().to_string();
        assert!(e.starts_with("bad.json:2:"), "{e}");
        assert!(e.contains("dark"), "{e}");
        let text = r#"{"name": "x", "events": [{"sensation": "no_light", "action": "stop"},
            {"sensation": "no_light", "action": "stop"}]}"#;
        let e = PathTask::parse(text, "early.json").unwrap_err().to_string();
        assert_eq!(
            e,
            "early.json: event 1: stop before the last event would end the path"
        );
        let text = r#"{"name": "x", "events": [{"sensation": "no_light", "action": "turn_left"}]}"#;
        let e = PathTask::parse(text, "nostop.json")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("nostop.json: event 1: the last"), "{e}");
        let e = PathTask::parse(r#"{"name": "x", "events": []}"#, "empty.json").unwrap_err();
        assert!(e.to_string().contains("no events"), "{e}");
    }
}
