//! The flags of `tth sweep` (a plan, `merge`, `report`) and the request they make.

use crate::cmd::CliError;
use crate::limits::FileLimitArgs;
use clap::{Args, Subcommand};
use std::path::PathBuf;
use tth::fsio::Files;
use tth::run::sweep::{MergeRequest, ReportRequest, SweepRequest};
use tth_sweep::runner::MAX_THREADS;
use tth_sweep::store;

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
    limits: FileLimitArgs,
    /// Not taken here (refused with the reason): a run's unit cap is part of the run, so a
    /// plan sets it in its learners' growth tables.
    #[arg(long, value_name = "N", hide = true)]
    max_units: Option<String>,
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

/// Why `tth sweep` does not take `--max-units`: a cap from the command line would change the
/// runs without changing their ids (a run id hashes the plan's learner, growth settings and
/// all), so a folder resumed or merged under another cap would mix runs as if they were one,
/// and a report could not tell them apart. The plan's own cap is in the id, and each stage's
/// record says how many units it refused (`refused_growth`).
const MAX_UNITS_REFUSED: &str = "tth sweep takes no --max-units: a run's unit cap is part of \
     the run (its id), so set it in the plan, in a learner's `[learners.phases.network.growth]` \
     and `[learners.phases.utilities_growth]` tables (`max_units = N`); the records say what \
     a cap refused (`refused_growth`)";

fn parse_shard(text: &str) -> Result<(usize, usize), String> {
    let bad = || format!("`{text}` is not I/N with 0 <= I < N (e.g. 0/3)");
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (i.parse().map_err(|_| bad())?, n.parse().map_err(|_| bad())?);
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

/// What `tth sweep` is asked to do.
#[derive(Debug)]
pub enum Request {
    Run(SweepRequest),
    Merge(MergeRequest),
    Report(ReportRequest),
}

impl Request {
    /// The request of the flags; a plan's files checked (its folder's records are not the
    /// plan).
    pub fn new(args: SweepArgs) -> Result<Self, CliError> {
        Ok(match args.command {
            Some(SweepCommand::Merge { dirs, out }) => Request::Merge(MergeRequest { dirs, out }),
            Some(SweepCommand::Report { dir, out }) => Request::Report(ReportRequest {
                out: out.unwrap_or_else(|| dir.clone()),
                dir,
            }),
            None => {
                if args.max_units.is_some() {
                    return Err(CliError::BadInput(MAX_UNITS_REFUSED.into()));
                }
                let request = SweepRequest {
                    plan: args.plan.expect("clap requires it"),
                    out: args.out.expect("clap requires it"),
                    threads: args.threads.map_or_else(every_core, usize::from),
                    shard: args.shard,
                    limit: args.limit,
                    limits: args.limits.limits(),
                };
                Files::default()
                    .read("PLAN", Some(&request.plan))
                    .write_in(
                        "--out",
                        Some(&request.out),
                        &[store::PLAN.into(), store::RUNS.into()],
                    )
                    .check()?;
                Request::Run(request)
            }
        })
    }
}

fn every_core() -> usize {
    std::thread::available_parallelism()
        .map_or(1, std::num::NonZeroUsize::get)
        .min(MAX_THREADS)
}
