//! `tth bench-rl`: the hidden-state benchmarks (McCallum's cheese maze, Bakker's T-maze, the
//! Tiger problem), several seeded runs of the TTH Q-learner and of the windowed tabular
//! baseline (windows 1 to 3) in one run: environment steps until each greedy policy is
//! optimal, tested exactly after every trial.

use super::CliError;
use crate::fsio::write_atomic;
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;
use tth_hidden::report::{BenchReport, LearnerReport};
use tth_hidden::task::TIGER_DEPTH;
use tth_hidden::tmaze;
use tth_hidden::{LearnerSpec, Task, run::run_with};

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
    super::check_seed_range(args.seed, args.runs)?;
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

fn print_learner(report: &LearnerReport, budget: u64) {
    outln!("\n{}", report.learner);
    outln!(
        "  {:>6} {:>7} {:>9} {:>7} {:>6} {:>7}",
        "seed",
        "optimal",
        "steps",
        "trials",
        "units",
        "height"
    );
    for r in &report.runs {
        outln!(
            "  {:>6} {:>7} {:>9} {:>7} {:>6} {:>7}{}",
            r.seed,
            if r.solved { "yes" } else { "no" },
            r.steps,
            r.trials,
            r.units,
            r.height,
            r.failure
                .as_ref()
                .map_or(String::new(), |f| format!("  failed: {f}"))
        );
    }
    let s = &report.summary;
    outln!(
        "  {}/{} optimal; steps: median {}; units: median {} ({}-{})",
        s.solved_runs,
        s.runs,
        s.steps_cell(budget),
        s.median_units,
        s.min_units,
        s.max_units
    );
}

pub fn run(args: BenchRlArgs) -> Result<(), CliError> {
    let task = task(&args)?;
    let budget = args.budget.unwrap_or_else(|| task.budget());
    let oracle = task
        .oracle()
        .map_err(|e| CliError::Failure(format!("{}: the exact optimum: {e}", task.name())))?;
    let learners: Vec<LearnerSpec> = std::iter::once(LearnerSpec::tth_for(&task))
        .chain((1..=3).map(|k| LearnerSpec::windowed_for(&task, k)))
        .collect();
    let bar = ProgressBar::new(args.runs * learners.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} runs  {msg}").expect("a valid template"),
    );
    let mut reports = Vec::new();
    for spec in learners {
        let mut runs = Vec::new();
        for seed in args.seed..=args.seed + (args.runs - 1) {
            bar.set_message(format!("{}, seed {seed}", spec.name()));
            let record = run_with(&task, &oracle, &spec, seed, budget).map_err(|e| {
                CliError::Failure(format!(
                    "{}, {}, seed {seed}: {e}",
                    task.name(),
                    spec.name()
                ))
            })?;
            bar.inc(1);
            runs.push(record);
        }
        reports.push(LearnerReport::new(spec, runs));
    }
    bar.finish_and_clear();
    let report = BenchReport {
        task,
        name: task.name(),
        gamma: task.gamma(),
        optimum: oracle.value(),
        budget,
        learners: reports,
    };
    outln!(
        "{}: gamma {}, optimal value {:.6}; environment steps until the greedy policy is optimal \
         (at most {budget} a run)",
        report.name,
        report.gamma,
        report.optimum
    );
    for l in &report.learners {
        print_learner(l, budget);
    }
    if let Some(path) = &args.json {
        let text = serde_json::to_string_pretty(&report)
            .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
        write_atomic(path, text.as_bytes())?;
    }
    let failed: Vec<String> = report
        .learners
        .iter()
        .flat_map(|l| {
            l.runs.iter().filter_map(move |r| {
                r.failure
                    .as_ref()
                    .map(|f| format!("{}, seed {}: {f}", l.learner, r.seed))
            })
        })
        .collect();
    if !failed.is_empty() {
        return Err(CliError::Failure(format!(
            "learning diverged in {} runs (reported above): {}",
            failed.len(),
            failed.join("; ")
        )));
    }
    Ok(())
}
