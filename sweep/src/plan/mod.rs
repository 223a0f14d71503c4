//! A plan of runs: which task sequences, which learners, which seeds, in which environment.
//! [`load`] reads a plan file (TOML) into a checked [`Plan`]; [`expand()`] turns it into the
//! list of runs, each with a stable id.
//!
//! ```toml
//! name = "small"
//! env = "abstract"          # "abstract": the decision-level task; "khepera": the simulator
//! seeds = 3                 # seeds 1, 2, 3 (or a list: [4, 9])
//!
//! [[files]]                 # one sequence of tasks, learned in this order
//! tasks = ["../mazes/fig1.maze", "../mazes/fig5.maze"]
//!
//! [[files]]                 # a behaviour gained in mid-life, before task 2 (0-based)
//! tasks = ["../mazes/fig1.maze", "../mazes/fig5.maze", "../mazes/fig1-back.maze"]
//! add_action = { action = "turn_back", before = 2 }
//!
//! [[generated]]             # generated families: one sequence per change...
//! kinds = ["corners", "tjunction"]
//! events = [4, 6]
//! seeds = 2
//! changes = ["goal", "wall", "start"]
//!
//! [[generated]]             # ...or one lifelong sequence of changes in turn
//! kinds = ["mixed"]
//! events = [6]
//! seeds = 2
//! lifelong = 6
//! observable = true         # the default: no two tasks alias (false: drawn as they come)
//!
//! [[learners]]
//! name = "continual"        # the preset of that name, unless `learner` names another
//!
//! [[learners]]
//! name = "q-fast"
//! learner = "q"
//! phases = { network = { learning_rate = 0.4 } }
//! ```

pub mod expand;
pub mod load;
pub mod midlife;
pub mod seeds;

pub use expand::{RunEntry, RunSpec, SourceInfo, TaskRef, expand};
pub use load::{PlanError, load_plan};
pub use midlife::MidlifeAction;
pub use seeds::Seeds;

use crate::learner::LearnerSpec;
use serde::{Deserialize, Serialize};
use tth_maze::TrialRule;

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
