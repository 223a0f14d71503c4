//! One family's runs: each stage of the pipeline on the original and its changed versions,
//! and the verdict of each (the first stage that failed, and why).

use serde::Serialize;
use tth_khepera::follower::Event as Perceived;
use tth_khepera::paper::{
    Apprenticeship, KheperaSetup, MazeText, PaperError, PaperRun, Trails, follow_teacher,
};
use tth_khepera::run::grid_timing;
use tth_khepera::senses::{Senses, SensesReport};
use tth_khepera::world::SimConfig;
use tth_maze::GridEnv;
use tth_maze::family::{Change, Kind, generate_family};
use tth_maze::rule::TrialRule;
use tth_maze::{Maze, plan};
use tth_path::{PathEnv, PathTask};
use tth_rl::Environment;
use tth_rl::{PhasedRun, Preset};

/// One run of one stage.
#[derive(Debug, Clone, Serialize)]
pub struct Run {
    pub stage: &'static str,
    pub kind: Kind,
    pub events: usize,
    pub seed: u64,
    /// The maze run (sim) or the changed maze adapted to (abstract, khepera).
    pub maze: String,
    /// Which version: none for the original (sim only), else the change.
    pub change: Option<Change>,
    pub passed: bool,
    /// Where it failed: following, imitation, bootstrap, adaptation, original.
    pub failed_at: Option<&'static str>,
    pub message: String,
    pub imitation_epochs: Option<u64>,
    pub bootstrap_trials: Option<usize>,
    pub adaptation_trials: Option<usize>,
    /// High-level units after imitation, after bootstrapping and after adaptation (LTM's).
    pub units: [Option<usize>; 3],
    /// Whether one network can solve the original and the changed maze at all: their grids'
    /// decisions do not decide the same history differently (abstract and khepera only).
    pub both_solvable: Option<bool>,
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

/// A finished (or stopped) run of `stage` judged and recorded: the grid's and the
/// simulator's runs alike.
fn judged(
    stage: &'static str,
    base: &Run,
    (run, error): (PhasedRun, Option<(&'static str, String)>),
) -> Run {
    record(stage, base, Some(&run), judge(&run, error))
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

/// The simulated paper run of one pair, from the apprenticeship `a` on the original, before
/// any phase has run (the grid's run of the same pair starts from the same seed).
pub fn paper_run(
    original: &Maze,
    changed: &Maze,
    a: &Apprenticeship,
    setup: &KheperaSetup,
    seed: u64,
    preset: Preset,
) -> PaperRun {
    PaperRun {
        maze: MazeText::new(&original.name, original.to_text()),
        changed: MazeText::new(&changed.name, changed.to_text()),
        apprenticeship: a.clone(),
        run: PhasedRun::new(a.demonstration(), preset.config(), seed),
        trails: Trails::default(),
        env: setup.env,
    }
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
    let mut run = paper_run(original, changed, a, setup, seed, preset);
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
pub fn family_runs(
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
        let base = Run {
            both_solvable: both_solvable(changed),
            ..base(changed, Some(change))
        };
        if on("abstract") {
            let run = abstract_run(&fam.original, changed, seed, preset, rule, &setup.sim);
            runs.push(judged("abstract", &base, run));
        }
        if on("khepera") {
            runs.push(match apprenticeship.as_ref().expect("followed before") {
                Err(e) => record("khepera", &base, None, (Some("following"), e.to_string())),
                Ok(a) => {
                    let run = khepera_run(&fam.original, changed, a, setup, seed, preset);
                    judged("khepera", &base, run)
                }
            });
        }
    }
    runs
}
