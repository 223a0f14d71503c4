//! `tth sweep`'s outcomes for people (what a sweep did, what a merge joined) and a report's
//! files: Markdown, JSON and the SVG pictures.

use crate::cmd::{CliError, Format};
use crate::render::sweep_charts;
use std::path::Path;
use tth::run::sweep::SweepOutcome;
use tth_sweep::report::Report;

/// The line a sweep ends with: runs done now and before, of which slice of which plan.
pub fn sweep_text(o: &SweepOutcome, out: &Path, shard: Option<(usize, usize)>) -> String {
    let opened = &o.opened;
    let (done, slice) = (opened.todo.len(), opened.slice);
    format!(
        "{}: {} runs done now, {} recorded before, of {slice} in {} (plan `{}`, {} runs, hash \
         {}){}\n",
        out.display(),
        done,
        slice - done,
        shard.map_or("the plan".into(), |(i, n)| format!("shard {i}/{n}")),
        opened.plan.name,
        opened.runs,
        opened.hash,
        if o.failed > 0 {
            format!(
                "; {} runs stopped by an error (recorded; see the report)",
                o.failed
            )
        } else {
            String::new()
        }
    )
}

/// The line a merge ends with.
pub fn merge_text(out: &Path, runs: usize, folders: usize) -> String {
    format!("{}: {runs} runs from {folders} folders\n", out.display())
}

/// A report in `format`: Markdown (the text), JSON, or its pictures as (file name, SVG).
pub fn render_report(report: &Report, format: Format) -> Result<Vec<(String, String)>, CliError> {
    Ok(match format {
        Format::Text => vec![("report.md".into(), report.markdown())],
        Format::Json => {
            let json = serde_json::to_string_pretty(report)
                .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
            vec![("report.json".into(), json)]
        }
        Format::Svg => sweep_charts::pictures(report),
    })
}
