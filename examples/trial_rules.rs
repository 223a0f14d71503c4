//! The two trial rules of the simulated maze (`tth_maze::TrialRule`), side by side, with
//! the existing continual learner: the paper's (a wrong turn that faces a wall is the next
//! decision; a trial ends with `stop`, a collision or its budget) and `no-progress` (not the
//! paper's: a behaviour that makes no progress ends the trial, as in the decision-level task).
//!
//!     cargo run --release --example trial_rules
//!
//! On the shipped mazes (Fig. 1 to Fig. 5 and to each variant and back, run seeds 1-5) and on
//! generated families (every kind, 4, 8, 12 and 16 events, family seeds 1-3, each change),
//! from the demonstration the learner recorded with the built-in senses: for each rule, how
//! many runs each phase finished, the trials bootstrapping and adaptation took, how the
//! adaptation trials ended, and, below the table, every run that stopped, with its whole
//! reason.

use std::collections::BTreeMap;
use tth_khepera::env::EnvConfig;
use tth_khepera::paper::{KheperaSetup, MazeText, PaperError, PaperRun};
use tth_khepera::senses::SavedSenses;
use tth_maze::TrialRule;
use tth_maze::family::{Change, Kind, generate_family};
use tth_rl::PhasesConfig;

const SENSES: &str = include_str!("../data/perception/ksim-seed1.json");

/// What one run did.
#[derive(Debug, Default)]
struct Outcome {
    /// The mazes and the seed.
    label: String,
    /// How many adaptation trials ended each way.
    endings: BTreeMap<String, usize>,
    bootstrap_trials: Option<usize>,
    adaptation_trials: Option<usize>,
    original_solved: bool,
    failure: Option<String>,
}

fn run(original: MazeText, changed: MazeText, setup: &KheperaSetup, seed: u64) -> Outcome {
    let label = format!("{} to {}, seed {seed}", original.name, changed.name);
    let saved = SavedSenses::from_json(SENSES).expect("the built-in senses load");
    let config = PhasesConfig::default();
    let mut run = match PaperRun::with_senses(original, changed, setup, config, saved, seed) {
        Ok(r) => r,
        Err(e) => {
            return Outcome {
                label,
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
                failure = Some(format!("{phase}: {reason}"));
                break;
            }
            Err(e) => {
                failure = Some(e.to_string());
                break;
            }
        }
    }
    let phases = &run.run;
    let mut endings = BTreeMap::new();
    for t in phases.adaptation.iter().flat_map(|a| &a.log.trials) {
        let end = tth_rl::report::TrialSummary::of(t).end;
        *endings.entry(end).or_default() += 1;
    }
    Outcome {
        label,
        endings,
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
    // Stopped runs by phase here; each with its whole reason below the table.
    let mut why: BTreeMap<&str, usize> = BTreeMap::new();
    let mut endings: BTreeMap<&str, usize> = BTreeMap::new();
    for o in outcomes {
        if let Some(f) = &o.failure {
            *why.entry(f.split(':').next().unwrap_or(f)).or_default() += 1;
        }
        for (e, n) in &o.endings {
            *endings.entry(e.as_str()).or_default() += n;
        }
    }
    let why: Vec<String> = why.iter().map(|(w, n)| format!("{n} in {w}")).collect();
    let endings: Vec<String> = endings.iter().map(|(e, n)| format!("{e} {n}")).collect();
    println!(
        "| {label} | {rule} | {} | {} | {} | {whole} of {} | {} | {} |",
        trials(&boot),
        trials(&adapt),
        outcomes.iter().filter(|o| o.original_solved).count(),
        outcomes.len(),
        endings.join(", "),
        why.join("; "),
    );
}

/// Every stopped run with its whole reason.
fn failures(rule: &str, outcomes: &[Outcome]) -> Vec<String> {
    outcomes
        .iter()
        .filter_map(|o| {
            o.failure
                .as_ref()
                .map(|f| format!("- {rule}, {}: {f}", o.label))
        })
        .collect()
}

fn shipped(name: &str) -> MazeText {
    let path = format!("{}/mazes/{name}.maze", env!("CARGO_MANIFEST_DIR"));
    MazeText::new(name, std::fs::read_to_string(path).expect("shipped maze"))
}

fn main() {
    let label = |r: TrialRule| {
        let default = if r == TrialRule::DEFAULT {
            " (default)"
        } else {
            ""
        };
        let papers = if r.is_papers() {
            ""
        } else {
            ", not the paper's"
        };
        format!("{}{default}{papers}", r.name())
    };
    let rules = TrialRule::ALL.map(|r| (label(r), EnvConfig::for_rule(r)));
    let mut stopped = Vec::new();
    let mut pairs = vec![("fig1", "fig5")];
    for v in ["fig1-walls", "fig1-start", "fig1-goal"] {
        pairs.extend([("fig1", v), (v, "fig1")]);
    }
    println!(
        "| mazes | trial rule | bootstrapping converged (trials) | adaptation solved (trials) | original still solved | all four | adaptation trials ended | stopped in |"
    );
    println!("|---|---|---|---|---|---|---|---|");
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
        report("shipped, 7 pairs x 5 seeds", &rule, &outcomes);
        stopped.extend(failures(&rule, &outcomes));
        let mut outcomes = Vec::new();
        for kind in Kind::ALL {
            for events in [4, 8, 12, 16] {
                for seed in 1..=3 {
                    let family = generate_family(kind, events, seed).expect("the generator works");
                    let text = |m: &tth_maze::Maze| MazeText::new(&m.name, m.to_text());
                    for change in Change::ALL {
                        let changed = family.get(Some(change));
                        outcomes.push(run(text(&family.original), text(changed), &setup, seed));
                    }
                }
            }
        }
        report(
            "generated, 6 kinds x 4 sizes x 3 seeds x 3 changes",
            &rule,
            &outcomes,
        );
        stopped.extend(failures(&rule, &outcomes));
    }
    println!("\nRuns that stopped ({}):", stopped.len());
    for s in &stopped {
        println!("{s}");
    }
}
