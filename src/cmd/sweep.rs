//! `tth sweep PLAN --out DIR`: a plan of runs across the machine's cores, resumable and
//! shardable; `tth sweep merge DIR... --out DIR` joins shard folders; `tth sweep report DIR`
//! computes the report from the records. The substance is in `tth-sweep`.

use super::CliError;
use crate::fsio::{Files, lock_dir};
use crate::limits::LimitArgs;
use crate::render::sweep_charts;
use clap::{Args, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use tth_sweep::plan::expand;
use tth_sweep::plan::expand::plan_hash;
use tth_sweep::plan::load::load_plan_with;
use tth_sweep::report::Report;
use tth_sweep::run::Context;
use tth_sweep::runner::{MAX_THREADS, RunAllError, run_all, select};
use tth_sweep::store::{self, OutDir, PlanMeta, StoreError};

#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct SweepArgs {
    #[command(subcommand)]
    command: Option<SweepCommand>,
    /// The plan file (TOML).
    #[arg(required = true)]
    plan: Option<PathBuf>,
    /// The output folder: `plan.json` and `runs.jsonl`; rerunning into it skips recorded runs.
    #[arg(long, value_name = "DIR", required = true)]
    out: Option<PathBuf>,
    /// Threads, from 1 to 256 (default: every core).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..=MAX_THREADS as i64))]
    threads: Option<u16>,
    /// Runs only slice I (0-based) of N disjoint slices, e.g. `--shard 0/3`.
    #[arg(long, value_name = "I/N", value_parser = parse_shard)]
    shard: Option<(usize, usize)>,
    /// Runs only the first N runs of the plan (or of the slice), in plan order.
    #[arg(long, value_name = "N")]
    limit: Option<usize>,
    #[command(flatten)]
    limits: LimitArgs,
}

