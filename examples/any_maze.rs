//! The measuring stick of "any maze": generated families of every kind and event count, each
//! original with its three changed versions (goal, a wall, start moved), through the three
//! stages of the pipeline:
//!
//! - `sim`: the learner follows the teacher (as `tth sim`) and every perceived event must equal
//!   the grid's; run on the original and on each changed version;
//! - `abstract`: the paper on the decision-level task of the grids (as `tth paper --env
//!   abstract --maze A.maze --changed B.maze`): imitation converged, bootstrapping converged,
//!   adaptation solved the changed maze, the original still solved; one run per change;
//! - `khepera`: the same four in the simulator (as `tth paper`), from the demonstration the
//!   learner recorded behind the teacher in the original.
//!
//!     cargo run --release --example any_maze -- --json any-maze.json
//!
//! Perception is trained once for `--training-seed` (on other generated families, their family
//! seeds drawn from the training seed's streams, never these) and shared by every run. Each
//! run's own seed is the family's seed. Prints the table by kind and event count, and the failures by stage with
//! their messages.

use clap::Parser;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::collections::BTreeMap;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use tth_khepera::env::EnvConfig;
use tth_khepera::follower::Event as Perceived;
use tth_khepera::paper::{
    Apprenticeship, KheperaSetup, MazeText, PaperError, PaperRun, Trails, follow_teacher,
};
use tth_khepera::run::grid_timing;
use tth_khepera::senses::{Senses, SensesReport};
use tth_khepera::training::train_senses;
use tth_khepera::world::SimConfig;
use tth_maze::GridEnv;
use tth_maze::family::{Change, Kind, generate_family};
use tth_maze::rule::TrialRule;
use tth_maze::{Maze, plan};
use tth_path::{PathEnv, PathTask};
use tth_rl::Environment;
use tth_rl::{PhasedRun, Preset};

#[derive(Debug, Parser)]
struct Args {
    /// Kinds of maze (default: all six).
    #[arg(long, value_delimiter = ',')]
    kinds: Vec<String>,
    /// Event counts.
    #[arg(long, value_delimiter = ',', default_values_t = [4, 6, 8, 10, 12, 14, 16])]
    events: Vec<usize>,
    /// Family seeds.
    #[arg(long, value_delimiter = ',', default_values_t = [1, 2, 3, 4, 5])]
    seeds: Vec<u64>,
    /// The seed perception is trained with.
    #[arg(long, default_value_t = 1)]
    training_seed: u64,
    /// Stages to run: sim, abstract, khepera.
    #[arg(long, value_delimiter = ',', default_values_t = ["sim".to_string(), "abstract".to_string(), "khepera".to_string()])]
    stages: Vec<String>,
    /// Families run at the same time.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Writes every run as JSON to this file.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
    /// The learners' parameters: `paper` (the paper's) or `robust`.
    #[arg(long, default_value = "paper", value_parser = parse_preset)]
    preset: Preset,
    /// How a trial ends, on the grid and in the simulator: `paper` (at `stop`, a collision or
    /// the budget) or `no-progress` (not the paper's).
    #[arg(long, default_value = TrialRule::DEFAULT.name(), value_parser = parse_rule)]
    trial_rule: TrialRule,
}

fn parse_rule(name: &str) -> Result<TrialRule, String> {
    TrialRule::from_name(name)
        .ok_or_else(|| format!("no trial rule `{name}` (paper or no-progress)"))
}

fn parse_preset(name: &str) -> Result<Preset, String> {
    Preset::from_name(name).ok_or_else(|| format!("no preset `{name}` (paper or robust)"))
}

