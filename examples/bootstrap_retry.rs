//! Why the standard preset's bootstrapping gets a second budget with on-change growth
//! statistics (`BootstrapConfig::retry_statistics`): on generated originals whose
//! bootstrapping ran its 100 trials out (family seeds 1-10, material the retry was chosen on),
//! the standard preset's bootstrapping trial by trial, as `tth paper --env abstract` runs it
//! (the grid, the paper's trial rule, run seed the family's seed), for 200 trials with the
//! every-step statistics it starts with and, from trial 101, with on-change statistics
//! instead. After the trials listed it prints the greedy path's largest temporal-difference
//! error (bootstrapping stops below 0.01) and the high-level units, then the trial after which
//! each converged.
//!
//!     cargo run --release --example bootstrap_retry

use rand::RngExt;
use tth_core::{GrowthConfig, StatisticsMode};
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::family::{Kind, generate_family};
use tth_maze::{GridEnv, TrialRule};
use tth_path::PathTask;
use tth_rl::phases::{imitation_phase, streams};
use tth_rl::rng::stream;
use tth_rl::{Episode, Learner, PhasesConfig, QLearner, Trial};

/// The greedy path's TD error and the units after each of 200 trials; on-change statistics
/// from trial 101 if `retry`.
fn trace(kind: Kind, events: usize, seed: u64, retry: bool) -> Vec<(f64, usize)> {
    let config = PhasesConfig::standard();
    let boot = config.bootstrap;
    let maze = generate_family(kind, events, seed).unwrap().original;
    let demo = PathTask::from_maze(&maze).unwrap().demonstration();
    let timing = grid_timing(&KheperaSetup::default().sim, maze.cell_mm);
    let mut env = GridEnv::new(maze, TrialRule::Paper, timing);
    let (mut net, _) = imitation_phase(&mut env, &demo, &config).unwrap();
    net.set_growth(config.utilities_growth.clone()).unwrap();
    let stream_of = |id| stream(seed, id);
    let mut learner = QLearner::new(net, boot.q, boot.exploration, stream_of(streams::BOOTSTRAP))
        .unwrap()
        .with_replay(boot.replay, vec![demo]);
    let mut env_seeds = stream_of(streams::BOOTSTRAP_ENV);
    let mut out = Vec::new();
    for number in 1..=2 * boot.max_trials {
        if retry && number == boot.max_trials + 1 {
            let growth = GrowthConfig {
                statistics: StatisticsMode::OnChange,
                ..learner.network().config().growth.clone()
            };
            learner.network_mut().set_growth(growth).unwrap();
        }
        let seeded = Trial::new(number).seeded(env_seeds.random());
        learner.trial(&mut env, seeded).unwrap();
        let path = learner
            .greedy(&mut env, Episode::default(), boot.q.max_steps)
            .unwrap();
        let error = if path.solved() {
            path.td_error(boot.q.gamma)
        } else {
            f64::INFINITY
        };
        out.push((error, learner.network().high_level_units()));
    }
    out
}

fn main() {
    let tolerance = PhasesConfig::standard().bootstrap.tolerance;
    println!(
        "maze  statistics from trial 101  TD error; units after trials 25, 50, 75, 100, 125, 150, 200  converged after"
    );
    for (kind, events, seed) in [
        (Kind::Corners, 16, 3),
        (Kind::Crossing, 16, 3),
        (Kind::Tjunction, 16, 8),
    ] {
        for retry in [false, true] {
            let t = trace(kind, events, seed, retry);
            let at: Vec<String> = [25, 50, 75, 100, 125, 150, 200]
                .iter()
                .map(|&n| format!("{:.3}; {}", t[n - 1].0, t[n - 1].1))
                .collect();
            let converged = t.iter().position(|&(e, _)| e < tolerance).map(|i| i + 1);
            println!(
                "{kind}-{events}e-s{seed}  {}  {}  {converged:?}",
                if retry { "on-change " } else { "every-step" },
                at.join("  ")
            );
        }
    }
}
