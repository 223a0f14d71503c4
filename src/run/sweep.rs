//! `tth sweep`'s work: a plan's folder opened (its records so far read, the plan's growth
//! checked), the runs still to do run across threads into it; shard folders merged; a
//! folder's records read into a report. The substance is in `tth-sweep`.

use crate::error::RunError;
use crate::out_dir::{HeldDir, lock_dir};
use crate::progress::Progress;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use tth_input::Limits;
use tth_sweep::plan::expand::plan_hash;
use tth_sweep::plan::load::load_plan_with;
use tth_sweep::plan::{Plan, RunSpec, expand};
use tth_sweep::report::Report;
use tth_sweep::run::Context;
use tth_sweep::runner::{RunAllError, run_all, select};
use tth_sweep::store::{self, OutDir, PlanMeta, StoreError};

/// A plan's runs to make into a folder: which slice, how many, on how many threads (1 to
/// `tth_sweep::runner::MAX_THREADS`).
#[derive(Debug, Clone)]
pub struct SweepRequest {
    pub plan: PathBuf,
    pub out: PathBuf,
    pub threads: usize,
    /// Slice `i` of `n` (0-based, `i < n`).
    pub shard: Option<(usize, usize)>,
    /// At most this many runs, the first of the slice in plan order.
    pub limit: Option<usize>,
    pub limits: Limits,
}

/// A store error as a run reports it: records of another plan are the user's mistake.
pub fn store_error(e: StoreError) -> RunError {
    match e {
        StoreError::Mismatch(m) => RunError::BadInput(m),
        StoreError::Io(m) => RunError::Failure(m),
    }
}

/// A plan and its folder, opened: the runs of the slice still to do, and the notes of what
/// opening found (a killed run's lock taken over, damaged lines skipped, a torn last line, a
/// plan that grew).
#[derive(Debug)]
pub struct Opened {
    pub plan: Plan,
    pub runs: usize,
    pub hash: String,
    pub dir: OutDir,
    pub todo: Vec<RunSpec>,
    pub slice: usize,
    pub notes: Vec<String>,
}

/// What the sweep did: the folder opened (with its notes), and how many of the runs done now
/// stopped by an error.
#[derive(Debug)]
pub struct SweepOutcome {
    pub opened: Opened,
    pub failed: usize,
}

/// Opens the plan and its folder ([`open_sweep`]), then runs what is still to do
/// ([`run_opened`]); `progress` hears of the families generated ("generating mazes") and of
/// every run finished.
pub fn run_sweep(
    request: &SweepRequest,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<SweepOutcome, RunError> {
    let opened = open_sweep(request, progress)?;
    run_opened(opened, request.threads, progress)
}

/// Loads the plan (`loading` hears of the families generated), holds its folder and reads
/// the records there.
pub fn open_sweep(request: &SweepRequest, loading: &dyn Fn(Progress)) -> Result<Opened, RunError> {
    let counted = |done: usize, total: usize| {
        loading(Progress::new(
            done as u64,
            total as u64,
            "generating mazes: families",
        ))
    };
    let plan = load_plan_with(&request.plan, &request.limits, &counted)
        .map_err(|e| RunError::BadInput(e.to_string()))?;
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
    let HeldDir { lock, note } = lock_dir(&request.out)?;
    let dir = OutDir::open(lock, &meta, &ids).map_err(store_error)?;
    let mut notes: Vec<String> = note.into_iter().collect();
    notes.extend(dir.skipped.iter().chain(&dir.torn).cloned());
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
pub fn run_opened(
    opened: Opened,
    threads: usize,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<SweepOutcome, RunError> {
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
        RunAllError::Threads(why) => RunError::Failure(format!("--threads: {why}")),
        RunAllError::Sink(e) => store_error(e),
    })?;
    Ok(SweepOutcome {
        opened,
        failed: failed.into_inner(),
    })
}

/// Shard folders to join into one.
#[derive(Debug, Clone)]
pub struct MergeRequest {
    pub dirs: Vec<PathBuf>,
    pub out: PathBuf,
}

/// What a merge did: the runs merged, and notes (a killed run's lock taken over, what was
/// left out).
#[derive(Debug)]
pub struct MergeOutcome {
    pub runs: usize,
    pub notes: Vec<String>,
}

/// Joins shard folders into `out`, held while it is written.
pub fn run_merge(request: &MergeRequest) -> Result<MergeOutcome, RunError> {
    let held = lock_dir(&request.out)?;
    let (runs, notes) = store::merge(&request.dirs, &request.out).map_err(store_error)?;
    Ok(MergeOutcome {
        runs,
        notes: held.note.into_iter().chain(notes).collect(),
    })
}

/// A folder of records to report on, and the folder the report goes into.
#[derive(Debug, Clone)]
pub struct ReportRequest {
    pub dir: PathBuf,
    pub out: PathBuf,
}

/// A folder's records as a report, notes (a killed run's lock taken over, damaged lines),
/// and the report's folder, held until the outcome is dropped so that its caller writes the
/// report into it first.
#[derive(Debug)]
pub struct ReportOutcome {
    pub report: Report,
    pub notes: Vec<String>,
    pub lock: HeldDir,
}

/// Reads and checks the folder's records and makes their report.
pub fn run_report(request: &ReportRequest) -> Result<ReportOutcome, RunError> {
    let (dir, out) = (request.dir.as_path(), request.out.as_path());
    let meta = store::read_meta(dir).map_err(store_error)?.ok_or_else(|| {
        RunError::BadInput(format!(
            "{}: no {}: not a sweep's output folder",
            dir.display(),
            store::PLAN
        ))
    })?;
    let found = store::read_records(dir).map_err(store_error)?;
    store::check_records(dir, &meta, &found, None).map_err(store_error)?;
    let report = Report::new(&meta.name, &meta.plan, &found.records);
    let lock = lock_dir(out)?;
    // The lock's note first, as the command has always given them.
    let notes = lock
        .note
        .iter()
        .cloned()
        .chain(found.notes().map(|n| n.to_string()))
        .collect();
    Ok(ReportOutcome {
        report,
        notes,
        lock,
    })
}
