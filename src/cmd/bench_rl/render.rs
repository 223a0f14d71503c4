//! `tth bench-rl`'s report for people (every learner's runs and summary) and for programs
//! (the JSON report), and the verdict on it: a run whose learning diverged fails the command.

use crate::cmd::runs_table::{cells, runs_table};
use crate::cmd::{CliError, Format};
use std::fmt::Write;
use tth_hidden::report::{BenchReport, LearnerReport};

/// The report in `format` (text or JSON; it has no picture).
pub fn render_bench(report: &BenchReport, format: Format) -> Result<String, CliError> {
    match format {
        Format::Text => {
            let budget = report.budget;
            let mut s = format!(
                "{}: gamma {}, optimal value {:.6}; environment steps until the greedy policy \
                 is optimal (at most {budget} a run)\n",
                report.name, report.gamma, report.optimum
            );
            for l in &report.learners {
                learner_text(&mut s, l, budget);
            }
            Ok(s)
        }
        Format::Json => serde_json::to_string_pretty(report)
            .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}"))),
        Format::Svg => Err(CliError::Failure(
            "a benchmark report has no picture".into(),
        )),
    }
}

/// The command's verdict once everything is written: a failure naming every run whose
/// learning diverged.
pub fn verdict(report: &BenchReport) -> Result<(), CliError> {
    let failed: Vec<String> = report
        .learners
        .iter()
        .flat_map(|l| {
            l.runs.iter().filter_map(move |r| {
                r.failure
                    .as_ref()
                    .map(|f| format!("{}, seed {}: {f}", l.learner, r.seed))
            })
        })
        .collect();
    if failed.is_empty() {
        return Ok(());
    }
    Err(CliError::Failure(format!(
        "learning diverged in {} runs (reported above): {}",
        failed.len(),
        failed.join("; ")
    )))
}

fn learner_text(s: &mut String, report: &LearnerReport, budget: u64) {
    let rows = report.runs.iter().map(|r| {
        let solved = if r.solved { "yes" } else { "no" };
        let row = cells(&[&r.seed, &solved, &r.steps, &r.trials, &r.units, &r.height]);
        let note = r
            .failure
            .as_ref()
            .map_or(String::new(), |f| format!("  failed: {f}"));
        (row, note)
    });
    let names = ["seed", "optimal", "steps", "trials", "units", "height"];
    runs_table(s, &report.learner, (&names, &[6, 7, 9, 7, 6, 7]), rows);
    let sum = &report.summary;
    let _ = writeln!(
        s,
        "  {} optimal; steps: median {}; units: median {}",
        sum.solved_cell(),
        sum.steps_cell(budget),
        sum.units_cell()
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use tth::run::bench_rl::{BenchRequest, run_bench};
    use tth_hidden::Task;

    /// The run needs no terminal: it reports every run through its callback, from none done
    /// to all, and the outcome renders to the same text and JSON however often it is asked
    /// (the library's outcome against the command's `--json`: `tests/library_runs.rs`).
    #[test]
    fn the_run_reports_every_run_and_its_outcome_renders_apart() {
        let request = BenchRequest {
            task: Task::Cheese,
            budget: 2_000,
            seed: 3,
            runs: 2,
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
