//! The measuring stick of "any maze": generated families of every kind and event count, each
//! original with its three changed versions (goal, a wall, start moved), through the three
//! stages of the pipeline:
//!
//! - `sim`: the learner follows the teacher (as `tth sim`) and every perceived event must equal
//!   the grid's; run on the original and on each changed version;
//! - `abstract`: the paper on the decision-level task of the grids (as `tth paper --env
//!   abstract --maze A.maze --changed B.maze`): imitation converged, bootstrapping converged,
//!   adaptation solved the changed maze, the original still solved; one run per change;
//! - `khepera`: the same four in the simulator (as `tth paper`), from the demonstration the
//!   learner recorded behind the teacher in the original.
//!
//!     cargo run --release --example any_maze -- --json any-maze.json
//!
//! Perception is trained once for `--training-seed` (on other generated families, their family
//! seeds drawn from the training seed's streams, never these) and shared by every run. Each run's own seed is the
//! family's seed. Prints the table by kind and event count, and the failures by stage with
//! their messages.

mod runs;
mod tables;
mod trace;

use clap::Parser;
use indicatif::{ProgressBar, ProgressStyle};
use runs::{Run, family_runs};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use tables::print_tables;
use tth_khepera::env::EnvConfig;
use tth_khepera::paper::KheperaSetup;
use tth_khepera::training::train_senses;
use tth_maze::family::Kind;
use tth_maze::rule::TrialRule;
use tth_rl::Preset;

#[derive(Debug, Parser)]
struct Args {
    /// Kinds of maze (default: all six).
    #[arg(long, value_delimiter = ',')]
    kinds: Vec<String>,
    /// Event counts.
    #[arg(long, value_delimiter = ',', default_values_t = [4, 6, 8, 10, 12, 14, 16])]
    events: Vec<usize>,
    /// Family seeds.
    #[arg(long, value_delimiter = ',', default_values_t = [1, 2, 3, 4, 5])]
    seeds: Vec<u64>,
    /// The seed perception is trained with.
    #[arg(long, default_value_t = 1)]
    training_seed: u64,
    /// Stages to run: sim, abstract, khepera.
    #[arg(long, value_delimiter = ',', default_values_t = ["sim".to_string(), "abstract".to_string(), "khepera".to_string()])]
    stages: Vec<String>,
    /// Families run at the same time.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Writes every run as JSON to this file.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
    /// The learners' parameters: `paper` (the paper's) or `robust`.
    #[arg(long, default_value = "paper", value_parser = parse_preset)]
    preset: Preset,
    /// How a trial ends, on the grid and in the simulator: `paper` (at `stop`, a collision or
    /// the budget) or `no-progress` (not the paper's).
    #[arg(long, default_value = TrialRule::DEFAULT.name(), value_parser = parse_rule)]
    trial_rule: TrialRule,
    /// Traces one pair, KIND,EVENTS,SEED,CHANGE (goal, wall or start), trial for trial on
    /// the grid and in the simulator under the paper's rule, instead of the tables.
    #[arg(long)]
    trace: Option<String>,
}

fn parse_rule(name: &str) -> Result<TrialRule, String> {
    TrialRule::from_name(name)
        .ok_or_else(|| format!("no trial rule `{name}` (paper or no-progress)"))
}

fn parse_preset(name: &str) -> Result<Preset, String> {
    Preset::from_name(name).ok_or_else(|| format!("no preset `{name}` (standard, paper or robust)"))
}

fn main() {
    let args = Args::parse();
    let kinds: Vec<Kind> = if args.kinds.is_empty() {
        Kind::ALL.to_vec()
    } else {
        args.kinds
            .iter()
            .map(|k| Kind::from_name(k).unwrap_or_else(|| panic!("unknown kind {k}")))
            .collect()
    };
    let stages: Vec<&'static str> = ["sim", "abstract", "khepera"]
        .into_iter()
        .filter(|s| args.stages.iter().any(|x| x == s))
        .collect();
    let started = std::time::Instant::now();
    let setup = KheperaSetup {
        env: EnvConfig::for_rule(args.trial_rule),
        ..KheperaSetup::default()
    };
    let needs_senses = stages.iter().any(|s| *s != "abstract") || args.trace.is_some();
    let senses = needs_senses.then(|| train_senses(args.training_seed, &setup.sim));
    if let (Some(spec), Some(senses)) = (&args.trace, &senses) {
        if let Err(e) = trace::trace(spec, senses, &setup, args.preset) {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
        return;
    }
    let mut jobs: Vec<(Kind, usize, u64)> = Vec::new();
    for &k in &kinds {
        for &e in &args.events {
            jobs.extend(args.seeds.iter().map(|&s| (k, e, s)));
        }
    }
    let bar = ProgressBar::new(jobs.len() as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} families {pos}/{len} [{bar:30}] ({elapsed}, {eta} left)",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    let next = AtomicUsize::new(0);
    let done: Mutex<Vec<(usize, Vec<Run>)>> = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..args.jobs.max(1) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&(kind, events, seed)) = jobs.get(i) else {
                        break;
                    };
                    let runs = family_runs(
                        kind,
                        events,
                        seed,
                        &args.stages,
                        senses.as_ref(),
                        &setup,
                        (args.preset, args.trial_rule),
                    );
                    done.lock().expect("no worker panicked").push((i, runs));
                    bar.inc(1);
                }
            });
        }
    });
    bar.finish_and_clear();
    println!(
        "preset: {}, trial rule: {}\n",
        args.preset.name(),
        args.trial_rule.name()
    );
    let mut done = done.into_inner().expect("no worker panicked");
    done.sort_by_key(|(i, _)| *i);
    let runs: Vec<Run> = done.into_iter().flat_map(|(_, r)| r).collect();
    if let Some((_, report)) = &senses {
        println!(
            "perception trained with seed {}: light {:.1} %, turn recall {:.1} % ({} false) on held-out generated mazes\n",
            args.training_seed,
            100.0 * report.light_accuracy,
            100.0 * report.turn_recall,
            report.false_detections
        );
    }
    print_tables(&runs, &stages, args.preset.config().adaptation_max_trials);
    println!(
        "\n({} runs of {} families in {:.0} s)",
        runs.len(),
        jobs.len(),
        started.elapsed().as_secs_f64()
    );
    if let Some(path) = &args.json {
        let text = serde_json::to_string_pretty(&runs).expect("runs serialise");
        std::fs::write(path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}
