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
mod files;
mod generated;
mod limits;
pub mod load;
pub mod midlife;
mod place;
pub mod seeds;
pub mod spec;

// The parts import the leaves (`spec`, `midlife`, `seeds`), never this module: it only
// re-exports.
pub use expand::{RunEntry, RunSpec, TaskRef, expand};
pub use load::{PlanError, load_plan};
pub use midlife::MidlifeAction;
pub use seeds::Seeds;
pub use spec::{EnvKind, MazeFile, Plan, SourceInfo, TaskSequence};
