//! `tth bench-rl`'s work: the exact optimum, then every seed of the TTH Q-learner and of the
//! windowed tables (windows 1 to 3), each run until its greedy policy is optimal or its
//! budget is spent.

use crate::error::RunError;
use crate::progress::Progress;
use tth_hidden::report::{BenchReport, LearnerReport};
use tth_hidden::{LearnerSpec, Task, run::run_with};

/// The runs to make: the benchmark, its budget, and the seeds `seed..seed + runs` (`runs` at
/// least 1, the last seed not past `u64::MAX`: the binary's flags check both).
#[derive(Debug, Clone, PartialEq)]
pub struct BenchRequest {
    pub task: Task,
    pub budget: u64,
    pub seed: u64,
    pub runs: u64,
}

/// Runs every learner on every seed; `progress` hears of every run.
pub fn run_bench(
    request: &BenchRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<BenchReport, RunError> {
    let (task, budget) = (request.task, request.budget);
    let oracle = task
        .oracle()
        .map_err(|e| RunError::Failure(format!("{}: the exact optimum: {e}", task.name())))?;
    let learners: Vec<LearnerSpec> = std::iter::once(LearnerSpec::tth_for(&task))
        .chain((1..=3).map(|k| LearnerSpec::windowed_for(&task, k)))
        .collect();
    let total = request.runs * learners.len() as u64;
    let mut done = 0;
    let mut reports = Vec::new();
    for spec in learners {
        let mut runs = Vec::new();
        // The request checked that the last seed does not wrap.
        for seed in request.seed..=request.seed + (request.runs - 1) {
            progress(Progress::new(
                done,
                total,
                format!("{}, seed {seed}", spec.name()),
            ));
            let record = run_with(&task, &oracle, &spec, seed, budget).map_err(|e| {
                RunError::Failure(format!(
                    "{}, {}, seed {seed}: {e}",
                    task.name(),
                    spec.name()
                ))
            })?;
            done += 1;
            progress(Progress::new(done, total, spec.name()));
            runs.push(record);
        }
        reports.push(LearnerReport::new(spec, runs));
    }
    Ok(BenchReport {
        task,
        name: task.name(),
        gamma: task.gamma(),
        optimum: oracle.value(),
        budget,
        learners: reports,
    })
}
