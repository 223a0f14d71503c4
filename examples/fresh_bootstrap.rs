//! Why fresh errors slow bootstrapping on the taught path: the paper's bootstrapping (greedy
//! Q-learning from the imitated network, Fig. 3) on Fig. 1's maze on the grid under the
//! paper's trial rule, run seed 1, each update measured, with the errors as the paper's
//! learners compute them (`stale`: the prediction read before the previous update) or read
//! again after every update (`fresh`, `Tth::refresh`, as stable steps do), and any step rule.
//!
//!     cargo run --release --example fresh_bootstrap -- stale fixed
//!     cargo run --release --example fresh_bootstrap -- fresh fixed
//!     cargo run --release --example fresh_bootstrap -- fresh stable --trace 1-3
//!
//! Per trial: the largest error, the greedy path's TD error and its distance from
//! `0.91^(T-t)` after the trial, the units. With `--trace a-b`, per update of those trials:
//! the sensations before and at the decision, the action, the utility the error used, the
//! utility as the weights stood just before the update (replayed from the trial's start), the
//! target, the error used, the error as the weights stood (`fresh`) and the effective step
//! `k` (how far the update moved its own utility, over the error it used).

#[path = "support/replay.rs"]
mod replay;

use replay::{best, replayed_all, sensation};
use tth_core::{StepSize, Tth};
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::{GridEnv, TrialRule, parse_maze};
use tth_path::PathTask;
use tth_rl::explore::{Exploration, ExplorationConfig};
use tth_rl::phases::imitation_phase;
use tth_rl::qlearn::q_target;
use tth_rl::rollout::{deviation, greedy_rollout};
use tth_rl::{Environment, Episode, PhasesConfig};

/// One update, measured.
struct Row {
    t: usize,
    prev: usize,
    now: usize,
    action: usize,
    used: f64,
    before: f64,
    target: f64,
    error: f64,
    fresh_error: f64,
    k: f64,
}

/// One greedy trial of bootstrapping as `QLearner` runs it (the target after the next step,
/// learned with lag 1), the next decision's utilities read again after each update if
/// `fresh`; returns the trial's updates.
fn trial(
    net: &mut Tth,
    env: &mut GridEnv,
    rng: &mut tth_rl::Rng,
    (gamma, max_steps): (f64, usize),
    fresh: bool,
) -> Vec<Row> {
    let mut obs = vec![0.0; net.inputs()];
    env.reset(Episode::default(), &mut obs).expect("reset");
    net.reset();
    let mut observations = vec![obs.clone()];
    let mut outputs = net.step(&obs).expect("step").to_vec();
    let mut rows = Vec::new();
    for t in 0..max_steps {
        let action = ExplorationConfig::Greedy.choose(&outputs, rng);
        let mut next = vec![0.0; obs.len()];
        let outcome = env.step(action, &mut next).expect("step");
        let next_out = (!outcome.terminated).then(|| net.step(&next).expect("step").to_vec());
        let target = q_target(outcome.reward, gamma, next_out.as_deref());
        let error = target - outputs[action];
        // The same error as the weights stand just before this update.
        let before = replayed_all(net, &observations, t)[action];
        let fresh_target = if outcome.terminated {
            outcome.reward
        } else {
            let mut with_next = observations.clone();
            with_next.push(next.clone());
            outcome.reward + gamma * best(&replayed_all(net, &with_next, t + 1))
        };
        let mut errors = vec![0.0; outputs.len()];
        errors[action] = error;
        net.learn_errors(&errors, usize::from(next_out.is_some()))
            .expect("no divergence");
        let after = replayed_all(net, &observations, t)[action];
        rows.push(Row {
            t: t + 1,
            prev: if t == 0 {
                9
            } else {
                sensation(&observations[t - 1])
            },
            now: sensation(&obs),
            action,
            used: outputs[action],
            before,
            target,
            error,
            fresh_error: fresh_target - before,
            k: if error.abs() > 1e-12 {
                (after - before) / error
            } else {
                0.0
            },
        });
        match next_out {
            Some(_) if !outcome.truncated && fresh => outputs = net.refresh().to_vec(),
            Some(o) if !outcome.truncated => outputs = o,
            _ => break,
        }
        observations.push(next.clone());
        obs = next;
    }
    rows
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let fresh = match args.first().map(String::as_str) {
        Some("fresh") => true,
        None | Some("stale") => false,
        Some(other) => {
            eprintln!("errors `{other}`: expected `stale` or `fresh`");
            std::process::exit(2);
        }
    };
    let step = match args.get(1).map(String::as_str) {
        None | Some("fixed") => StepSize::Fixed,
        Some("bounded") => StepSize::Bounded,
        Some("stable") => StepSize::Stable,
        Some("normalised") => StepSize::Normalised,
        Some(other) => {
            eprintln!("step rule `{other}`: expected fixed, bounded, stable or normalised");
            std::process::exit(2);
        }
    };
    let traced = match args.iter().position(|a| a == "--trace") {
        Some(i) => {
            let Some((a, b)) = args.get(i + 1).and_then(|s| s.split_once('-')) else {
                eprintln!("--trace wants `a-b`");
                std::process::exit(2);
            };
            Some(a.parse::<usize>().unwrap_or(0)..=b.parse().unwrap_or(0))
        }
        None => None,
    };
    let config = PhasesConfig::paper().with_step_size(step);
    let boot = config.bootstrap;
    let maze = parse_maze(include_str!("../mazes/fig1.maze")).expect("the shipped maze parses");
    let task = PathTask::from_maze(&maze).expect("a path");
    let demo = task.demonstration();
    let timing = grid_timing(&KheperaSetup::default().sim, maze.cell_mm);
    let mut env = GridEnv::new(maze.clone(), TrialRule::Paper, timing);
    let (mut net, _) = imitation_phase(&mut env, &demo, &config).expect("imitation");
    net.set_growth(config.utilities_growth.clone())
        .expect("growth");
    let mut rng = tth_rl::rng::stream(1, tth_rl::phases::streams::BOOTSTRAP);
    println!("trial  largest error  greedy: solved  TD error  dev     units");
    for number in 1..=60 {
        let rows = trial(
            &mut net,
            &mut env,
            &mut rng,
            (boot.q.gamma, boot.q.max_steps),
            fresh,
        );
        if traced.as_ref().is_some_and(|r| r.contains(&number)) {
            println!("    t s'>s act  Q_used   Q_now    target   error   fresh_err   k");
            for r in &rows {
                println!(
                    "  {:>3} {}>{} a{}  {:>7.4} {:>7.4}  {:>7.4} {:>8.4} {:>8.4} {:>6.3}",
                    r.t,
                    r.prev,
                    r.now,
                    r.action,
                    r.used,
                    r.before,
                    r.target,
                    r.error,
                    r.fresh_error,
                    r.k
                );
            }
        }
        let largest = rows.iter().fold(0.0_f64, |m, r| m.max(r.error.abs()));
        let path =
            greedy_rollout(&net, &mut env, Episode::default(), boot.q.max_steps).expect("greedy");
        let td = path.td_error(boot.q.gamma);
        let dev = deviation(&path.chosen_utilities(), boot.q.gamma).unwrap_or(f64::NAN);
        println!(
            "{number:>5}  {largest:>13.4}  {:>14}  {td:>8.4}  {dev:.4}  {:>5}",
            path.solved(),
            net.high_level_units()
        );
        if boot.converged(&path) {
            println!("converged at trial {number}");
            break;
        }
    }
}
