//! The paper on the default mazes for every continual learner of a plan: each learner's
//! `phases` (its `max_trials` as the adaptation budget) run in the simulator under the
//! paper's trial rule, the built-in senses, run seeds 1-10, so that the plan that measures
//! the generated pairs (`tth sweep`) also names what is measured on Figs. 2, 3 and 6.
//! Per learner: Fig. 2 (epochs, units), Fig. 3 (trials, units, the largest distance from
//! `0.91^(T-t)`), Fig. 6 (the seeds at the paper's eight decisions within 0.01 of its table
//! with no new unit; units, decisions, the largest distance from the table, trials), and the
//! seeds that still solve Fig. 1.
//!
//!     cargo run --release --example one_default                        # plans/one_default.toml
//!     cargo run --release --example one_default -- PLAN.toml [LEARNER ...]

use std::path::PathBuf;
use tth::khepera_run::{FIG1_MAZE, FIG5_MAZE};
use tth_khepera::env::EnvConfig;
use tth_khepera::paper::{KheperaSetup, MazeText, PaperRun};
use tth_khepera::senses::SavedSenses;
use tth_khepera::training::BUILT_IN_SEED_1;
use tth_rl::PhasesConfig;
use tth_rl::rollout::deviation;
use tth_sweep::learner::Method;
use tth_sweep::plan::load_plan;

const FIG6: [f64; 8] = [0.52, 0.57, 0.62, 0.69, 0.75, 0.83, 0.91, 1.00];
const SEEDS: std::ops::RangeInclusive<u64> = 1..=10;

/// One seed's figures.
#[derive(Debug, Default)]
struct Seed {
    epochs: usize,
    imitation_units: usize,
    boot_trials: Option<usize>,
    boot_units: usize,
    boot_off: f64,
    adapt_trials: Option<usize>,
    adapt_units: usize,
    adapt_decisions: usize,
    /// The largest distance from Fig. 6's table (infinite at another length).
    adapt_off: f64,
    fig6: bool,
    original_solved: bool,
}

fn run_seed(config: &PhasesConfig, setup: &KheperaSetup, seed: u64) -> Result<Seed, String> {
    let saved = SavedSenses::from_json(BUILT_IN_SEED_1).map_err(|e| e.to_string())?;
    let run = PaperRun::with_senses(
        MazeText::new("fig1", FIG1_MAZE),
        MazeText::new("fig5", FIG5_MAZE),
        setup,
        config.clone(),
        saved,
        seed,
    )
    .and_then(|r| r.finish(setup))
    .map_err(|e| e.to_string())?;
    let o = run.run.outcome().ok_or("unfinished")?;
    let boot = o.bootstrap.rollout.chosen_utilities();
    let adapt = o.adaptation.rollout.chosen_utilities();
    let boot_units = run
        .run
        .bootstrap
        .as_ref()
        .map_or(0, |(n, _)| n.high_level_units());
    let adapt_units = o.adaptation.learner.ltm().high_level_units();
    Ok(Seed {
        epochs: o.imitation.train.epochs as usize,
        imitation_units: o.imitation.train.high_level_units,
        boot_trials: o.bootstrap.converged_at,
        boot_units,
        boot_off: if boot.len() == 7 {
            deviation(&boot, 0.91).unwrap_or(0.0)
        } else {
            f64::INFINITY
        },
        adapt_trials: o.adaptation.solved_at,
        adapt_units,
        adapt_decisions: adapt.len(),
        adapt_off: if adapt.len() == 8 {
            adapt
                .iter()
                .zip(FIG6)
                .map(|(g, w)| (g - w).abs())
                .fold(0.0, f64::max)
        } else {
            f64::INFINITY
        },
        fig6: adapt.len() == 8
            && adapt_units == boot_units
            && adapt.iter().zip(FIG6).all(|(g, w)| (g - w).abs() <= 0.01),
        original_solved: o.adaptation.solves_earlier == [true],
    })
}

/// `least-most` of some counts.
fn span(values: impl Iterator<Item = usize>) -> String {
    let v: Vec<usize> = values.collect();
    match (v.iter().min(), v.iter().max()) {
        (Some(a), Some(b)) if a == b => a.to_string(),
        (Some(a), Some(b)) => format!("{a}-{b}"),
        _ => "-".into(),
    }
}

fn report(name: &str, seeds: &[Seed], errors: &[String]) {
    let n = seeds.len();
    let boot_ok = seeds
        .iter()
        .filter(|s| s.boot_trials.is_some_and(|t| t < 15) && s.boot_off <= 0.01)
        .count();
    let off = seeds.iter().map(|s| s.boot_off).fold(0.0, f64::max);
    let adapt_off = seeds.iter().map(|s| s.adapt_off).fold(0.0, f64::max);
    println!(
        "| {name} | {} epochs, {} units | trial {}, {} units, off {off:.4}; {boot_ok}/{n} \
         under 15 trials within 0.01 | {}/{n}: {} units, {} decisions, off {adapt_off:.4}, \
         trials {} | {}/{n} |{}",
        span(seeds.iter().map(|s| s.epochs)),
        span(seeds.iter().map(|s| s.imitation_units)),
        span(seeds.iter().filter_map(|s| s.boot_trials)),
        span(seeds.iter().map(|s| s.boot_units)),
        seeds.iter().filter(|s| s.fig6).count(),
        span(seeds.iter().map(|s| s.adapt_units)),
        span(seeds.iter().map(|s| s.adapt_decisions)),
        span(seeds.iter().filter_map(|s| s.adapt_trials)),
        seeds.iter().filter(|s| s.original_solved).count(),
        if errors.is_empty() {
            String::new()
        } else {
            format!(" errors: {}", errors.join("; "))
        },
    );
}

fn main() {
    let mut args = std::env::args().skip(1);
    let plan_path = args.next().map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("plans/one_default.toml"),
        PathBuf::from,
    );
    let only: Vec<String> = args.collect();
    let plan = match load_plan(&plan_path, &Default::default()) {
        Ok(plan) => plan,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let setup = KheperaSetup {
        env: EnvConfig::physical(),
        ..KheperaSetup::default()
    };
    println!(
        "| learner | Fig. 2 | Fig. 3 (bootstrapping) | Fig. 6 at 0.01, no new unit (adaptation) | \
         Fig. 1 still solved |"
    );
    println!("|---|---|---|---|---|");
    for spec in &plan.learners {
        if spec.method != Method::Continual || !(only.is_empty() || only.contains(&spec.name)) {
            continue;
        }
        let config = PhasesConfig {
            adaptation_max_trials: spec.max_trials,
            ..spec.phases.clone()
        };
        let (mut seeds, mut errors) = (Vec::new(), Vec::new());
        for seed in SEEDS {
            match run_seed(&config, &setup, seed) {
                Ok(s) => seeds.push(s),
                Err(e) => errors.push(format!("seed {seed}: {e}")),
            }
        }
        report(&spec.name, &seeds, &errors);
    }
}
