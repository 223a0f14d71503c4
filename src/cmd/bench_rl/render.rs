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
