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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cmd::Format;
    use crate::cmd::bench_rl::render::render_bench;
    use tth_hidden::Task;

    /// The run needs no terminal: it reports every run through its callback, from none done
    /// to all, and the outcome renders to the same text and JSON however often it is asked.
    #[test]
    fn the_run_reports_every_run_and_its_outcome_renders_apart() {
        let request = BenchRequest {
            task: Task::Cheese,
            budget: 2_000,
            seed: 3,
            runs: 2,
            json: None,
        };
        let mut heard = Vec::new();
        let report = run_bench(&request, &mut |p| heard.push((p.done, p.total))).unwrap();
        // Four learners of two runs each: a report before and after every run.
        assert_eq!(heard.len(), 16);
        assert_eq!(heard.first(), Some(&(0, 8)));
        assert_eq!(heard.last(), Some(&(8, 8)));
        assert!(heard.windows(2).all(|w| w[0].0 <= w[1].0));
        let text = render_bench(&report, Format::Text).unwrap();
        assert!(text.starts_with("cheese: gamma 0.9,"), "{text}");
        assert_eq!(text, render_bench(&report, Format::Text).unwrap());
        let json: serde_json::Value =
            serde_json::from_str(&render_bench(&report, Format::Json).unwrap()).unwrap();
        assert_eq!(json["budget"], 2_000);
        assert_eq!(json["learners"].as_array().map(Vec::len), Some(4));
        assert!(render_bench(&report, Format::Svg).is_err());
    }
}
