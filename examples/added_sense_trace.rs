//! Trial by trial: why the paper's preset with `--add-sense corridor_length` keeps or loses
//! the original maze on an aliased generated pair, under each of the four combinations of
//! step rule (fixed, stable) and detour cut (on, off). The run is `tth paper --env abstract
//! --add-sense corridor_length`'s (the same phases, seed, rule and limits), with adaptation
//! driven here one trial at a time so that the original's greedy path can be judged after
//! every replay into LTM.
//!
//!     cargo run --release --example added_sense_trace -- [--kind corners --events 6
//!         --family 24 --change start --seed 1] [--quiet]

use clap::Parser;
use tth_core::StepSize;
use tth_input::Limits;
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::family::{Change, Kind, generate_family};
use tth_maze::{AddedSense, GridEnv, Maze, TrialRule};
use tth_path::PathTask;
use tth_rl::env::Episode;
use tth_rl::phases::{PhasesConfig, bootstrap_phase, imitation_phase};
use tth_rl::replay::StoredTrial;
use tth_rl::rng::stream;
use tth_rl::rollout::{Rollout, greedy_rollout};
use tth_rl::sensation::{add_input_columns, stored_path};
use tth_rl::trial::Trial;
use tth_rl::{ContinualLearner, Learner};

#[derive(Parser)]
struct Args {
    #[arg(long, default_value = "corners")]
    kind: String,
    #[arg(long, default_value_t = 6)]
    events: usize,
    #[arg(long, default_value_t = 24)]
    family: u64,
    #[arg(long, default_value = "start")]
    change: String,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// One line per combination.
    #[arg(long)]
    quiet: bool,
    /// Instead: every aliased pair of these family seeds (six kinds, 6 and 10 events, goal,
    /// wall and start changes, as plans/switch_back_sense.toml draws them) that the sense
    /// makes solvable, `A-B`, each combination's counts.
    #[arg(long)]
    pairs: Option<String>,
}

fn actions(r: &Rollout) -> Vec<usize> {
    r.rows.iter().map(|r| r.action).collect()
}

/// The first decision where `now` parts from `was` (its actions), if any.
fn parts(was: &[usize], now: &[usize]) -> Option<usize> {
    (0..was.len().max(now.len())).find(|&k| was.get(k) != now.get(k))
}

fn fmt(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:6.3}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// Every decision of `path`, one line each, behind `prefix`: its input, action and outputs.
fn print_rows(prefix: &str, path: &Rollout) {
    for (k, r) in path.rows.iter().enumerate() {
        println!(
            "  {prefix}d{} in [{}] a{} out [{}]",
            k + 1,
            fmt(&r.input),
            r.action,
            fmt(&r.outputs)
        );
    }
}

/// Where `success` meets the original's path at the same observation with another action.
fn overlaps(success: &StoredTrial, path: &Rollout) -> Vec<(usize, usize, usize, usize)> {
    let mut out = Vec::new();
    for (i, e) in success.steps.iter().enumerate() {
        for (k, r) in path.rows.iter().enumerate() {
            if r.input == e.observation {
                out.push((i, k, e.action, r.action));
            }
        }
    }
    out
}

struct Outcome {
    solved_at: Option<usize>,
    original_kept: bool,
    lost_at: Option<usize>,
    /// The original's greedy path at the end takes the actions it took when the sense joined.
    same_path: bool,
    /// Stopped by a non-finite utility.
    stopped: bool,
}

