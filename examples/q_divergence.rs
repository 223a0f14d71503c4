//! Why plain Q-learning on the paper's network diverges under the paper's trial rule: the
//! `scratch` learner of the sweeps (a zero network, the paper's preset, utility-proportional
//! choice) with the paper's fixed steps (its default until stable steps; a flag names another
//! rule) on generated mazes on the grid, each decision's update measured.
//!
//!     cargo run --release --example q_divergence -- --seeds 1-3
//!
//! For every learn step it measures the *effective step* `k`: how far the update moved the
//! chosen utility at that very step, as a fraction of its error (the step is replayed from the
//! trial's start on the network after the update; 1 is "all the way to the target", above 2
//! overshoots by more than the error was). It also measures the *self-amplification* `a`: the
//! step's TD error after the update divided by the one before (the target moves too, because
//! the next decision's utilities share the weights). An update with `|a| > 1` makes its own
//! error larger. Per run it prints the trial the utilities diverged in (or the budget), and
//! per trial the decisions, the largest `k`, the largest `|a|`, the largest TD error, the
//! largest utility and the units.
//!
//! `--trace KIND:SEED` prints every update of that run (`s'>s`: the sensation before and at the
//! decision, 9 before the first), `--fresh` / `--coupled-only` / `--stale` choose whether the
//! next decision's utilities are read again after every update, only after an update that
//! moved them (`Tth::moved_newest`, `Tth::refresh`; what the learners do with stable steps) or
//! never (the learners with any other step rule).

#[path = "support/replay.rs"]
mod replay;

use clap::Parser;
use replay::{best, replayed_all, sensation};
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::family::{Kind, generate_family};
use tth_maze::{GridEnv, TrialRule};
use tth_rl::explore::Exploration;
use tth_rl::prelude::*;
use tth_rl::qlearn::q_target;
use tth_rl::{Environment, Episode, PhasesConfig};

/// The stream this example's exploration draws from (a stream of its own, so that the
/// numbers do not depend on any learner's).
const EXPLORE_STREAM: u64 = 0x51_d1;

#[derive(Debug, Parser)]
struct Args {
    /// Family seeds, `a-b`.
    #[arg(long, default_value = "1-3")]
    seeds: String,
    /// Events on the optimal path.
    #[arg(long, default_value_t = 6)]
    events: usize,
    /// Trials per run at most.
    #[arg(long, default_value_t = 300)]
    trials: usize,
    /// Learn with normalised steps (the robust preset's), the rest as the paper's preset.
    #[arg(long, conflicts_with = "bounded")]
    normalised: bool,
    /// Learn with bounded steps (`StepSize::Bounded`: the paper's step, cut only where the
    /// effective step would pass 1), the rest as the paper's preset.
    #[arg(long, conflicts_with = "stable")]
    bounded: bool,
    /// Learn with stable steps (`StepSize::Stable`: the paper's step, cut to `k = 1` only where
    /// the update is coupled to the next decision's value or `k` would reach 2).
    #[arg(long, conflicts_with = "normalised")]
    stable: bool,
    /// Print every trial, not only the last ten before the end.
    #[arg(long)]
    all: bool,
    /// With `--stable`: errors stale all the same (the next decision's utilities kept from
    /// before the update, as with the other step rules; with stable steps the learners
    /// refresh them after a coupled update, `Tth::moved_newest` and `Tth::refresh`).
    #[arg(long)]
    stale: bool,
    /// Refresh the next decision's utilities after every update (with any step rule; with
    /// `--stable` what the learners did before they refreshed after coupled updates only).
    #[arg(long, conflicts_with = "stale")]
    fresh: bool,
    /// With any other step rule: refresh only after an update that moved the next decision's
    /// utilities (`Tth::moved_newest`), as the learners do with stable steps.
    #[arg(long, conflicts_with_all = ["stale", "fresh"])]
    coupled_only: bool,
    /// Print every update of one run, `KIND:SEED` (the kind's name, the family seed), from
    /// trial `--trace-from` on.
    #[arg(long)]
    trace: Option<String>,
    /// The first trial `--trace` prints.
    #[arg(long, default_value_t = 1)]
    trace_from: usize,
}

