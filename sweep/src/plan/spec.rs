//! The plan as checked: its environment, task sequences, learners and seeds ([`Plan`]).

use super::midlife::MidlifeAction;
use crate::learner::LearnerSpec;
use serde::{Deserialize, Serialize};
use tth_maze::{AddedSense, TrialRule};

/// Which world the runs act in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EnvKind {
    /// The decision-level task of each maze's grid (`tth paper --env abstract`).
    Abstract,
    /// The simulated Khepera robot in each maze, perceiving with trained senses.
    Khepera,
}

/// A checked plan: every maze read or generated.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub name: String,
    pub env: EnvKind,
    pub seeds: Vec<u64>,
    /// The seed the simulator's perception is trained with (the simulator only).
    pub perception_seed: u64,
    /// After each task, relearn every earlier task that is no longer solved (on a copy of the
    /// learner) and count the trials.
    pub relearn: bool,
    /// Records keep every trial's row (else each stage's summary only).
    pub keep_trials: bool,
    /// How trials end (`trial_rule = "paper"` or `"no-progress"`; the library's default).
    pub trial_rule: TrialRule,
    /// A sensation every run gains in mid-life, before the first task whose demonstration
    /// conflicts with an earlier task's (`add_sense = "corridor_length"`; in the simulator
    /// read from the robot's odometry).
    pub add_sense: Option<AddedSense>,
    pub sequences: Vec<TaskSequence>,
    pub learners: Vec<LearnerSpec>,
}

/// Tasks learned one after another, and where they came from.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskSequence {
    pub info: SourceInfo,
    pub tasks: Vec<MazeFile>,
    /// The learners that run on it (`None`: every learner of the plan).
    pub learners: Option<Vec<String>>,
    /// A behaviour the learner gains in mid-life, if any.
    pub add_action: Option<MidlifeAction>,
}

/// A maze, named, with its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MazeFile {
    /// The file's name without directory and extension, or the generated maze's name.
    pub name: String,
    pub text: String,
}

/// Where a run's task sequence came from, for the report's groups.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SourceInfo {
    /// The generated maze kind, or `file`.
    pub kind: String,
    /// Significant events on the first task's optimal path.
    pub events: usize,
    /// The generated family's seed.
    pub family_seed: Option<u64>,
    /// `goal`, `wall` or `start` (the original, then that change), `lifelong`, `single` (one
    /// task) or `files` (a sequence of files).
    pub sequence: String,
}
