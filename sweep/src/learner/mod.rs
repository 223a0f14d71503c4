//! The learners a plan can name, and how each learns a sequence of tasks.
//!
//! A learner is three choices: how it starts on the first task ([`Start`]: imitating the
//! teacher's demonstration, or from a zero network), whether the paper's greedy bootstrapping
//! follows imitation, and how it learns from trials afterwards and on every later task
//! ([`Method`]). The named presets:
//!
//! | name | start | bootstrap | method | trials per task |
//! |---|---|---|---|---|
//! | `continual` | imitation | yes | the LTM/STM learner of the paper's Fig. 4 | 500 |
//! | `q` | imitation | yes | plain Q-learning on the one network | 500 |
//! | `q-replay` | imitation | yes | Q-learning replaying its last 8 trials backwards after each, on the robust preset | 500 |
//! | `continual-robust` | imitation | yes | the LTM/STM learner with the robust preset (`tth paper --preset robust`) | 100 |
//! | `scratch` | zero network | no | plain Q-learning | 20,000 |
//! | `imitation-only` | imitation | no | imitating each task's demonstration, no trials | - |
//! | `tabular` | empty table | no | memoryless tabular Q-learning | 20,000 |
//! | `windowed` | empty table | no | tth-rl's windowed table: the last `window` (1 to 3, default 1) observations and actions | 20,000 |
//!
//! [`state`] holds the learner while it runs: the one place that calls `tth-rl`.

mod midlife;
pub mod spec;
pub mod state;

// The parts import the leaf `spec`, never this module: it only re-exports.
pub use spec::{LearnerSpec, Method, PRESETS, Start, Until};
pub use state::{LearnerState, StageOutcome};
