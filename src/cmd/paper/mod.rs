//! `tth paper`: the paper's three phases (imitation, bootstrapping by Q-learning, continual
//! adaptation to a changed task), printed as the paper's tables (Figs. 2, 3 and 6).
//!
//! `--env abstract` runs them on the decision-level path tasks: task files
//! (`data/tasks/*.json`) or maze grids reduced to their optimal path's events, the paper's
//! Fig. 1 and Fig. 5 tasks by default; `--env khepera` needs the simulator. The flags make a
//! [`tth::run::paper::PaperRequest`] (`request.rs`); the library's [`run_paper`] does the
//! work; [`render`] shows it.

mod render;
mod request;

pub use request::PaperArgs;

use crate::bar::Bar;
use crate::cmd::CliError;
use request::REPORTS;
use std::path::Path;
use std::time::Instant;
use tth::fsio::write_atomic;
use tth::run::paper::{EnvKind, Finished, run_paper};

pub fn run(args: PaperArgs) -> Result<(), CliError> {
    let (request, json) = request::request(args)?;
    let started = Instant::now();
    // The simulated run takes minutes; the abstract one, and the simulated one with a sense
    // added (about a second, no phases reported), show no bar.
    let simulated = request.env == EnvKind::Khepera && request.add_sense.is_none();
    let bar = simulated.then(|| {
        Bar::new(
            "{spinner} phase {pos}/{len} [{bar:20}] {msg} ({elapsed})",
            true,
        )
    });
    let outcome = run_paper(&request, &mut |p| {
        if let Some(bar) = &bar {
            bar.show(p);
        }
    });
    drop(bar);
    let outcome = outcome?;
    for note in &outcome.notes {
        note!("{note}");
    }
    let text = render::paper_text(&outcome.run);
    let report = render::paper_json(&outcome.run)?;
    if let Some(dir) = out_dir(&outcome.run, request.out.as_deref()) {
        write_reports(dir, &report, &text)?;
        if let Finished::Khepera(o) = &outcome.run {
            for (name, svg) in render::khepera_pictures(o)? {
                write_atomic(&dir.join(name), svg.as_bytes())?;
            }
        }
    }
    if let Some(path) = &json {
        write_atomic(path, report.as_bytes())?;
    }
    out!("{text}");
    if let Finished::Khepera(_) = &outcome.run {
        outln!("\n(took {:.1} s)", started.elapsed().as_secs_f64());
    }
    // The output directory stays held until its files are written.
    drop(outcome);
    Ok(())
}

/// The directory the reports go into: `--out`, or the simulated run's own (the one it
/// resumed).
fn out_dir<'a>(run: &'a Finished, out: Option<&'a Path>) -> Option<&'a Path> {
    match run {
        Finished::Khepera(o) => o.dir.as_deref(),
        _ => out,
    }
}

/// The report and the tables, into the run's directory.
fn write_reports(dir: &Path, json: &str, text: &str) -> Result<(), CliError> {
    let [report, tables] = REPORTS;
    write_atomic(&dir.join(report), json.as_bytes())?;
    write_atomic(&dir.join(tables), text.as_bytes())
}