#[derive(Debug, Subcommand)]
enum SweepCommand {
    /// Joins the records of shard folders of one plan into one folder.
    Merge {
        /// The folders to join.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// The merged folder.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
    /// The report of a folder's records: Markdown, JSON and SVG pictures.
    Report {
        /// The folder of records.
        dir: PathBuf,
        /// Where the report goes (default: DIR itself).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
}

fn parse_shard(text: &str) -> Result<(usize, usize), String> {
    let bad = || format!("`{text}` is not I/N with 0 <= I < N (e.g. 0/3)");
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (i.parse().map_err(|_| bad())?, n.parse().map_err(|_| bad())?);
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

fn store_error(e: StoreError) -> CliError {
    match e {
        StoreError::Mismatch(m) => CliError::BadInput(m),
        StoreError::Io(m) => CliError::Failure(m),
    }
}

pub fn run(args: SweepArgs) -> Result<(), CliError> {
    match args.command {
        Some(SweepCommand::Merge { dirs, out }) => merge(&dirs, &out),
        Some(SweepCommand::Report { dir, out }) => report(&dir, out.as_deref().unwrap_or(&dir)),
        None => sweep(
            &args.limits,
            args.plan.as_deref().expect("clap requires it"),
            args.out.as_deref().expect("clap requires it"),
            args.threads.map(usize::from),
            args.shard,
            args.limit,
        ),
    }
}

fn sweep(
    limits: &LimitArgs,
    plan_path: &Path,
    out: &Path,
    threads: Option<usize>,
    shard: Option<(usize, usize)>,
    limit: Option<usize>,
) -> Result<(), CliError> {
    Files::default()
        .read("PLAN", Some(plan_path))
        .write_in(
            "--out",
            Some(out),
            &[store::PLAN.into(), store::RUNS.into()],
        )
        .check()?;
    let plan = load_with_progress(plan_path, &limits.limits())?;
    let runs = expand(&plan);
    let hash = plan_hash(&runs);
    let meta = PlanMeta {
        format: 1,
        plan: hash.clone(),
        name: plan.name.clone(),
        runs: runs.len(),
        shard: shard.map(|(i, n)| [i, n]),
        earlier: Vec::new(),
    };
    let (slice_runs, _) = select(&runs, shard, None, &Default::default());
    let ids = slice_runs.into_iter().map(|r| r.id).collect();
    let dir = OutDir::open(lock_dir(out)?, &meta, &ids).map_err(store_error)?;
    for note in dir.skipped.iter().chain(&dir.torn) {
        note!("{note}");
    }
    if let Some(old) = &dir.grown {
        note!(
            "{}: the plan grew from `{}` (hash {}, {} runs): its {} runs recorded are kept, \
             the others run",
            out.display(),
            old.name,
            old.plan,
            old.runs,
            dir.done.len()
        );
    }
    let (todo, slice) = select(&runs, shard, limit, &dir.done);
    let threads = threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map_or(1, std::num::NonZeroUsize::get)
            .min(MAX_THREADS)
    });
    let bar = ProgressBar::new(todo.len() as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} runs {pos}/{len} [{bar:30}] {elapsed} elapsed, {eta} left",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    let ctx = Context::default();
    let failed = std::sync::atomic::AtomicUsize::new(0);
    let result = run_all(&todo, &hash, &ctx, threads, &|record| {
        if record.error.is_some() {
            failed.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        }
        dir.append(&record)?;
        bar.inc(1);
        Ok::<(), StoreError>(())
    });
    bar.finish_and_clear();
    result.map_err(|e| match e {
        RunAllError::Threads(why) => CliError::Failure(format!("--threads: {why}")),
        RunAllError::Sink(e) => store_error(e),
    })?;
    let failed = failed.into_inner();
    outln!(
        "{}: {} runs done now, {} recorded before, of {slice} in {} (plan `{}`, {} runs, hash \
         {hash}){}",
        out.display(),
        todo.len(),
        slice - todo.len(),
        shard.map_or("the plan".into(), |(i, n)| format!("shard {i}/{n}")),
        plan.name,
        runs.len(),
        if failed > 0 {
            format!("; {failed} runs stopped by an error (recorded; see the report)")
        } else {
            String::new()
        }
    );
    Ok(())
}

/// The plan, with a bar for the generated families once loading has taken a second (a small
/// plan loads in milliseconds and shows none).
fn load_with_progress(
    path: &Path,
    limits: &tth_input::Limits,
) -> Result<tth_sweep::plan::Plan, CliError> {
    let started = std::time::Instant::now();
    let bar: std::cell::OnceCell<ProgressBar> = std::cell::OnceCell::new();
    let progress = |done: usize, total: usize| {
        if bar.get().is_none() && started.elapsed() < std::time::Duration::from_secs(1) {
            return;
        }
        let bar = bar.get_or_init(|| {
            let bar = ProgressBar::new(total as u64);
            bar.set_style(
                ProgressStyle::with_template(
                    "{spinner} generating mazes: families {pos}/{len} [{bar:30}] {elapsed} \
                     elapsed, {eta} left",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            bar
        });
        bar.set_position(done as u64);
    };
    let plan = load_plan_with(path, limits, &progress);
    if let Some(bar) = bar.get() {
        bar.finish_and_clear();
    }
    plan.map_err(|e| CliError::BadInput(e.to_string()))
}

fn merge(dirs: &[PathBuf], out: &Path) -> Result<(), CliError> {
    let _lock = lock_dir(out)?;
    let (n, notes) = store::merge(dirs, out).map_err(store_error)?;
    for note in notes {
        note!("{note}");
    }
    outln!("{}: {n} runs from {} folders", out.display(), dirs.len());
    Ok(())
}

fn report(dir: &Path, out: &Path) -> Result<(), CliError> {
    let meta = store::read_meta(dir).map_err(store_error)?.ok_or_else(|| {
        CliError::BadInput(format!(
            "{}: no {}: not a sweep's output folder",
            dir.display(),
            store::PLAN
        ))
    })?;
    let found = store::read_records(dir).map_err(store_error)?;
    store::check_records(dir, &meta, &found, None).map_err(store_error)?;
    for note in found.notes() {
        note!("{note}");
    }
    let report = Report::new(&meta.name, &meta.plan, &found.records);
    let _lock = lock_dir(out)?;
    let write = |name: &str, text: &str| {
        store::write_atomic(&out.join(name), text.as_bytes()).map_err(store_error)
    };
    let markdown = report.markdown();
    write("report.md", &markdown)?;
    write(
        "report.json",
        &serde_json::to_string_pretty(&report).expect("a report serialises"),
    )?;
    for (name, svg) in sweep_charts::pictures(&report) {
        write(&name, &svg)?;
    }
    out!("{markdown}");
    Ok(())
}