/// The `n` largest weights by magnitude, each as `row(height)<-input=value`.
fn largest_weights(net: &Tth, n: usize) -> String {
    let w = net.weights();
    let mut all: Vec<(usize, usize, f64)> = (0..w.nrows())
        .flat_map(|r| (0..w.ncols()).map(move |j| (r, j, w.get(r, j))))
        .collect();
    all.sort_by(|a, b| b.2.abs().total_cmp(&a.2.abs()));
    all.iter()
        .take(n)
        .map(|&(r, j, v)| {
            let node = net.nodes()[r];
            let what = match node.kind {
                tth_core::NodeKind::Output { index } => format!("out{index}"),
                tth_core::NodeKind::HighLevel { link } => format!(
                    "L{}[{}<-{}]",
                    NodeId(r as u32).unit_number(w.ncols()),
                    link.to.unit_number(w.ncols()),
                    link.from.0
                ),
            };
            format!("{what}(h{})<-{j}={v:.3e}", node.height)
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// When the next decision's utilities are read again after an update.
#[derive(Debug, Clone, Copy)]
enum Refresh {
    /// Never: the paper's learners, stale errors.
    Never,
    /// After an update that moved them (`Tth::moved_newest`): the learners with stable steps.
    Coupled,
    /// After every update.
    Every,
}

impl Refresh {
    fn after(self, net: &Tth) -> bool {
        match self {
            Refresh::Never => false,
            Refresh::Coupled => net.moved_newest(1),
            Refresh::Every => true,
        }
    }
}

/// What one trial's updates did.
#[derive(Debug, Default, Clone)]
struct TrialStats {
    decisions: usize,
    max_k: f64,
    max_a: f64,
    /// The largest `|Q_now - Q_used| / |error|`: how much of a step's error the previous
    /// update had already removed (or added) without the error knowing.
    max_stale: f64,
    max_error: f64,
    max_utility: f64,
    units: usize,
    /// Decisions made on the observation seen most often in the trial.
    most_repeats: usize,
    /// The trial ended rewarded.
    rewarded: bool,
}

/// One trial of online Q-learning, as `QLearner` runs it (the target after the next step,
/// learned with lag 1), with every update measured.
fn trial(
    net: &mut Tth,
    env: &mut GridEnv,
    config: &PhasesConfig,
    rng: &mut tth_rl::Rng,
    number: usize,
    refresh: Refresh,
    trace: bool,
) -> Result<TrialStats, String> {
    let q = config.bootstrap.q;
    let exploration = ExplorationConfig::UtilityProportional {
        min_probability: config.continual.min_probability,
    };
    let mut obs = vec![0.0; net.inputs()];
    env.reset(Episode::seeded(number as u64), &mut obs)
        .map_err(|e| e.to_string())?;
    net.reset();
    let mut observations = vec![obs.clone()];
    let mut outputs = net.step(&obs).map_err(|e| e.to_string())?.to_vec();
    let mut stats = TrialStats::default();
    let mut counts = std::collections::HashMap::<Vec<u64>, usize>::new();
    for t in 0..q.max_steps {
        let action = exploration.choose(&outputs, rng);
        let key: Vec<u64> = obs.iter().map(|x| x.to_bits()).collect();
        *counts.entry(key).or_default() += 1;
        let mut next = vec![0.0; obs.len()];
        let outcome = env.step(action, &mut next).map_err(|e| e.to_string())?;
        let next_out = if outcome.terminated {
            None
        } else {
            Some(net.step(&next).map_err(|e| e.to_string())?.to_vec())
        };
        let target = q_target(outcome.reward, q.gamma, next_out.as_deref());
        let error = target - outputs[action];
        let mut errors = vec![0.0; outputs.len()];
        errors[action] = error;
        // The chosen utility as the weights stand just before this update: it differs from
        // `outputs[action]` by what the previous update (learned after this step's forward
        // pass, lag 1) did to it.
        let before = replayed_all(net, &observations, t)[action];
        net.learn_errors(&errors, usize::from(next_out.is_some()))
            .map_err(|e| format!("trial {number}, decision {}: {e}", t + 1))?;
        let moved_target = match &next_out {
            Some(_) if trace => {
                let mut with_next = observations.clone();
                with_next.push(next.clone());
                let after = replayed_all(net, &with_next, t + 1);
                q.gamma * (best(&after) - best(next_out.as_deref().unwrap_or(&[])))
            }
            _ => 0.0,
        };
        if trace {
            let after = replayed_all(net, &observations, t)[action];
            let prev = if t == 0 {
                9
            } else {
                sensation(&observations[t - 1])
            };
            println!(
                "    {number:>4} {:>3} {prev}>{} a{action} {:>10.3e} {:>10.3e} {:>10.3e} {:>10.3e} {:>6.2} {:>6.2} {:>10.3e} {:>3}",
                t + 1,
                sensation(&obs),
                outputs[action],
                before,
                target,
                error,
                if error.abs() > 1e-12 {
                    (after - before) / error
                } else {
                    0.0
                },
                if error.abs() > 1e-12 {
                    (before - outputs[action]) / error
                } else {
                    0.0
                },
                moved_target,
                net.high_level_units()
            );
        }
        stats.decisions = t + 1;
        stats.max_error = stats.max_error.max(error.abs());
        let peak = outputs.iter().fold(0.0_f64, |m, u| m.max(u.abs()));
        stats.max_utility = stats.max_utility.max(peak);
        if error.abs() > 1e-9 {
            let after = replayed_all(net, &observations, t)[action];
            stats.max_k = stats.max_k.max((after - before) / error);
            stats.max_stale = stats
                .max_stale
                .max(((before - outputs[action]) / error).abs());
            let after_target = match &next_out {
                None => outcome.reward,
                Some(_) => {
                    let mut with_next = observations.clone();
                    with_next.push(next.clone());
                    let best = best(&replayed_all(net, &with_next, t + 1));
                    q_target(outcome.reward, q.gamma, Some(&[best]))
                }
            };
            stats.max_a = stats.max_a.max(((after_target - after) / error).abs());
        }
        if !peak.is_finite() || peak > 1e6 {
            if trace {
                println!("    largest weights: {}", largest_weights(net, 8));
            }
            return Err(format!("trial {number}: a utility reached {peak:.3e}"));
        }
        stats.rewarded |= outcome.reward > 0.0;
        match next_out {
            None => break,
            // As the learners do: the next decision's utilities as the weights now stand.
            Some(_) if !outcome.truncated && refresh.after(net) => outputs = net.refresh().to_vec(),
            Some(o) if !outcome.truncated => outputs = o,
            Some(_) => break,
        }
        observations.push(next.clone());
        obs = next;
    }
    stats.units = net.high_level_units();
    stats.most_repeats = counts.values().copied().max().unwrap_or(0);
    Ok(stats)
}

fn main() {
    let args = Args::parse();
    let (a, b) = args
        .seeds
        .split_once('-')
        .and_then(|(a, b)| Some((a.parse::<u64>().ok()?, b.parse::<u64>().ok()?)))
        .unwrap_or_else(|| {
            eprintln!("q_divergence: --seeds wants `a-b`, got `{}`", args.seeds);
            std::process::exit(2)
        });
    // The paper's fixed steps unless a flag names another rule: this example measures why
    // they diverge (the paper preset's default is stable steps, `--stable`).
    let mut config = PhasesConfig::paper().with_step_size(tth_core::StepSize::Fixed);
    if args.normalised {
        config.network.step_size = tth_core::StepSize::Normalised;
    }
    if args.bounded {
        config.network.step_size = tth_core::StepSize::Bounded;
    }
    if args.stable {
        config.network.step_size = tth_core::StepSize::Stable;
    }
    // As the learners: with stable steps, fresh errors after a coupled update only.
    let refresh = if args.fresh {
        Refresh::Every
    } else if args.coupled_only || (args.stable && !args.stale) {
        Refresh::Coupled
    } else {
        Refresh::Never
    };
    let (mut diverged, mut solved_runs, mut runs, mut largest_k) = (0, 0, 0, 0.0_f64);
    let sim = KheperaSetup::default().sim;
    for kind in Kind::ALL {
        for seed in a..=b {
            let family = generate_family(kind, args.events, seed).expect("a family");
            let maze = family.original.clone();
            let timing = grid_timing(&sim, maze.cell_mm);
            let mut env = GridEnv::new(maze, TrialRule::DEFAULT, timing);
            let mut net_config = config.network.clone();
            net_config.growth = config.utilities_growth.clone();
            let mut net = net_config.build().expect("the preset builds");
            let mut rng = stream(seed, EXPLORE_STREAM);
            let mut history = Vec::new();
            let mut end = format!("{} trials, no divergence", args.trials);
            let traced = args.trace.as_deref() == Some(&format!("{}:{seed}", kind.name()));
            if traced {
                println!(
                    "    trial   t s'>s act   Q_used    Q_now     target     error      k  stale  target_moved units"
                );
            }
            for number in 1..=args.trials {
                let trace = traced && number >= args.trace_from;
                match trial(
                    &mut net, &mut env, &config, &mut rng, number, refresh, trace,
                ) {
                    Ok(s) => history.push(s),
                    Err(e) => {
                        end = format!("diverged: {e}");
                        break;
                    }
                }
            }
            let rewarded = history.iter().filter(|s| s.rewarded).count();
            // The first trial whose largest effective step passed each bound: 1 (a state
            // learned at two decisions in a row, its second error stale by the first update)
            // and 2 (a single update).
            let first = |bound: f64| {
                history
                    .iter()
                    .position(|s| s.max_k > bound)
                    .map_or("-".to_string(), |i| (i + 1).to_string())
            };
            let first_reward = history
                .iter()
                .position(|s| s.rewarded)
                .map_or("-".to_string(), |i| (i + 1).to_string());
            println!(
                "  first rewarded trial {first_reward}; first trial with k > 1: {}, k > 2: {}",
                first(1.0 + 1e-9),
                first(2.0 + 1e-9)
            );
            let solved = greedy_rollout(
                &net,
                &mut env,
                Episode::default(),
                config.bootstrap.q.max_steps,
            )
            .is_ok_and(|r| r.solved());
            runs += 1;
            diverged += usize::from(end.starts_with("diverged"));
            solved_runs += usize::from(solved);
            largest_k = history.iter().fold(largest_k, |k, s| k.max(s.max_k));
            println!(
                "{} {} events seed {seed}: {end}; {rewarded} rewarded trials, greedy solves: {solved}",
                kind.name(),
                args.events
            );
            let from = if args.all {
                0
            } else {
                history.len().saturating_sub(10)
            };
            println!("  trial decisions most_repeats max_k stale max_|a| max_|err| max_|Q| units");
            for (i, s) in history.iter().enumerate().skip(from) {
                println!(
                    "  {:>5} {:>9} {:>12} {:>5.2} {:>5.2} {:>7.2} {:>9.3} {:>7.3} {:>5}",
                    i + 1,
                    s.decisions,
                    s.most_repeats,
                    s.max_k,
                    s.max_stale,
                    s.max_a,
                    s.max_error,
                    s.max_utility,
                    s.units
                );
            }
        }
    }
    println!(
        "{runs} runs: {diverged} diverged, greedy solves {solved_runs}, largest k {largest_k:.3}"
    );
}
