//! Hidden-state reinforcement benchmarks, the experiment of `tth bench-rl`: McCallum's cheese
//! maze, Bakker's T-maze and the Tiger problem, each learned by a TTH Q-learner and by the
//! windowed tabular baseline; a run counts the environment steps until the learner's greedy
//! policy is optimal, tested exactly after every trial.
//!
//! - [`task`]: the tasks, their discounts and their exact tests.
//! - [`agent`]: the learners behind one interface.
//! - [`mod@run`]: one seeded run.
//! - [`report`]: summaries over runs, the `tth bench-rl --json` report.

pub mod agent;
pub mod report;
pub mod run;
pub mod task;

pub use agent::{LearnerSpec, TthSettings};
pub use run::{RunRecord, run, run_with};
pub use task::Task;
