//! `tth sequences`' report for people (each model's runs and summary, then the published
//! figures) and for programs (the JSON report).

use crate::cmd::runs_table::{cells, runs_table};
use crate::cmd::{CliError, Format};
use std::fmt::Write;
use tth::run::sequences::Task;
use tth_sequences::report::{ModelReport, TaskReport};

/// The report in `format` (text or JSON; it has no picture).
pub fn render_sequences(
    report: &TaskReport,
    title: &str,
    task: Task,
    format: Format,
) -> Result<String, CliError> {
    match format {
        Format::Json => serde_json::to_string_pretty(report)
            .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}"))),
        Format::Text => Ok(text(report, title, task)),
        Format::Svg => Err(CliError::Failure(
            "a sequences report has no picture".into(),
        )),
    }
}

/// Says which models' runs the unit cap stopped growing.
pub fn notes(report: &TaskReport) -> Vec<String> {
    std::iter::once(&report.tth)
        .chain(&report.baselines)
        .filter_map(|m| {
            let capped = m.runs.iter().filter(|r| r.refused_units > 0).count();
            (capped > 0).then(|| {
                format!(
                    "{}: the unit cap was reached in {capped} of {} runs (`refused_units` in \
                     the JSON report)",
                    m.model,
                    m.runs.len()
                )
            })
        })
        .collect()
}

fn text(report: &TaskReport, title: &str, task: Task) -> String {
    let unit = if task == Task::Gap {
        "epochs"
    } else {
        "strings"
    };
    let mut s = format!("{title}\n");
    runs_text(&mut s, &report.tth, unit);
    for b in &report.baselines {
        runs_text(&mut s, b, unit);
    }
    s.push_str("\nPublished:\n");
    for p in &report.published {
        let _ = writeln!(
            s,
            "  {:<32} {:<30} {:<45} {}",
            p.source, p.model, p.presentations, p.units
        );
    }
    s
}

fn runs_text(s: &mut String, report: &ModelReport, unit: &str) {
    let capped = report.runs.iter().filter(|r| r.refused_units > 0).count();
    let rows = report.runs.iter().map(|r| {
        let solved = if r.solved { "yes" } else { "no" };
        let test = format!("{:.1}%", 100.0 * r.test_accuracy);
        let seconds = format!("{:.3}", r.seconds);
        let (units, height) = (r.high_level_units, r.max_height);
        let row = cells(&[
            &r.seed,
            &solved,
            &r.presentations,
            &units,
            &height,
            &test,
            &seconds,
        ]);
        (row, String::new())
    });
    let names = ["seed", "solved", unit, "units", "height", "test", "seconds"];
    let title = format!("{}: {}", report.model, report.parameters);
    runs_table(s, &title, (&names, &[6, 7, 10, 6, 7, 9, 9]), rows);
    let sum = &report.summary;
    let _ = match (
        sum.mean_presentations,
        sum.sd_presentations,
        sum.best_presentations,
    ) {
        (Some(m), Some(sd), Some(best)) => writeln!(
            s,
            "  {}/{} solved; {unit}: mean {m:.1} (sd {sd:.1}), best {best}; units {:.1}; \
             test {:.1}%; {:.3} s a run",
            sum.solved_runs,
            report.runs.len(),
            sum.mean_units,
            100.0 * sum.mean_test_accuracy,
            sum.mean_seconds
        ),
        _ => writeln!(
            s,
            "  0/{} solved within {} {unit}; units {:.1}; test {:.1}%; {:.3} s a run",
            report.runs.len(),
            report.budget,
            sum.mean_units,
            100.0 * sum.mean_test_accuracy,
            sum.mean_seconds
        ),
    };
    if capped > 0 {
        let _ = writeln!(
            s,
            "  the unit cap refused new units in {capped} of {} runs",
            report.runs.len()
        );
    }
}