fn run(original: &Maze, changed: &Maze, config: &PhasesConfig, seed: u64, quiet: bool) -> Outcome {
    let timing = grid_timing(&KheperaSetup::default().sim, original.cell_mm);
    let rule = TrialRule::DEFAULT;
    let mut a = GridEnv::new(original.clone(), rule, timing);
    let mut b = GridEnv::new(changed.clone(), rule, timing);
    let demo = PathTask::from_maze(original).unwrap().demonstration();
    let (mut net, _) = imitation_phase(&mut a, &demo, config).unwrap();
    net.set_growth(config.utilities_growth.clone()).unwrap();
    let (mut net, bootstrap) =
        bootstrap_phase(net, &mut a, &demo, &config.bootstrap, seed).unwrap();
    let mut lesson = bootstrap.lesson(&demo);
    let sense = AddedSense::CorridorLength;
    let max_steps = config.continual.q.max_steps;
    let start = Episode::default();
    let first = add_input_columns(&mut net, sense.columns());
    a.add_sense(sense);
    b.add_sense(sense);
    let path = greedy_rollout(&net, &mut a, start, max_steps).unwrap();
    if lesson.is_some() && path.solved() {
        lesson = Some(stored_path(&path));
    }
    let was = actions(&path);
    if !quiet {
        println!("original's path with the sense (input {first} added):");
        print_rows("", &path);
        let cpath = greedy_rollout(&net, &mut b, start, max_steps).unwrap();
        println!(
            "changed maze's greedy path before adaptation (solved {}):",
            cpath.solved()
        );
        print_rows("", &cpath);
    }
    let mut learner = ContinualLearner::new(
        net,
        config.continual,
        stream(seed, tth_rl::phases::streams::ADAPTATION),
    )
    .unwrap();
    if let Some(lesson) = lesson {
        learner = learner.with_lesson(lesson);
    }
    let mut env_seeds = stream(seed, tth_rl::phases::streams::ADAPTATION_ENV);
    let mut out = Outcome {
        solved_at: None,
        original_kept: true,
        lost_at: None,
        same_path: false,
        stopped: false,
    };
    let mut replays = 0;
    for trial in 1..=config.adaptation_max_trials {
        let before = learner.clone();
        let Ok(record) = learner.trial(
            &mut b,
            Trial::new(trial).seeded(rand::RngExt::random(&mut env_seeds)),
        ) else {
            // Diverged (a non-finite utility): the run stops there, as a sweep's would.
            out.stopped = true;
            out.original_kept = false;
            return out;
        };
        let replayed = learner.replays().len() > replays;
        replays = learner.replays().len();
        let orig = greedy_rollout(learner.ltm(), &mut a, start, max_steps).unwrap();
        let now = actions(&orig);
        let kept = orig.solved();
        if replayed && !quiet {
            let rep = learner.replays().back().unwrap();
            let success = learner.successes().last().unwrap();
            println!(
                "trial {trial}: replay {:?}, {} successes, {} decisions (erased {}, cut {}, \
                 detour trials {}), sweeps {}, restarts {}, units {} ; original solved {kept}, \
                 parts at {:?}; changed greedy solved {}",
                rep.end,
                rep.successes,
                rep.decisions,
                rep.erased,
                rep.cut,
                rep.shortcut_trials,
                rep.sweeps,
                rep.restarts,
                rep.high_level_units,
                parts(&was, &now).map(|k| k + 1),
                greedy_rollout(learner.ltm(), &mut b, start, max_steps)
                    .unwrap()
                    .solved(),
            );
            let acts: Vec<usize> = success.steps.iter().map(|e| e.action).collect();
            println!("    success actions {acts:?}");
            for (i, k, sa, oa) in overlaps(success, &path) {
                println!(
                    "    success d{} = original d{} observation; actions {sa} vs {oa}",
                    i + 1,
                    k + 1
                );
            }
            if let Some(k) = parts(&was, &now) {
                let old = greedy_rollout(before.ltm(), &mut a, start, max_steps).unwrap();
                if let (Some(o), Some(n)) = (old.rows.get(k), orig.rows.get(k)) {
                    println!(
                        "    at d{}: in [{}]\n      before out [{}]\n      after  out [{}]",
                        k + 1,
                        fmt(&n.input),
                        fmt(&o.outputs),
                        fmt(&n.outputs)
                    );
                }
            }
        }
        if !kept && out.lost_at.is_none() {
            out.lost_at = Some(trial);
        }
        if record.solved && learner.greedy(&mut b, start, max_steps).unwrap().solved() {
            out.solved_at = Some(trial);
            break;
        }
    }
    let end = greedy_rollout(learner.ltm(), &mut a, start, max_steps).unwrap();
    out.original_kept = end.solved();
    out.same_path = actions(&end) == was;
    if !quiet {
        println!(
            "original's path at the end: actions {:?} (before {was:?}), solved {}",
            actions(&end),
            end.solved()
        );
        let cend = greedy_rollout(learner.ltm(), &mut b, start, max_steps).unwrap();
        println!(
            "changed maze's path at the end: actions {:?}, solved {}",
            actions(&cend),
            cend.solved()
        );
        print_rows("c ", &cend);
        print_rows("o ", &end);
    }
    out
}

