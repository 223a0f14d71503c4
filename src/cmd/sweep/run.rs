//! `tth sweep`'s work: a plan's folder opened (its records so far read, the plan's growth
//! checked), the runs still to do run across threads into it; shard folders merged; a
//! folder's records read into a report. The substance is in `tth-sweep`.

use super::request::RunRequest;
use crate::cmd::CliError;
use crate::out_dir::lock_dir;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use tth::Progress;
use tth_core::DirLock;
use tth_sweep::plan::expand::plan_hash;
use tth_sweep::plan::load::load_plan_with;
use tth_sweep::plan::{Plan, RunSpec, expand};
use tth_sweep::report::Report;
use tth_sweep::run::Context;
use tth_sweep::runner::{RunAllError, run_all, select};
use tth_sweep::store::{self, OutDir, PlanMeta, StoreError};

/// A store error as the binary reports it: records of another plan are the user's mistake.
pub fn store_error(e: StoreError) -> CliError {
    match e {
        StoreError::Mismatch(m) => CliError::BadInput(m),
        StoreError::Io(m) => CliError::Failure(m),
    }
}

/// A plan and its folder, opened: the runs of the slice still to do, and what opening found
/// (damaged lines skipped, a torn last line, a plan that grew).
pub struct Opened {
    pub plan: Plan,
    pub runs: usize,
    pub hash: String,
    pub dir: OutDir,
    pub todo: Vec<RunSpec>,
    pub slice: usize,
    pub notes: Vec<String>,
}

/// What the sweep did: runs done now, and how many of them stopped by an error.
pub struct SweepOutcome {
    pub opened: Opened,
    pub failed: usize,
}

/// Loads the plan (`loading` hears of the families generated), holds its folder and reads
/// the records there.
pub fn open_sweep(
    request: &RunRequest,
    loading: &dyn Fn(usize, usize),
) -> Result<Opened, CliError> {
    let plan = load_plan_with(&request.plan, &request.limits, loading)
        .map_err(|e| CliError::BadInput(e.to_string()))?;
    let runs = expand(&plan);
    let hash = plan_hash(&runs);
    let meta = PlanMeta {
        format: 1,
        plan: hash.clone(),
        name: plan.name.clone(),
        runs: runs.len(),
        shard: request.shard.map(|(i, n)| [i, n]),
        earlier: Vec::new(),
    };
    let (slice_runs, _) = select(&runs, request.shard, None, &Default::default());
    let ids = slice_runs.into_iter().map(|r| r.id).collect();
    let dir = OutDir::open(lock_dir(&request.out)?, &meta, &ids).map_err(store_error)?;
    let mut notes: Vec<String> = dir.skipped.iter().chain(&dir.torn).cloned().collect();
    if let Some(old) = &dir.grown {
        notes.push(format!(
            "{}: the plan grew from `{}` (hash {}, {} runs): its {} runs recorded are kept, \
             the others run",
            request.out.display(),
            old.name,
            old.plan,
            old.runs,
            dir.done.len()
        ));
    }
    let (todo, slice) = select(&runs, request.shard, request.limit, &dir.done);
    Ok(Opened {
        plan,
        runs: runs.len(),
        hash,
        dir,
        todo,
        slice,
        notes,
    })
}

/// Runs what is still to do, each record appended as it comes; `progress` hears of every
/// run finished (from the worker threads).
pub fn run_sweep(
    opened: Opened,
    threads: usize,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<SweepOutcome, CliError> {
    let ctx = Context::default();
    let failed = AtomicUsize::new(0);
    let finished = AtomicUsize::new(0);
    let total = opened.todo.len() as u64;
    let result = run_all(&opened.todo, &opened.hash, &ctx, threads, &|record| {
        if record.error.is_some() {
            failed.fetch_add(1, Ordering::Relaxed);
        }
        opened.dir.append(&record)?;
        let done = finished.fetch_add(1, Ordering::Relaxed) as u64 + 1;
        progress(Progress::new(done, total, ""));
        Ok::<(), StoreError>(())
    });
    result.map_err(|e| match e {
        RunAllError::Threads(why) => CliError::Failure(format!("--threads: {why}")),
        RunAllError::Sink(e) => store_error(e),
    })?;
    Ok(SweepOutcome {
        opened,
        failed: failed.into_inner(),
    })
}

/// Joins shard folders into `out`: the runs merged and notes on what was left out.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<(usize, Vec<String>), CliError> {
    let _lock = lock_dir(out)?;
    store::merge(dirs, out).map_err(store_error)
}

/// A folder's records as a report, with notes on damaged lines, and the report's folder
/// held until it is written.
pub fn report(dir: &Path, out: &Path) -> Result<(Report, Vec<String>, DirLock), CliError> {
    let meta = store::read_meta(dir).map_err(store_error)?.ok_or_else(|| {
        CliError::BadInput(format!(
            "{}: no {}: not a sweep's output folder",
            dir.display(),
            store::PLAN
        ))
    })?;
    let found = store::read_records(dir).map_err(store_error)?;
    store::check_records(dir, &meta, &found, None).map_err(store_error)?;
    let notes = found.notes().map(|n| n.to_string()).collect();
    let report = Report::new(&meta.name, &meta.plan, &found.records);
    let lock = lock_dir(out)?;
    Ok((report, notes, lock))
}
