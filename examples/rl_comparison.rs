//! The comparison the paper did not make, over 20 seeds, on the decision-level tasks:
//!
//! 1. Fig. 1 by Q-learning from scratch (no imitation) against Q-learning after imitation;
//! 2. adapting to Fig. 5 with the continual LTM/STM learner against plain Q-learning going on
//!    with the one bootstrapped network.
//!
//! Run: `cargo run --release --example rl_comparison` (prints a markdown table; the copy in
//! the README's comparison table came from this command).

use tth_adapters::path::{PathEnv, PathTask};
use tth_core::{Preset, Tth};
use tth_rl::explore::ExplorationConfig;
use tth_rl::phases::{PhasesConfig, adaptation_phase, bootstrap_phase, imitation_phase, streams};
use tth_rl::record::median_trials;
use tth_rl::rng::stream;
use tth_rl::rollout::{Rollout, greedy_rollout};
use tth_rl::{Environment, Episode, Learner, QConfig, QLearner, Trial};

const SEEDS: u64 = 20;
const MAX_TRIALS: usize = 20_000;
/// Converged: the greedy path solves the task and its temporal-difference errors are all
/// below this.
const TOLERANCE: f64 = 0.01;

/// The largest TD error along a greedy path, judged without learning.
fn greedy_td_error(rollout: &Rollout, gamma: f64) -> f64 {
    let rows = &rollout.rows;
    rows.iter()
        .enumerate()
        .map(|(t, row)| {
            let next = rows.get(t + 1).map_or(0.0, |n| {
                n.outputs.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            });
            (row.reward + gamma * next - row.outputs[row.action]).abs()
        })
        .fold(0.0, f64::max)
}

/// Trials of Q-learning until the greedy path solves `env`, and until it has converged;
/// returns them and the network.
fn q_until_solved(
    net: Tth,
    env: &mut dyn Environment,
    seed: u64,
    exploration: ExplorationConfig,
) -> (Option<usize>, Option<usize>, Tth) {
    let q = QConfig::default();
    let check = |net: &Tth, env: &mut dyn Environment| {
        let r = greedy_rollout(net, env, Episode::default(), q.max_steps).unwrap();
        (
            r.solved,
            r.solved && greedy_td_error(&r, q.gamma) < TOLERANCE,
        )
    };
    let (mut solved, mut converged) = (None, None);
    let (s0, c0) = check(&net, env);
    if s0 {
        solved = Some(0);
    }
    if c0 {
        converged = Some(0);
    }
    let rng = stream(seed, streams::BOOTSTRAP);
    let mut learner = QLearner::new(net, q, exploration, rng).unwrap();
    for trial in 1..=MAX_TRIALS {
        if converged.is_some() {
            break;
        }
        learner.trial(env, Trial::new(trial)).unwrap();
        let (s, c) = check(learner.network(), env);
        if s && solved.is_none() {
            solved = Some(trial);
        }
        if c {
            converged = Some(trial);
        }
    }
    (solved, converged, learner.into_network())
}

fn summary(counts: &[Option<usize>]) -> String {
    let done: Vec<usize> = counts.iter().flatten().copied().collect();
    let median = median_trials(counts).map_or("-".into(), |m| m.to_string());
    let range = match (done.iter().min(), done.iter().max()) {
        (Some(lo), Some(hi)) => format!("{lo}-{hi}"),
        _ => "-".into(),
    };
    format!("{median} | {range} | {}/{}", done.len(), counts.len())
}

fn main() {
    let config = PhasesConfig::default();
    let explore = ExplorationConfig::UtilityProportional {
        min_probability: config.continual.min_probability,
    };
    let (fig1, fig5) = (PathTask::fig1(), PathTask::fig5());
    let mut rows: Vec<(String, Vec<Option<usize>>)> = Vec::new();
    let mut push = |name: &str, counts: Vec<Option<usize>>| rows.push((name.into(), counts));

    let (mut scratch_solved, mut scratch_conv, mut imit_solved, mut imit_conv) =
        (vec![], vec![], vec![], vec![]);
    let (mut cont, mut cont_keeps, mut plain, mut plain_keeps) = (vec![], 0, vec![], 0);
    for seed in 1..=SEEDS {
        let mut env1 = PathEnv::new(fig1.clone());
        let mut env5 = PathEnv::new(fig5.clone());
        // Fig. 1 from scratch: the utilities network, zero weights, no imitation.
        let net = Preset::PaperUtilities.config(4, 4).build().unwrap();
        let (s, c, _) = q_until_solved(net, &mut env1, seed, explore);
        scratch_solved.push(s);
        scratch_conv.push(c);
        // Fig. 1 after imitation (13 epochs of supervised training on the teacher's events).
        let (mut net, _) = imitation_phase(&mut env1, &fig1.demonstration(), &config).unwrap();
        net.set_growth(config.utilities_growth.clone()).unwrap();
        let (s, c, _) = q_until_solved(net.clone(), &mut env1, seed, explore);
        imit_solved.push(s);
        imit_conv.push(c);
        // Adaptation to Fig. 5 from the bootstrapped network of the paper's runner.
        let (net, _) = bootstrap_phase(net, &mut env1, &config.bootstrap, seed).unwrap();
        let adapt =
            adaptation_phase(net.clone(), &mut env5, &mut [&mut env1], &config, seed).unwrap();
        cont.push(adapt.solved_at);
        cont_keeps += usize::from(adapt.solves_earlier[0]);
        let (s, _, plain_net) = q_until_solved(net, &mut env5, seed, explore);
        plain.push(s);
        let keeps = greedy_rollout(&plain_net, &mut env1, Episode::default(), 100)
            .unwrap()
            .solved;
        plain_keeps += usize::from(keeps);
    }
    push(
        "Fig. 1, Q-learning from scratch: greedy path solves",
        scratch_solved,
    );
    push(
        "Fig. 1, Q-learning from scratch: utilities converged",
        scratch_conv,
    );
    push(
        "Fig. 1, Q-learning after imitation: greedy path solves",
        imit_solved,
    );
    push(
        "Fig. 1, Q-learning after imitation: utilities converged",
        imit_conv,
    );
    push("Fig. 5, continual LTM/STM learner: greedy LTM solves", cont);
    push(
        "Fig. 5, plain Q-learning on one network: greedy path solves",
        plain,
    );

    println!("Trials over {SEEDS} seeds (seeds 1-{SEEDS}), at most {MAX_TRIALS} per run; ");
    println!(
        "exploration utility-proportional with minimum probability {}.\n",
        match explore {
            ExplorationConfig::UtilityProportional { min_probability } => min_probability,
            _ => unreachable!(),
        }
    );
    println!("| task and learner | median trials | range | runs that got there |");
    println!("|---|---|---|---|");
    for (name, counts) in &rows {
        println!("| {name} | {} |", summary(counts));
    }
    println!(
        "\nAfter adapting to Fig. 5, Fig. 1 still solved: continual learner {cont_keeps}/{SEEDS}, \
         plain Q-learning {plain_keeps}/{SEEDS} (plain Q-learning runs that never adapted are \
         counted with the network they ended with)."
    );
}
