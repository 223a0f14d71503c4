//! What "bootstrapping took N trials" counts, trial by trial, on the maze grid under the
//! paper's trial rule (the default) with the paper's preset, as `tth paper --env abstract`
//! bootstraps.
//!
//!     cargo run --release --example bootstrap_trials
//!
//! Bootstrapping is run trial after trial from the imitated network, with the streams
//! `tth_rl::phases::bootstrap_phase` draws from, and after each trial it prints: the trial's
//! largest chosen-action error, measured while the trial learned; the greedy path after the
//! trial, judged without learning, with its largest temporal-difference error (the criterion
//! `bootstrap_phase` stops on) and "dev", its chosen utilities' largest distance from
//! gamma^(T-t); and the high-level units. Then, on generated originals (every kind, 4 to 16
//! events, family seeds 1-5): the trials the two criteria count, the first a trial whose own
//! errors are below the tolerance (a trial run to check), the second the greedy path after a
//! trial, and the units bootstrapping added.

use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::family::{Kind, generate_family};
use tth_maze::{GridEnv, Maze, TrialRule, parse_maze};
use tth_path::PathTask;
use tth_rl::phases::{imitation_phase, streams};
use tth_rl::rng::stream;
use tth_rl::rollout::deviation;
use tth_rl::{Episode, Learner, PhasesConfig, QLearner, Trial};

/// One trial of bootstrapping, and the greedy path after it.
struct TrialTrace {
    online_error: f64,
    solved: bool,
    greedy_solved: bool,
    greedy_error: f64,
    dev: f64,
    units: usize,
}

/// Imitation, then `trials` trials of the paper's bootstrapping on `maze`, run seed `seed`.
fn trace(maze: &Maze, trials: usize, seed: u64) -> Option<(usize, Vec<TrialTrace>)> {
    let config = PhasesConfig::paper();
    let boot = config.bootstrap;
    let task = PathTask::from_maze(maze)?;
    let demo = task.demonstration();
    let timing = grid_timing(&KheperaSetup::default().sim, maze.cell_mm);
    let mut env = GridEnv::new(maze.clone(), TrialRule::Paper, timing);
    let (mut net, imitation) = imitation_phase(&mut env, &demo, &config).ok()?;
    imitation.train.converged.then_some(())?;
    let before = net.high_level_units();
    net.set_growth(config.utilities_growth.clone()).ok()?;
    let mut learner = QLearner::new(
        net,
        boot.q,
        boot.exploration,
        stream(seed, streams::BOOTSTRAP),
    )
    .ok()?
    .with_replay(boot.replay, vec![demo.clone()]);
    let mut env_seeds = stream(seed, streams::BOOTSTRAP_ENV);
    let mut out = Vec::new();
    for number in 1..=trials {
        use rand::RngExt;
        let record = learner
            .trial(&mut env, Trial::new(number).seeded(env_seeds.random()))
            .ok()?;
        let path = learner
            .greedy(&mut env, Episode::default(), boot.q.max_steps)
            .ok()?;
        out.push(TrialTrace {
            online_error: record.largest_error,
            solved: record.solved,
            greedy_solved: path.solved(),
            greedy_error: path.td_error(boot.q.gamma),
            dev: deviation(&path.chosen_utilities(), boot.q.gamma).unwrap_or(0.0),
            units: learner.network().high_level_units(),
        });
    }
    Some((before, out))
}

/// The first trial (from 1) meeting `judged`.
fn first(trace: &[TrialTrace], judged: impl Fn(&TrialTrace) -> bool) -> Option<usize> {
    trace.iter().position(judged).map(|i| i + 1)
}

fn median(v: &mut [usize]) -> f64 {
    v.sort_unstable();
    let n = v.len();
    if n == 0 {
        return f64::NAN;
    }
    (v[(n - 1) / 2] + v[n / 2]) as f64 / 2.0
}

fn main() {
    let tolerance = PhasesConfig::paper().bootstrap.tolerance;
    let fig1 = parse_maze(include_str!("../mazes/fig1.maze")).expect("the shipped maze parses");
    let (before, fig1_trace) = trace(&fig1, 20, 1).expect("Fig. 1 bootstraps");
    println!("Fig. 1, run seed 1, {before} units after imitation, tolerance {tolerance}:");
    println!("trial  its own largest error  greedy after it: solved  TD error  dev    units");
    for (i, t) in fig1_trace.iter().enumerate() {
        println!(
            "{:>5}  {:>21.4}  {:>23}  {:>8.4}  {:.4} {:>5}",
            i + 1,
            t.online_error,
            t.greedy_solved,
            t.greedy_error,
            t.dev,
            t.units
        );
    }
    let old = first(&fig1_trace, |t| t.solved && t.online_error < tolerance);
    let new = first(&fig1_trace, |t| {
        t.greedy_solved && t.greedy_error < tolerance
    });
    println!("counted on a trial's own errors: {old:?}; on the greedy path after a trial: {new:?}");

    println!("\nGenerated originals, every kind, family seeds 1-5, run seed 1:");
    println!(
        "events  mazes  own errors (median, range)  greedy after (median, range)  dev<=0.01  units added (median, range)"
    );
    for events in [4, 6, 8, 10, 12, 14, 16] {
        let (mut olds, mut news, mut added) = (Vec::new(), Vec::new(), Vec::new());
        let (mut mazes, mut close) = (0, 0);
        for kind in Kind::ALL {
            for seed in 1..=5 {
                let Ok(family) = generate_family(kind, events, seed) else {
                    continue;
                };
                let Some((before, t)) = trace(&family.original, 100, 1) else {
                    continue;
                };
                mazes += 1;
                if let Some(o) = first(&t, |t| t.solved && t.online_error < tolerance) {
                    olds.push(o);
                }
                if let Some(n) = first(&t, |t| t.greedy_solved && t.greedy_error < tolerance) {
                    news.push(n);
                    close += usize::from(t[n - 1].dev <= 0.01);
                    added.push(t[n - 1].units - before);
                }
            }
        }
        let range = |v: &[usize]| {
            format!(
                "{}-{}",
                v.iter().min().unwrap_or(&0),
                v.iter().max().unwrap_or(&0)
            )
        };
        println!(
            "{events:>6}  {mazes:>5}  {:>3} of {mazes}: {:>5.1} ({})  {:>10} of {mazes}: {:>5.1} ({})  {close:>9}  {:>5.1} ({})",
            olds.len(),
            median(&mut olds.clone()),
            range(&olds),
            news.len(),
            median(&mut news.clone()),
            range(&news),
            median(&mut added.clone()),
            range(&added),
        );
    }
}
