//! `tth paper`: the paper's three phases (imitation, bootstrapping by Q-learning, continual
//! adaptation to a changed task), printed as the paper's tables (Figs. 2, 3 and 6).
//!
//! `--env abstract` runs them on the decision-level path tasks: task files
//! (`data/tasks/*.json`) or maze grids reduced to their optimal path's events, the paper's
//! Fig. 1 and Fig. 5 tasks by default; `--env khepera` needs the simulator. The flags make a
//! [`request::PaperRequest`]; [`abstract_run::run_abstract`] or [`khepera::run_khepera`] does
//! the work; [`render`] shows it.

mod abstract_run;
mod added;
mod inputs;
mod khepera;
mod render;
mod request;
mod sensed;

pub use request::PaperArgs;

use crate::bar::Bar;
use crate::cmd::CliError;
use request::{EnvKind, PaperRequest, REPORTS};
use std::path::Path;
use std::time::Instant;
use tth::fsio::write_atomic;
use tth_rl::report::PaperReport;

/// The seed of a new run when none is given.
const DEFAULT_SEED: u64 = 1;

pub fn run(args: PaperArgs) -> Result<(), CliError> {
    let request = PaperRequest::new(args)?;
    match request.env {
        EnvKind::Khepera => khepera(&request),
        EnvKind::Abstract => abstract_paper(&request),
    }
}

fn abstract_paper(request: &PaperRequest) -> Result<(), CliError> {
    if let Some(action) = request.add_action {
        let outcome = added::run_added_action(request, action)?;
        let (text, json) = (render::added_text(&outcome), render::added_json(&outcome)?);
        publish(request, &outcome.run.report, &text, &json)?;
        drop(outcome.lock);
        return Ok(());
    }
    if let Some(sense) = request.add_sense {
        return sensed::run_and_publish(request, sense);
    }
    let outcome = abstract_run::run_abstract(request)?;
    let (text, json) = (
        render::abstract_text(&outcome),
        render::abstract_json(&outcome)?,
    );
    publish(request, &outcome.report, &text, &json)?;
    // The output directory stays held until its files are written.
    drop(outcome.lock);
    Ok(())
}

/// An abstract run's note on the unit cap, its report and tables into `--out` and `--json`,
/// and its text on standard output.
fn publish(
    request: &PaperRequest,
    report: &PaperReport,
    text: &str,
    json: &str,
) -> Result<(), CliError> {
    if let Some(note) = render::unit_cap_note(report, request.limits.max_units) {
        note!("{note}");
    }
    if let Some(dir) = &request.out {
        write_reports(dir, json, text)?;
    }
    if let Some(path) = &request.json {
        write_atomic(path, json.as_bytes())?;
    }
    out!("{text}");
    Ok(())
}

fn khepera(request: &PaperRequest) -> Result<(), CliError> {
    if let Some(sense) = request.add_sense {
        return sensed::run_and_publish(request, sense);
    }
    let started = Instant::now();
    let bar = Bar::new(
        "{spinner} phase {pos}/{len} [{bar:20}] {msg} ({elapsed})",
        true,
    );
    let outcome = khepera::run_khepera(request, &mut |p| bar.show(p))?;
    drop(bar);
    if let Some(note) = render::unit_cap_note(&outcome.report, request.limits.max_units) {
        note!("{note}");
    }
    let text = render::khepera_text(&outcome);
    let json = render::khepera_json(&outcome)?;
    if let Some(dir) = &outcome.dir {
        write_reports(dir, &json, &text)?;
        for (name, svg) in render::khepera_pictures(&outcome)? {
            write_atomic(&dir.join(name), svg.as_bytes())?;
        }
    }
    if let Some(path) = &request.json {
        write_atomic(path, json.as_bytes())?;
    }
    out!("{text}");
    outln!("\n(took {:.1} s)", started.elapsed().as_secs_f64());
    drop(outcome.lock);
    Ok(())
}

/// The report and the tables, into the run's directory.
fn write_reports(dir: &Path, json: &str, text: &str) -> Result<(), CliError> {
    let [report, tables] = REPORTS;
    write_atomic(&dir.join(report), json.as_bytes())?;
    write_atomic(&dir.join(tables), text.as_bytes())
}