/// One run of one stage.
#[derive(Debug, Clone, Serialize)]
struct Run {
    stage: &'static str,
    kind: Kind,
    events: usize,
    seed: u64,
    /// The maze run (sim) or the changed maze adapted to (abstract, khepera).
    maze: String,
    /// Which version: none for the original (sim only), else the change.
    change: Option<Change>,
    passed: bool,
    /// Where it failed: following, imitation, bootstrap, adaptation, original.
    failed_at: Option<&'static str>,
    message: String,
    imitation_epochs: Option<u64>,
    bootstrap_trials: Option<usize>,
    adaptation_trials: Option<usize>,
    /// High-level units after imitation, after bootstrapping and after adaptation (LTM's).
    units: [Option<usize>; 3],
    /// Whether one network can solve the original and the changed maze at all: their grids'
    /// decisions do not decide the same history differently (abstract and khepera only).
    both_solvable: Option<bool>,
}

fn pairs_of_grid(maze: &Maze) -> Vec<(String, String)> {
    plan(maze)
        .unwrap_or_default()
        .iter()
        .map(|e| (e.sensation.name().into(), e.action.name().into()))
        .collect()
}

fn pairs_perceived(events: &[Perceived]) -> Vec<(String, String)> {
    events
        .iter()
        .map(|e| (e.sensation.name().into(), e.action.name().into()))
        .collect()
}

/// Why perceived events differ from the grid's, or `None` if they are equal.
fn difference(got: &[(String, String)], want: &[(String, String)]) -> Option<String> {
    let first = got.iter().zip(want).position(|(g, w)| g != w);
    match first {
        Some(t) => Some(format!(
            "event {} perceived {} {}, the grid's {} {}",
            t + 1,
            got[t].0,
            got[t].1,
            want[t].0,
            want[t].1
        )),
        None if got.len() != want.len() => Some(format!(
            "{} events perceived, the grid has {}",
            got.len(),
            want.len()
        )),
        None => None,
    }
}

