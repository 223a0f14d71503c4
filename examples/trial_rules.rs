//! The two trial rules of the simulated maze, side by side, with the existing continual
//! learner: the physical one (a wrong turn that faces a wall is the next decision; a trial
//! ends with `stop`, a collision or its budget) and the default one (a behaviour that makes
//! no progress ends the trial, as in the decision-level task).
//!
//!     cargo run --release --example trial_rules
//!
//! On the shipped mazes (Fig. 1 to Fig. 5 and to each variant and back, run seeds 1-5) and on
//! generated families (every kind, 4, 8, 12 and 16 events, family seeds 1-3, each change),
//! from the demonstration the learner recorded with the built-in senses: for each rule, how
//! many runs each phase finished, the trials bootstrapping and adaptation took, and why runs
//! stopped.

use std::collections::BTreeMap;
use tth_adapters::khepera::env::EnvConfig;
use tth_adapters::khepera::paper::{KheperaSetup, MazeText, PaperError, PaperRun};
use tth_adapters::khepera::senses::SavedSenses;
use tth_adapters::maze::family::{Change, Kind, generate_family};
use tth_rl::PhasesConfig;

const SENSES: &str = include_str!("../data/perception/ksim-seed1.json");

/// What one run did.
#[derive(Debug, Default)]
struct Outcome {
    bootstrap_trials: Option<usize>,
    adaptation_trials: Option<usize>,
    original_solved: bool,
    failure: Option<String>,
}

fn run(original: MazeText, changed: MazeText, setup: &KheperaSetup, seed: u64) -> Outcome {
    let saved = SavedSenses::from_json(SENSES).expect("the built-in senses load");
    let config = PhasesConfig::default();
    let mut run = match PaperRun::with_senses(original, changed, setup, config, saved, seed) {
        Ok(r) => r,
        Err(e) => {
            return Outcome {
                failure: Some(format!("following: {e}")),
                ..Outcome::default()
            };
        }
    };
    let mut worlds = run.worlds(setup).expect("the mazes parsed before");
    let mut failure = None;
    loop {
        match run.advance(&mut worlds) {
            Ok(Some(_)) => {}
            Ok(None) => break,
            Err(PaperError::Phase { phase, reason }) => {
                // Messages without their places and numbers, so that alike failures count
                // together.
                let gist = reason
                    .split([',', '(', ':'])
                    .next()
                    .unwrap_or(&reason)
                    .split(" at epoch")
                    .next()
                    .unwrap_or(&reason)
                    .trim()
                    .to_string();
                failure = Some(format!("{phase}: {gist}"));
                break;
            }
            Err(e) => {
                failure = Some(e.to_string());
                break;
            }
        }
    }
    let phases = &run.run;
    Outcome {
        bootstrap_trials: phases.bootstrap.as_ref().and_then(|(_, b)| b.converged_at),
        adaptation_trials: phases.adaptation.as_ref().and_then(|a| a.solved_at),
        original_solved: phases
            .adaptation
            .as_ref()
            .is_some_and(|a| a.solves_earlier.iter().all(|s| *s)),
        failure,
    }
}

/// Mean and largest of some trial counts.
fn trials(counts: &[usize]) -> String {
    if counts.is_empty() {
        return "-".into();
    }
    let mean = counts.iter().sum::<usize>() as f64 / counts.len() as f64;
    format!(
        "{} runs, mean {mean:.1}, max {}",
        counts.len(),
        counts.iter().max().copied().unwrap_or(0)
    )
}

fn report(label: &str, rule: &str, outcomes: &[Outcome]) {
    let boot: Vec<usize> = outcomes.iter().filter_map(|o| o.bootstrap_trials).collect();
    let adapt: Vec<usize> = outcomes
        .iter()
        .filter_map(|o| o.adaptation_trials)
        .collect();
    let whole = outcomes
        .iter()
        .filter(|o| o.adaptation_trials.is_some() && o.original_solved && o.failure.is_none())
        .count();
    let mut why: BTreeMap<&str, usize> = BTreeMap::new();
    for o in outcomes {
        if let Some(f) = &o.failure {
            *why.entry(f.as_str()).or_default() += 1;
        }
    }
    let why: Vec<String> = why.iter().map(|(w, n)| format!("{n} x {w}")).collect();
    println!(
        "| {label} | {rule} | {} | {} | {} | {whole} of {} | {} |",
        trials(&boot),
        trials(&adapt),
        outcomes.iter().filter(|o| o.original_solved).count(),
        outcomes.len(),
        why.join("; "),
    );
}

fn shipped(name: &str) -> MazeText {
    let path = format!("{}/mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    MazeText::new(name, std::fs::read_to_string(path).expect("shipped maze"))
}

fn main() {
    let rules = [
        ("no progress ends (default)", EnvConfig::no_progress_ends()),
        ("physical", EnvConfig::physical()),
    ];
    let mut pairs = vec![("fig1", "fig5")];
    for v in ["fig1-walls", "fig1-start", "fig1-goal"] {
        pairs.extend([("fig1", v), (v, "fig1")]);
    }
    println!(
        "| mazes | trial rule | bootstrapping converged (trials) | adaptation solved (trials) | original still solved | all four | stopped by |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (rule, env) in rules {
        let setup = KheperaSetup {
            env,
            ..KheperaSetup::default()
        };
        let mut outcomes = Vec::new();
        for (a, b) in &pairs {
            for seed in 1..=5 {
                outcomes.push(run(shipped(a), shipped(b), &setup, seed));
            }
        }
        report("shipped, 7 pairs x 5 seeds", rule, &outcomes);
        let mut outcomes = Vec::new();
        for kind in Kind::ALL {
            for events in [4, 8, 12, 16] {
                for seed in 1..=3 {
                    let family = generate_family(kind, events, seed).expect("the generator works");
                    let text = |m: &tth_adapters::maze::Maze| MazeText::new(&m.name, m.to_text());
                    for change in Change::ALL {
                        let changed = family.get(Some(change));
                        outcomes.push(run(text(&family.original), text(changed), &setup, seed));
                    }
                }
            }
        }
        report(
            "generated, 6 kinds x 4 sizes x 3 seeds x 3 changes",
            rule,
            &outcomes,
        );
    }
}
