//! `tth bench-rl`'s work: the exact optimum, then every seed of the TTH Q-learner and of the
//! windowed tables (windows 1 to 3), each run until its greedy policy is optimal or its
//! budget is spent.

use super::request::BenchRequest;
use crate::cmd::CliError;
use crate::progress::Progress;
use tth_hidden::report::{BenchReport, LearnerReport};
use tth_hidden::{LearnerSpec, run::run_with};

/// Runs every learner on every seed; `progress` hears of every run.
pub fn run_bench(
    request: &BenchRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<BenchReport, CliError> {
    let (task, budget) = (request.task, request.budget);
    let oracle = task
        .oracle()
        .map_err(|e| CliError::Failure(format!("{}: the exact optimum: {e}", task.name())))?;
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
                CliError::Failure(format!(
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
