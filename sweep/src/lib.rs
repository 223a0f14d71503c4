//! Plans of many runs, from a few seeds on the shipped mazes to thousands of generated mazes
//! on a cluster: what `tth sweep` runs.
//!
//! - [`plan`]: the plan file, its loader (errors placed at file, line and column) and its
//!   expansion into runs with stable ids; shards.
//! - [`learner`]: the learners a plan names and the one place that drives `tth-rl`'s.
//! - [`run`]: one run through its task sequence, into a [`record::RunRecord`].
//! - [`runner`]: which runs an invocation does, and running them across cores.
//! - [`store`]: the output folder: appending records so that a kill loses only the runs in
//!   progress, resuming, merging shards.
//! - [`stats`]: Wilson intervals, quartiles, and the continual-learning measures of
//!   Lopez-Paz and Ranzato (backward and forward transfer) and forgetting.
//! - [`report`]: the report of a folder of records, from the records alone.

pub mod learner;
pub mod plan;
pub mod record;
pub mod report;
pub mod run;
pub mod runner;
pub mod stats;
pub mod store;
