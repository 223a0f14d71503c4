//! Hidden-state reinforcement benchmarks, the experiment of `tth bench-rl`: McCallum's cheese
//! maze, Bakker's T-maze and the Tiger problem, each learned by a TTH Q-learner and by the
//! windowed tabular baseline; a run counts the environment steps until the learner's greedy
//! policy is optimal, tested exactly after every trial.
//!
//! - [`cheese`], [`tmaze`], [`tiger`]: the tasks as environments with their exact optimum
//!   (McCallum's cheese maze and Bakker's T-maze as deterministic POMDPs; the Tiger problem
//!   with its belief-optimal policy).
//! - [`task`]: the tasks, their discounts and their exact tests.
//! - [`agent`]: the learners behind one interface; [`ties`]: how the TTH learner breaks ties.
//! - [`mod@run`]: one seeded run.
//! - [`report`]: summaries over runs, the `tth bench-rl --json` report.

pub mod agent;
pub mod cheese;
pub mod report;
pub mod run;
pub mod task;
pub mod ties;
pub mod tiger;
pub mod tmaze;

pub use agent::{LearnerSpec, TthSettings};
pub use run::{RunRecord, run, run_with};
pub use task::Task;