const COMBINATIONS: [(StepSize, bool); 4] = [
    (StepSize::Stable, true),
    (StepSize::Stable, false),
    (StepSize::Fixed, true),
    (StepSize::Fixed, false),
];

fn config(step: StepSize, cut: bool) -> PhasesConfig {
    let mut config = PhasesConfig::paper().with_step_size(step);
    config.continual.cut_detours = cut;
    let limits = Limits::DEFAULT;
    config.network.growth = limits.cap_growth(config.network.growth);
    config.utilities_growth = limits.cap_growth(config.utilities_growth);
    config
}

fn pairs(seeds: &str, seed: u64) {
    let (a, b) = seeds.split_once('-').unwrap_or((seeds, seeds));
    let seeds = a.parse::<u64>().unwrap()..=b.parse::<u64>().unwrap();
    let sense = [AddedSense::CorridorLength];
    let mut found = Vec::new();
    for kind in Kind::ALL {
        for events in [6, 10] {
            for s in seeds.clone() {
                let f = generate_family(kind, events, s).unwrap();
                for c in Change::ALL {
                    let b = f.get(Some(c));
                    let aliased = tth_maze::sense::sensed_conflict(
                        &f.original,
                        b,
                        &[],
                        tth_maze::sense::LONG_CORRIDOR_CELLS,
                    );
                    let parted =
                        tth_maze::sense::solvable_with(&[f.original.clone(), b.clone()], &sense);
                    if matches!(aliased, Ok(Some(_))) && parted == Ok(true) {
                        found.push((
                            format!("{}-{events}-{s}-{}", kind.name(), c.name()),
                            f.original.clone(),
                            b.clone(),
                        ));
                    }
                }
            }
        }
    }
    println!("{} pairs the sense parts", found.len());
    let robust = {
        let mut c = PhasesConfig::robust();
        let limits = Limits::DEFAULT;
        c.network.growth = limits.cap_growth(c.network.growth);
        c.utilities_growth = limits.cap_growth(c.utilities_growth);
        c
    };
    let rows = COMBINATIONS
        .iter()
        .map(|&(step, cut)| {
            (
                format!("paper, {step:?} steps, cut {cut}"),
                config(step, cut),
            )
        })
        .chain([("robust (its defaults)".to_string(), robust)]);
    for (label, config) in rows {
        let (mut learned, mut kept, mut same, mut stopped) = (0, 0, 0, 0);
        let mut lost = Vec::new();
        let t0 = std::time::Instant::now();
        for (name, a, b) in &found {
            let o = run(a, b, &config, seed, true);
            learned += usize::from(o.solved_at.is_some());
            kept += usize::from(o.original_kept);
            same += usize::from(o.same_path);
            stopped += usize::from(o.stopped);
            if !o.original_kept {
                lost.push(name.clone());
            }
        }
        println!(
            "{label}: changed learned {learned}/{n}, original kept {kept}/{n} \
             (its path unchanged {same}/{n}), stopped by divergence {stopped}; {:.1} s; lost: {}",
            t0.elapsed().as_secs_f64(),
            lost.join(" "),
            n = found.len()
        );
    }
}

fn main() {
    let args = Args::parse();
    if let Some(seeds) = &args.pairs {
        pairs(seeds, args.seed);
        return;
    }
    let kind = Kind::ALL
        .into_iter()
        .find(|k| k.name() == args.kind)
        .expect("a kind");
    let change = Change::ALL
        .into_iter()
        .find(|c| c.name() == args.change)
        .expect("a change");
    let family = generate_family(kind, args.events, args.family).expect("generated");
    let (original, changed) = (&family.original, family.get(Some(change)));
    for (step, cut) in COMBINATIONS {
        let config = config(step, cut);
        println!("== {step:?} steps, cut {cut}");
        let o = run(original, changed, &config, args.seed, args.quiet);
        println!(
            "   changed solved at {:?}; original kept {} (first lost after trial {:?})",
            o.solved_at, o.original_kept, o.lost_at
        );
    }
}
