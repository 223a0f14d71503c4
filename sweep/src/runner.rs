//! Running a plan's runs across the machine's cores: which runs this invocation does (its
//! shard, its limit, those not yet recorded), and the runs themselves on a rayon pool, each
//! record handed to the caller (who appends it) as soon as the run ends.

use crate::plan::{RunSpec, expand::shard};
use crate::record::RunRecord;
use crate::run::{Context, run};
use rayon::prelude::*;
use std::collections::HashSet;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

/// The runs this invocation is to do: slice `shard` = `(i, n)` of the plan (all of it if
/// none), its first `limit` runs in plan order, less those already `done`. Also returns the
/// size of the limited slice.
pub fn select(
    runs: &[RunSpec],
    slice: Option<(usize, usize)>,
    limit: Option<usize>,
    done: &HashSet<String>,
) -> (Vec<RunSpec>, usize) {
    let mut mine = match slice {
        Some((i, n)) => shard(runs, i, n),
        None => runs.to_vec(),
    };
    if let Some(limit) = limit {
        mine.truncate(limit);
    }
    let total = mine.len();
    mine.retain(|r| !done.contains(&r.id));
    (mine, total)
}

/// The most threads a sweep may ask for: each run is single-threaded, so threads past the
/// cores only share them, and every thread reserves its stack (thousands of them exhaust a
/// limited address space).
pub const MAX_THREADS: usize = 256;

/// Why [`run_all`] stopped.
#[derive(Debug)]
pub enum RunAllError<E> {
    /// The threads could not be started (too many asked for, or the system refused).
    Threads(String),
    /// The sink's first error.
    Sink(E),
}

/// Runs `todo` on `threads` threads (1 to [`MAX_THREADS`]); `sink` gets each record as its
/// run ends (from any thread). After the first error of `sink` no new run starts, and that
/// error is returned.
pub fn run_all<E: Send>(
    todo: &[RunSpec],
    plan_hash: &str,
    ctx: &Context,
    threads: usize,
    sink: &(dyn Fn(RunRecord) -> Result<(), E> + Sync),
) -> Result<(), RunAllError<E>> {
    if !(1..=MAX_THREADS).contains(&threads) {
        return Err(RunAllError::Threads(format!(
            "{threads} threads: a sweep takes from 1 to {MAX_THREADS}"
        )));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| RunAllError::Threads(format!("cannot start {threads} threads: {e}")))?;
    let stop = AtomicBool::new(false);
    let first_error: Mutex<Option<E>> = Mutex::new(None);
    pool.install(|| {
        // One run per task, taken in plan order as threads come free.
        todo.par_iter().with_max_len(1).for_each(|spec| {
            if stop.load(Ordering::Relaxed) {
                return;
            }
            let record = run(spec, plan_hash, ctx);
            if let Err(e) = sink(record) {
                stop.store(true, Ordering::Relaxed);
                first_error
                    .lock()
                    .unwrap_or_else(|p| p.into_inner())
                    .get_or_insert(e);
            }
        });
    });
    match first_error.into_inner().unwrap_or_else(|p| p.into_inner()) {
        Some(e) => Err(RunAllError::Sink(e)),
        None => Ok(()),
    }
}

/// Every run of the plan file at `path` on `threads` threads, in memory (no output folder),
/// and the report of their records: what the examples that became plans print.
pub fn report_of_plan(
    path: &std::path::Path,
    threads: usize,
) -> Result<crate::report::Report, String> {
    let threads = threads.clamp(1, MAX_THREADS);
    let plan =
        crate::plan::load_plan(path, &tth_input::Limits::DEFAULT).map_err(|e| e.to_string())?;
    let runs = crate::plan::expand(&plan);
    let hash = crate::plan::expand::plan_hash(&runs);
    let records = Mutex::new(Vec::new());
    run_all(&runs, &hash, &Context::default(), threads, &|r| {
        records.lock().unwrap_or_else(|p| p.into_inner()).push(r);
        Ok::<(), ()>(())
    })
    .map_err(|e| match e {
        RunAllError::Threads(why) => why,
        RunAllError::Sink(()) => "a run could not be recorded".to_string(),
    })?;
    let mut records = records.into_inner().unwrap_or_else(|p| p.into_inner());
    records.sort_by_key(|r| runs.iter().position(|s| s.id == r.id));
    Ok(crate::report::Report::new(&plan.name, &hash, &records))
}
