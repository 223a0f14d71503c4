//! `tth sweep PLAN --out DIR`: a plan of runs across the machine's cores, resumable and
//! shardable; `tth sweep merge DIR... --out DIR` joins shard folders; `tth sweep report DIR`
//! computes the report from the records. The flags make a [`request::SweepRequest`]; [`run`](mod@run)
//! does the work (the substance is in `tth-sweep`); [`render`] shows it.

mod render;
mod request;
mod run;

pub use request::SweepArgs;

use crate::bar::Bar;
use crate::cmd::{CliError, Format};
use request::{RunRequest, SweepRequest};
use std::cell::OnceCell;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use tth::Progress;
use tth_sweep::store;

pub fn run(args: SweepArgs) -> Result<(), CliError> {
    match SweepRequest::new(args)? {
        SweepRequest::Run(request) => sweep(&request),
        SweepRequest::Merge { dirs, out } => merge(&dirs, &out),
        SweepRequest::Report { dir, out } => report(&dir, &out),
    }
}

fn sweep(request: &RunRequest) -> Result<(), CliError> {
    let opened = open_with_progress(request)?;
    for note in &opened.notes {
        note!("{note}");
    }
    let bar = Bar::new(
        "{spinner} runs {pos}/{len} [{bar:30}] {elapsed} elapsed, {eta} left",
        false,
    );
    bar.show(Progress::new(0, opened.todo.len() as u64, ""));
    let outcome = run::run_sweep(opened, request.threads, &|p| bar.show(p));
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
fn open_with_progress(request: &RunRequest) -> Result<run::Opened, CliError> {
    let started = Instant::now();
    let bar: OnceCell<Bar> = OnceCell::new();
    let loading = |done: usize, total: usize| {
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
        bar.show(Progress::new(done as u64, total as u64, ""));
    };
    let opened = run::open_sweep(request, &loading);
    drop(bar);
    opened
}

fn merge(dirs: &[PathBuf], out: &Path) -> Result<(), CliError> {
    let (n, notes) = run::merge(dirs, out)?;
    for note in notes {
        note!("{note}");
    }
    out!("{}", render::merge_text(out, n, dirs.len()));
    Ok(())
}

fn report(dir: &Path, out: &Path) -> Result<(), CliError> {
    let (report, notes, _lock) = run::report(dir, out)?;
    for note in notes {
        note!("{note}");
    }
    let mut markdown = String::new();
    for format in [Format::Text, Format::Json, Format::Svg] {
        for (name, text) in render::render_report(&report, format)? {
            store::write_atomic(&out.join(&name), text.as_bytes()).map_err(run::store_error)?;
            if format == Format::Text {
                markdown = text;
            }
        }
    }
    out!("{markdown}");
    Ok(())
}
