//! `tth sweep PLAN --out DIR`: a plan of runs across the machine's cores, resumable and
//! shardable; `tth sweep merge DIR... --out DIR` joins shard folders; `tth sweep report DIR`
//! computes the report from the records. The flags make a request (`request.rs`); the
//! library's [`tth::run::sweep`] does the work (the substance is in `tth-sweep`); [`render`]
//! shows it.

mod render;
mod request;

pub use request::SweepArgs;

use crate::bar::Bar;
use crate::cmd::{CliError, Format};
use request::Request;
use std::cell::OnceCell;
use std::time::{Duration, Instant};
use tth::Progress;
use tth::run::sweep::{
    self as run, MergeRequest, Opened, ReportRequest, SweepRequest, run_merge, run_report,
};
use tth_sweep::store;

pub fn run(args: SweepArgs) -> Result<(), CliError> {
    match Request::new(args)? {
        Request::Run(request) => sweep(&request),
        Request::Merge(request) => merge(&request),
        Request::Report(request) => report(&request),
    }
}

fn sweep(request: &SweepRequest) -> Result<(), CliError> {
    let opened = open_with_progress(request)?;
    // The notes of opening come before the runs, which may take hours.
    for note in &opened.notes {
        note!("{note}");
    }
    let bar = Bar::new(
        "{spinner} runs {pos}/{len} [{bar:30}] {elapsed} elapsed, {eta} left",
        false,
    );
    bar.show(Progress::new(0, opened.todo.len() as u64, ""));
    let outcome = run::run_opened(opened, request.threads, &|p| bar.show(p));
    drop(bar);
    let outcome = outcome?;
    out!(
        "{}",
        render::sweep_text(&outcome, &request.out, request.shard)
    );
    Ok(())
}

/// Opens the plan, with a bar for the generated families once loading has taken a second (a
/// small plan loads in milliseconds and shows none).
fn open_with_progress(request: &SweepRequest) -> Result<Opened, CliError> {
    let started = Instant::now();
    let bar: OnceCell<Bar> = OnceCell::new();
    let loading = |p: Progress| {
        if bar.get().is_none() && started.elapsed() < Duration::from_secs(1) {
            return;
        }
        let bar = bar.get_or_init(|| {
            Bar::new(
                "{spinner} generating mazes: families {pos}/{len} [{bar:30}] {elapsed} \
                 elapsed, {eta} left",
                false,
            )
        });
        bar.show(Progress::new(p.done, p.total, ""));
    };
    let opened = run::open_sweep(request, &loading);
    drop(bar);
    opened
}

fn merge(request: &MergeRequest) -> Result<(), CliError> {
    let outcome = run_merge(request)?;
    for note in &outcome.notes {
        note!("{note}");
    }
    out!(
        "{}",
        render::merge_text(&request.out, outcome.runs, request.dirs.len())
    );
    Ok(())
}

fn report(request: &ReportRequest) -> Result<(), CliError> {
    let outcome = run_report(request)?;
    for note in &outcome.notes {
        note!("{note}");
    }
    let mut markdown = String::new();
    for format in [Format::Text, Format::Json, Format::Svg] {
        for (name, text) in render::render_report(&outcome.report, format)? {
            store::write_atomic(&request.out.join(&name), text.as_bytes())
                .map_err(run::store_error)?;
            if format == Format::Text {
                markdown = text;
            }
        }
    }
    out!("{markdown}");
    // The report's folder stays held until its files are written.
    drop(outcome);
    Ok(())
}