/// The four stages of a finished (or stopped) paper run: the first one that failed.
fn judge(run: &PhasedRun, error: Option<(&'static str, String)>) -> (Option<&'static str>, String) {
    if let Some((phase, reason)) = error {
        return (Some(phase), reason);
    }
    let Some(outcome) = run.outcome() else {
        return (Some("imitation"), "the run ended early".into());
    };
    let boot = &outcome.bootstrap;
    let adapt = &outcome.adaptation;
    if boot.converged_at.is_none() {
        (
            Some("bootstrap"),
            format!("did not converge in {} trials", boot.log.len()),
        )
    } else if adapt.solved_at.is_none() {
        (
            Some("adaptation"),
            format!("not solved in {} trials", adapt.log.len()),
        )
    } else if !adapt.solves_earlier.iter().all(|s| *s) {
        (
            Some("original"),
            "the original maze is no longer solved".into(),
        )
    } else {
        (None, String::new())
    }
}

fn record(
    stage: &'static str,
    base: &Run,
    run: Option<&PhasedRun>,
    verdict: (Option<&'static str>, String),
) -> Run {
    let imitation_epochs = run
        .and_then(|r| r.imitation.as_ref())
        .map(|(_, o)| o.train.epochs);
    let bootstrap_trials = run
        .and_then(|r| r.bootstrap.as_ref())
        .map(|(_, o)| o.log.len());
    let adaptation_trials = run.and_then(|r| r.adaptation.as_ref()).map(|o| o.log.len());
    let units = [
        run.and_then(|r| r.imitation.as_ref())
            .map(|(n, _)| n.high_level_units()),
        run.and_then(|r| r.bootstrap.as_ref())
            .map(|(n, _)| n.high_level_units()),
        run.and_then(|r| r.adaptation.as_ref())
            .map(|o| o.learner.ltm().high_level_units()),
    ];
    Run {
        stage,
        passed: verdict.0.is_none(),
        failed_at: verdict.0,
        message: verdict.1,
        imitation_epochs,
        bootstrap_trials,
        adaptation_trials,
        units,
        ..base.clone()
    }
}

/// The paper as `tth paper --env abstract` runs it under `rule`: on the grids themselves
/// under the paper's rule, each behaviour timed as the simulated robot's; on the
/// decision-level tasks of the grids under `no-progress`.
fn abstract_run(
    original: &Maze,
    changed: &Maze,
    seed: u64,
    preset: Preset,
    rule: TrialRule,
    sim: &SimConfig,
) -> (PhasedRun, Option<(&'static str, String)>) {
    let task = |m: &Maze| PathTask::from_maze(m).expect("generated mazes are solvable");
    let first = task(original);
    let mut run = PhasedRun::new(first.demonstration(), preset.config(), seed);
    let env = |m: &Maze| -> Box<dyn Environment> {
        match rule {
            TrialRule::NoProgress => Box::new(PathEnv::new(task(m))),
            _ => Box::new(GridEnv::new(m.clone(), rule, grid_timing(sim, m.cell_mm))),
        }
    };
    let (mut a, mut b) = (env(original), env(changed));
    while let Some(phase) = run.next_phase() {
        if let Err(e) = run.advance(a.as_mut(), b.as_mut()) {
            return (run, Some((phase.name(), e.to_string())));
        }
    }
    (run, None)
}

/// The paper in the simulator, from an apprenticeship already recorded.
fn khepera_run(
    original: &Maze,
    changed: &Maze,
    a: &Apprenticeship,
    setup: &KheperaSetup,
    seed: u64,
    preset: Preset,
) -> (PhasedRun, Option<(&'static str, String)>) {
    let mut run = PaperRun {
        maze: MazeText::new(&original.name, original.to_text()),
        changed: MazeText::new(&changed.name, changed.to_text()),
        apprenticeship: a.clone(),
        run: PhasedRun::new(a.demonstration(), preset.config(), seed),
        trails: Trails::default(),
        env: setup.env,
    };
    let mut worlds = match run.worlds(setup) {
        Ok(w) => w,
        Err(e) => return (run.run, Some(("following", e.to_string()))),
    };
    loop {
        let phase = run.run.next_phase().map_or("adaptation", |p| p.name());
        match run.advance(&mut worlds) {
            Ok(Some(_)) => {}
            Ok(None) => return (run.run, None),
            Err(PaperError::Phase { reason, .. }) => return (run.run, Some((phase, reason))),
            Err(e) => return (run.run, Some((phase, e.to_string()))),
        }
    }
}

/// Every run of one family.
fn family_runs(
    kind: Kind,
    events: usize,
    seed: u64,
    stages: &[String],
    senses: Option<&(Senses, SensesReport)>,
    setup: &KheperaSetup,
    (preset, rule): (Preset, TrialRule),
) -> Vec<Run> {
    let on = |s: &str| stages.iter().any(|x| x == s);
    let fam = match generate_family(kind, events, seed) {
        Ok(f) => f,
        Err(e) => panic!("the generator failed: {e}"),
    };
    let base = |maze: &Maze, change: Option<Change>| Run {
        stage: "",
        kind,
        events,
        seed,
        maze: maze.name.clone(),
        change,
        passed: false,
        failed_at: None,
        message: String::new(),
        imitation_epochs: None,
        bootstrap_trials: None,
        adaptation_trials: None,
        units: [None; 3],
        both_solvable: None,
    };
    let demo = |m: &Maze| {
        PathTask::from_maze(m)
            .expect("generated mazes are solvable")
            .demonstration()
    };
    let both_solvable = |m: &Maze| Some(demo(&fam.original).conflict_with(&demo(m)).is_none());
    let mut runs = Vec::new();
    let mut apprenticeship = None;
    if let Some((senses, report)) = senses {
        for change in [
            None,
            Some(Change::Goal),
            Some(Change::Wall),
            Some(Change::Start),
        ] {
            let maze = fam.get(change);
            let followed = follow_teacher(maze, setup, senses.clone(), *report, seed);
            let verdict = match &followed {
                Err(e) => (Some("following"), e.to_string()),
                Ok(a) => match difference(&pairs_perceived(&a.events), &pairs_of_grid(maze)) {
                    Some(d) => (Some("perception"), d),
                    None => (None, String::new()),
                },
            };
            if on("sim") {
                runs.push(record("sim", &base(maze, change), None, verdict));
            }
            if change.is_none() {
                apprenticeship = Some(followed);
            }
        }
    }
    for change in Change::ALL {
        let changed = fam.get(Some(change));
        let base = |maze: &Maze, change| Run {
            both_solvable: both_solvable(maze),
            ..base(maze, change)
        };
        if on("abstract") {
            let (run, error) = abstract_run(&fam.original, changed, seed, preset, rule, &setup.sim);
            runs.push(record(
                "abstract",
                &base(changed, Some(change)),
                Some(&run),
                judge(&run, error),
            ));
        }
        if on("khepera") {
            let r = match apprenticeship.as_ref().expect("followed before") {
                Err(e) => record(
                    "khepera",
                    &base(changed, Some(change)),
                    None,
                    (Some("following"), e.to_string()),
                ),
                Ok(a) => {
                    let (run, error) = khepera_run(&fam.original, changed, a, setup, seed, preset);
                    record(
                        "khepera",
                        &base(changed, Some(change)),
                        Some(&run),
                        judge(&run, error),
                    )
                }
            };
            runs.push(r);
        }
    }
    runs
}

/// A failure message without what differs from run to run (the maze's name in backticks,
/// details in parentheses, the event's number), so that alike failures count together.
fn gist(message: &str) -> String {
    let mut out = String::new();
    let mut depth = 0usize;
    let mut quoted = false;
    for ch in message.chars() {
        match ch {
            '`' => {
                quoted = !quoted;
                if quoted {
                    out.push_str("<maze>");
                }
            }
            '(' => depth += 1,
            ')' => depth = depth.saturating_sub(1),
            _ if quoted || depth > 0 => {}
            _ => out.push(ch),
        }
    }
    let out = out
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .replace(" :", ":");
    match out.strip_prefix("event ") {
        Some(rest) => format!(
            "an event{}",
            rest.trim_start_matches(|c: char| c.is_ascii_digit())
        ),
        None => out,
    }
}

/// `passed/total`, with the percentage when `percent`.
fn share(passed: usize, total: usize, percent: bool) -> String {
    match total {
        0 => "-".into(),
        _ if percent => format!("{passed}/{total} ({} %)", percentage(passed, total)),
        _ => format!("{passed}/{total}"),
    }
}

/// Whole percent, except where rounding would claim all or none of a share that is neither:
/// 836 of 840 is 99.5 %, not 100 %.
fn percentage(passed: usize, total: usize) -> String {
    let p = 100.0 * passed as f64 / total as f64;
    if (passed < total && p >= 99.5) || (passed > 0 && p < 0.5) {
        format!("{p:.1}")
    } else {
        format!("{p:.0}")
    }
}

/// What each stage's table says a run passed.
fn stage_title(stage: &str) -> &'static str {
    match stage {
        "sim" => {
            "`tth sim`: every perceived event equal to the grid's (original and three changed versions)"
        }
        "abstract" => {
            "`tth paper --env abstract`: imitation, bootstrap, adaptation, original still solved (one run per change)"
        }
        _ => "`tth paper` in the simulator: the same four (one run per change)",
    }
}

/// Passed of total for the runs `pick` takes.
fn tally(runs: &[&Run], percent: bool, pick: impl Fn(&Run) -> bool) -> String {
    let of: Vec<&&Run> = runs.iter().filter(|r| pick(r)).collect();
    share(of.iter().filter(|r| r.passed).count(), of.len(), percent)
}

/// Whether bootstrapping converged within 3 trials per event of the original's path.
fn quick_bootstrap(r: &Run) -> bool {
    let converged = !matches!(r.failed_at, Some("following" | "imitation" | "bootstrap"));
    converged && r.bootstrap_trials.is_some_and(|t| t <= 3 * r.events)
}

/// Kinds down, event counts across (and all of them together): `cell` of the runs in each,
/// with a percentage in the last column.
fn table(of: &[&Run], kinds: &[Kind], events: &[usize], cell: &dyn Fn(&[&Run], bool) -> String) {
    let head: Vec<String> = events.iter().map(|e| format!("{e} events")).collect();
    println!("| kind | {} | all |", head.join(" | "));
    println!("|---|{}---|", "---|".repeat(events.len()));
    for kind in kinds.iter().map(Some).chain([None]) {
        let of_kind: Vec<&Run> = (of.iter().copied())
            .filter(|r| kind.is_none_or(|k| r.kind == *k))
            .collect();
        let cells: Vec<String> = events
            .iter()
            .map(|e| {
                let these: Vec<&Run> = of_kind.iter().copied().filter(|r| r.events == *e).collect();
                cell(&these, false)
            })
            .collect();
        let label = kind.map_or("**every kind**".to_string(), |k| k.to_string());
        println!(
            "| {label} | {} | {} |",
            cells.join(" | "),
            cell(&of_kind, true)
        );
    }
    println!();
}

/// One table per stage: kinds down, event counts across; for the paper's stages also the
/// pairs one network can solve, and the bootstrapping and adaptation budgets.
fn print_tables(runs: &[Run], stages: &[&'static str], adaptation_budget: usize) {
    let mut kinds: Vec<Kind> = runs.iter().map(|r| r.kind).collect();
    kinds.dedup();
    let mut events: Vec<usize> = runs.iter().map(|r| r.events).collect();
    events.sort_unstable();
    events.dedup();
    for stage in stages {
        let of: Vec<&Run> = runs.iter().filter(|r| r.stage == *stage).collect();
        let show = |cell: &dyn Fn(&[&Run], bool) -> String| table(&of, &kinds, &events, cell);
        println!("{}\n", stage_title(stage));
        show(&|these, pct| tally(these, pct, |_| true));
        if *stage == "sim" {
            continue;
        }
        let impossible = of.iter().filter(|r| r.both_solvable == Some(false)).count();
        println!(
            "{stage}, the same four where one network can solve both mazes of the pair \
             (`Demonstration::conflict_with`: no two decisions after the same observations ask \
             for different actions; none can in {impossible} of {} pairs), passed of such pairs:\n",
            of.len()
        );
        show(&|these, pct| tally(these, pct, |r| r.both_solvable == Some(true)));
        println!(
            "{stage}: bootstrapping converged within 3 trials per event of the original (mazes, \
             counted once per change), and the most adaptation trials of a run (budget \
             {adaptation_budget}):\n"
        );
        show(&|these, pct| {
            let quick = these.iter().filter(|r| quick_bootstrap(r)).count();
            let most = these.iter().filter_map(|r| r.adaptation_trials).max();
            format!("{}, {}", share(quick, these.len(), pct), most.unwrap_or(0))
        });
        println!(
            "{stage}: adaptation trials of the completed runs where one network can solve both \
             mazes (median, 90th percentile, most), and high-level units grown in bootstrapping \
             and in adaptation (means):\n"
        );
        show(&|these, _| {
            let done: Vec<&&Run> = these
                .iter()
                .filter(|r| r.passed && r.both_solvable == Some(true))
                .collect();
            let mut trials: Vec<usize> = done.iter().filter_map(|r| r.adaptation_trials).collect();
            trials.sort_unstable();
            let grown = |i: usize| {
                let d: Vec<f64> = done
                    .iter()
                    .filter_map(|r| Some(r.units[i + 1]? as f64 - r.units[i]? as f64))
                    .collect();
                if d.is_empty() {
                    0.0
                } else {
                    d.iter().sum::<f64>() / d.len() as f64
                }
            };
            match trials.len() {
                0 => "-".into(),
                n => format!(
                    "{}/{}/{}; +{:.1} +{:.1}",
                    trials[(n - 1) / 2],
                    trials[((n as f64 * 0.9).ceil() as usize).clamp(1, n) - 1],
                    trials[n - 1],
                    grown(0),
                    grown(1)
                ),
            }
        });
    }
    let all: Vec<&Run> = runs.iter().collect();
    for s in stages {
        let versions: Vec<String> = [
            None,
            Some(Change::Goal),
            Some(Change::Wall),
            Some(Change::Start),
        ]
        .into_iter()
        .filter(|c| s == &"sim" || c.is_some())
        .map(|c| {
            let name = c.map_or("original".to_string(), |c| format!("{} moved", c.name()));
            format!(
                "{name} {}",
                tally(&all, true, |r| r.stage == *s && r.change == c)
            )
        })
        .collect();
        println!("{s} by version: {}", versions.join(", "));
    }
    println!("\nFailures by stage (count, then the messages, most frequent first):");
    for s in stages {
        let mut by_stage: BTreeMap<&str, BTreeMap<String, usize>> = BTreeMap::new();
        for r in runs.iter().filter(|r| r.stage == *s && !r.passed) {
            let stage = r.failed_at.unwrap_or("?");
            *by_stage
                .entry(stage)
                .or_default()
                .entry(gist(&r.message))
                .or_default() += 1;
        }
        for (stage, messages) in by_stage {
            let n: usize = messages.values().sum();
            let mut m: Vec<(String, usize)> = messages.into_iter().collect();
            m.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
            let shown: Vec<String> = m
                .iter()
                .take(4)
                .map(|(msg, k)| format!("{k} x \"{msg}\""))
                .collect();
            let more = if m.len() > 4 {
                format!("; {} other messages", m.len() - 4)
            } else {
                String::new()
            };
            println!("- {s}, {stage}: {n} runs: {}{more}", shown.join("; "));
        }
    }
}

fn main() {
    let args = Args::parse();
    let kinds: Vec<Kind> = if args.kinds.is_empty() {
        Kind::ALL.to_vec()
    } else {
        args.kinds
            .iter()
            .map(|k| Kind::from_name(k).unwrap_or_else(|| panic!("unknown kind {k}")))
            .collect()
    };
    let stages: Vec<&'static str> = ["sim", "abstract", "khepera"]
        .into_iter()
        .filter(|s| args.stages.iter().any(|x| x == s))
        .collect();
    let started = std::time::Instant::now();
    let setup = KheperaSetup {
        env: EnvConfig::for_rule(args.trial_rule),
        ..KheperaSetup::default()
    };
    let needs_senses = stages.iter().any(|s| *s != "abstract");
    let senses = needs_senses.then(|| train_senses(args.training_seed, &setup.sim));
    let mut jobs: Vec<(Kind, usize, u64)> = Vec::new();
    for &k in &kinds {
        for &e in &args.events {
            jobs.extend(args.seeds.iter().map(|&s| (k, e, s)));
        }
    }
    let bar = ProgressBar::new(jobs.len() as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} families {pos}/{len} [{bar:30}] ({elapsed}, {eta} left)",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    let next = AtomicUsize::new(0);
    let done: Mutex<Vec<(usize, Vec<Run>)>> = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..args.jobs.max(1) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&(kind, events, seed)) = jobs.get(i) else {
                        break;
                    };
                    let runs = family_runs(
                        kind,
                        events,
                        seed,
                        &args.stages,
                        senses.as_ref(),
                        &setup,
                        (args.preset, args.trial_rule),
                    );
                    done.lock().expect("no worker panicked").push((i, runs));
                    bar.inc(1);
                }
            });
        }
    });
    bar.finish_and_clear();
    println!(
        "preset: {}, trial rule: {}\n",
        args.preset.name(),
        args.trial_rule.name()
    );
    let mut done = done.into_inner().expect("no worker panicked");
    done.sort_by_key(|(i, _)| *i);
    let runs: Vec<Run> = done.into_iter().flat_map(|(_, r)| r).collect();
    if let Some((_, report)) = &senses {
        println!(
            "perception trained with seed {}: light {:.1} %, turn recall {:.1} % ({} false) on held-out generated mazes\n",
            args.training_seed,
            100.0 * report.light_accuracy,
            100.0 * report.turn_recall,
            report.false_detections
        );
    }
    print_tables(&runs, &stages, args.preset.config().adaptation_max_trials);
    println!(
        "\n({} runs of {} families in {:.0} s)",
        runs.len(),
        jobs.len(),
        started.elapsed().as_secs_f64()
    );
    if let Some(path) = &args.json {
        let text = serde_json::to_string_pretty(&runs).expect("runs serialise");
        std::fs::write(path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
}
