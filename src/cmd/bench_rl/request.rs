//! The flags of `tth bench-rl` and the request they make.

use crate::cmd::CliError;
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use tth::run::bench_rl::BenchRequest;
use tth_hidden::Task;
use tth_hidden::task::TIGER_DEPTH;
use tth_hidden::tmaze;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TaskName {
    /// McCallum's cheese maze (11 cells, 7 observations, 10 start cells).
    Cheese,
    /// Bakker's T-maze (give the corridor's length with --length).
    Tmaze,
    /// The Tiger problem (checked over the histories of at most --depth listens).
    Tiger,
}

#[derive(Debug, Args)]
pub struct BenchRlArgs {
    /// The benchmark.
    #[arg(value_enum)]
    task: TaskName,
    /// Moves from the T-maze's start to its junction.
    #[arg(long)]
    length: Option<usize>,
    /// Listens up to which the Tiger problem's greedy policy is checked.
    #[arg(long)]
    depth: Option<usize>,
    /// Runs per learner, with seeds seed, seed+1, ...
    #[arg(long, default_value_t = 10)]
    runs: u64,
    /// The first run's seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Environment steps a run may spend (default: the task's).
    #[arg(long)]
    budget: Option<u64>,
    /// Write the report as JSON to this file.
    #[arg(long)]
    json: Option<PathBuf>,
}

/// The most runs per learner (each a full learning run; a million take days).
const MAX_RUNS: u64 = 1_000_000;

/// The benchmark the flags name, every flag checked against it.
fn task(args: &BenchRlArgs) -> Result<Task, CliError> {
    let bad = |m: &str| Err(CliError::BadInput(m.into()));
    if args.length.is_some() && args.task != TaskName::Tmaze {
        return bad("--length: only the T-maze has a length");
    }
    if args.depth.is_some() && args.task != TaskName::Tiger {
        return bad("--depth: only the Tiger problem has a depth");
    }
    if !(1..=MAX_RUNS).contains(&args.runs) {
        return Err(CliError::BadInput(format!(
            "--runs: must be from 1 to {MAX_RUNS}, not {}",
            args.runs
        )));
    }
    crate::cmd::check_seed_range(args.seed, args.runs)?;
    if args.budget == Some(0) {
        return bad("--budget: must be at least 1");
    }
    Ok(match args.task {
        TaskName::Cheese => Task::Cheese,
        TaskName::Tiger => Task::Tiger {
            depth: args.depth.unwrap_or(TIGER_DEPTH),
        },
        TaskName::Tmaze => {
            let Some(length) = args.length else {
                return bad("--length N: the T-maze needs a length");
            };
            if tmaze::TMaze::new(length).is_none() {
                return Err(CliError::BadInput(format!(
                    "--length {length}: must be between 1 and {}",
                    tmaze::MAX_LENGTH
                )));
            }
            Task::TMaze { length }
        }
    })
}

/// The request of the flags, every flag checked against the benchmark, and where the JSON
/// goes.
pub fn request(args: BenchRlArgs) -> Result<(BenchRequest, Option<PathBuf>), CliError> {
    let task = task(&args)?;
    let request = BenchRequest {
        budget: args.budget.unwrap_or_else(|| task.budget()),
        task,
        seed: args.seed,
        runs: args.runs,
    };
    Ok((request, args.json))
}
