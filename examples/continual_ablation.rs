//! The continual learner's open details (see `tth-rl/src/continual.rs`), each varied alone:
//! the median, over seeds 1-20, of the trials it takes to adapt to the paper's Fig. 5 task.
//!
//! Run: `cargo run --release --example continual_ablation`

use tth_adapters::path::PathTask;
use tth_adapters::path::paper::run_paper;
use tth_rl::continual::{ContinualConfig, Dominance, NetworkChoice};
use tth_rl::phases::PhasesConfig;
use tth_rl::record::median_trials;

fn median_for(continual: ContinualConfig) -> (Option<f64>, usize) {
    let config = PhasesConfig {
        continual,
        ..PhasesConfig::default()
    };
    let counts: Vec<Option<usize>> = (1..=20)
        .map(|seed| {
            let (outcome, _) = run_paper(&PathTask::fig1(), &PathTask::fig5(), &config, seed)
                .expect("the run works");
            outcome.adaptation.solved_at
        })
        .collect();
    (median_trials(&counts), counts.iter().flatten().count())
}

fn main() {
    let base = ContinualConfig::default();
    let variants: Vec<(String, ContinualConfig)> = vec![
        (
            "default (per trial, min 0.02, dominance when the trial goes on)".into(),
            base,
        ),
        (
            "network drawn per decision".into(),
            ContinualConfig {
                choice: NetworkChoice::PerDecision,
                ..base
            },
        ),
        (
            "dominance always".into(),
            ContinualConfig {
                dominance: Dominance::Always,
                ..base
            },
        ),
        (
            "dominance never".into(),
            ContinualConfig {
                dominance: Dominance::Never,
                ..base
            },
        ),
        (
            "STM learning rate 1.0".into(),
            ContinualConfig {
                stm_learning_rate: Some(1.0),
                ..base
            },
        ),
    ]
    .into_iter()
    .chain([0.01, 0.015, 0.025, 0.03, 0.05].map(|m| {
        (
            format!("min probability {m}"),
            ContinualConfig {
                min_probability: m,
                ..base
            },
        )
    }))
    .chain([0.3, 0.7, 1.0].map(|p| {
        (
            format!("LTM probability {p}"),
            ContinualConfig {
                ltm_probability: p,
                ..base
            },
        )
    }))
    .collect();
    println!("| variant | median trials to adapt (seeds 1-20) | runs adapted |");
    println!("|---|---|---|");
    for (name, config) in variants {
        let (median, adapted) = median_for(config);
        let median = median.map_or("-".to_string(), |m| m.to_string());
        println!("| {name} | {median} | {adapted}/20 |");
    }
}
