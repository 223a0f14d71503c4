//! One run: a learner through its task sequence, each task learned after the last, every task
//! judged after each (the accuracy matrix), earlier tasks relearned on a copy where the plan
//! asks. The world is the decision-level task of each maze or the simulator; a simulated run
//! perceives with senses trained once per perception seed and shared by every run.

use crate::learner::LearnerState;
use crate::plan::{EnvKind, MidlifeAction, RunSpec};
use crate::record::{AddedActionRecord, AddedSenseRecord, RunRecord, Versions};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use std::time::Instant;
use tth_khepera::env::EnvConfig;
use tth_khepera::paper::{KheperaSetup, environment, follow_teacher};
use tth_khepera::run::grid_timing;
use tth_khepera::senses::{Senses, SensesReport};
use tth_khepera::training::senses_for;
use tth_maze::TrialRule;
use tth_maze::sensed_phases::GainsSense;
use tth_maze::{AddedAction, AddedSense, Aliasing, GridEnv, Maze, fewest_for_mazes, parse_maze};
use tth_path::{PathEnv, PathTask};
use tth_rl::{Demonstration, Environment};

/// What runs share: the simulator's set-up and the trained senses.
#[derive(Debug, Default)]
pub struct Context {
    pub setup: KheperaSetup,
    senses: Mutex<HashMap<u64, Arc<(Senses, SensesReport)>>>,
    /// The fewest units found per list of maze texts (a sequence's prefix), so each pair or
    /// sequence is fitted once however many learners and seeds run it.
    fewest: Mutex<HashMap<Vec<String>, Option<usize>>>,
    /// Every learner judges its greedy path after every trial afresh
    /// ([`LearnerState::judging_always`]).
    judge_always: bool,
}

impl Context {
    /// A context whose runs judge every greedy path afresh: the same records, slower (what
    /// the test of the kept judgements compares with).
    pub fn judging_always() -> Self {
        Context {
            judge_always: true,
            ..Context::default()
        }
    }
}

impl Context {
    /// The senses trained with `seed` (the built-in ones for seed 1, else trained at the first
    /// call; then shared).
    pub fn senses(&self, seed: u64) -> Arc<(Senses, SensesReport)> {
        let mut cache = self.senses.lock().unwrap_or_else(|e| e.into_inner());
        Arc::clone(
            cache
                .entry(seed)
                .or_insert_with(|| Arc::new(senses_for(seed, &self.setup.sim))),
        )
    }
}

impl Context {
    /// `fewest_units[j]` for the run's mazes: the fewest units for tasks `0..=j`, each prefix
    /// fitted once per context (the search runs outside the lock: two threads may fit the same
    /// prefix, with the same result). `None` if a maze cannot be read or has no way to a goal.
    pub fn fewest_units(&self, spec: &RunSpec) -> Option<Vec<Option<usize>>> {
        let mazes: Vec<Maze> = spec
            .mazes
            .iter()
            .map(|m| parse_maze(&m.text).ok())
            .collect::<Option<_>>()?;
        let texts: Vec<String> = spec.mazes.iter().map(|m| m.text.clone()).collect();
        (1..=mazes.len())
            .map(|n| {
                let key = texts[..n].to_vec();
                let lock = || self.fewest.lock().unwrap_or_else(|e| e.into_inner());
                if let Some(&found) = lock().get(&key) {
                    return Some(found);
                }
                let found = fewest_for_mazes(&mazes[..n]).ok()?.units;
                lock().insert(key, found);
                Some(found)
            })
            .collect()
    }
}

/// A task's world and how to get the teacher's demonstration of it.
struct Task {
    maze: Maze,
    env: Box<dyn Environment>,
}

/// The run's tasks, with `added` behaviours (on the grids) and `senses` gained in mid-life
/// (on the grids and in the simulator, read there from the robot's odometry).
fn tasks(
    spec: &RunSpec,
    ctx: &Context,
    added: &[AddedAction],
    senses: &[AddedSense],
) -> Result<Vec<Task>, String> {
    let e = &spec.entry;
    spec.mazes
        .iter()
        .map(|m| {
            let maze = parse_maze(&m.text).map_err(|err| format!("{}:{err}", m.name))?;
            let grid = e.add_action.is_some() || e.add_sense.is_some();
            let env: Box<dyn Environment> = match (e.env, e.rule()) {
                // The decision-level task, as before the grid: any wrong action ends the trial.
                (EnvKind::Abstract, TrialRule::NoProgress) if !grid => Box::new(PathEnv::new(
                    PathTask::from_maze(&maze).ok_or(format!("{}: no way to the goal", m.name))?,
                )),
                (EnvKind::Abstract, rule) => {
                    let timing = grid_timing(&ctx.setup.sim, maze.cell_mm);
                    let env = GridEnv::new(maze.clone(), rule, timing).with_actions(added);
                    Box::new(env.with_senses(senses))
                }
                (EnvKind::Khepera, rule) => {
                    let trained = ctx.senses(e.perception_seed.unwrap_or(1));
                    let setup = KheperaSetup {
                        env: EnvConfig::for_rule(rule),
                        ..ctx.setup.clone()
                    };
                    Box::new(environment(&maze, &setup, &trained.0).with_senses(senses))
                }
            };
            Ok(Task { maze, env })
        })
        .collect()
}

/// The teacher's demonstration of `maze`: the grid's events on the decision-level task, the
/// events the learner perceived behind the teacher in the simulator.
fn demonstration(spec: &RunSpec, ctx: &Context, maze: &Maze) -> Result<Demonstration, String> {
    let e = &spec.entry;
    match e.env {
        EnvKind::Abstract => PathTask::from_maze(maze)
            .map(|t| t.demonstration())
            .ok_or(format!("{}: no way to the goal", maze.name)),
        EnvKind::Khepera => {
            let senses = ctx.senses(e.perception_seed.unwrap_or(1));
            follow_teacher(maze, &ctx.setup, senses.0.clone(), senses.1, e.seed)
                .map(|a| a.demonstration())
                .map_err(|err| err.to_string())
        }
    }
}

/// Whether one network on the events can solve every task of the run (the grids' optimal
/// paths; in the simulator too, where the learner perceives them through its senses).
fn aliasing(spec: &RunSpec) -> Option<Aliasing> {
    let mazes: Vec<Maze> = spec
        .mazes
        .iter()
        .map(|m| parse_maze(&m.text).ok())
        .collect::<Option<_>>()?;
    Aliasing::of_mazes(&mazes).ok()
}

/// Runs `spec` to its end (or its first error, recorded) and returns its record.
pub fn run(spec: &RunSpec, plan_hash: &str, ctx: &Context) -> RunRecord {
    let started = Instant::now();
    let entry = &spec.entry;
    let mut record = RunRecord {
        id: spec.id.clone(),
        plan: plan_hash.to_string(),
        entry: entry.clone(),
        versions: Versions::current(),
        trial_rule: entry.rule(),
        initial: Vec::new(),
        stages: Vec::new(),
        solved: Vec::new(),
        tied: Vec::new(),
        relearn: entry.relearn.then(Vec::new),
        relearn_errors: Vec::new(),
        aliasing: aliasing(spec),
        fewest_units: ctx.fewest_units(spec),
        added_action: None,
        added_sense: None,
        error: None,
        seconds: 0.0,
    };
    if let Err(e) = go(spec, ctx, &mut record) {
        record.error = Some(e);
    }
    record.seconds = started.elapsed().as_secs_f64();
    record
}

/// Gives `learner` the behaviour `add` asks for, the tasks with it, and checks every earlier
/// task's greedy path unchanged (`tth_rl::midlife::unchanged`); a change is the run's error.
fn add_action(
    spec: &RunSpec,
    ctx: &Context,
    learner: &mut LearnerState,
    tasks: &mut Vec<Task>,
    add: MidlifeAction,
    senses: &[AddedSense],
) -> Result<AddedActionRecord, String> {
    let earlier = &mut tasks[..add.before];
    let before = earlier
        .iter_mut()
        .map(|t| learner.path(t.env.as_mut()))
        .collect::<Result<Vec<_>, _>>()?;
    let output = learner.add_action()?;
    *tasks = self::tasks(spec, ctx, &[add.action], senses)?;
    let mut decisions_checked = 0;
    for (i, (old, t)) in before.iter().zip(tasks.iter_mut()).enumerate() {
        let now = learner.path(t.env.as_mut())?;
        tth_rl::midlife::unchanged(old, &now).map_err(|why| {
            format!(
                "{} added before task {}: task {i}'s greedy path changed: {why}",
                add.action, add.before
            )
        })?;
        decisions_checked += now.rows.len();
    }
    Ok(AddedActionRecord {
        action: add.action,
        before: add.before,
        output,
        paths_checked: before.len(),
        decisions_checked,
        uses: Vec::new(),
    })
}

/// The first earlier task whose demonstration conflicts with task `j`'s, and the decision.
fn first_conflict_before(
    spec: &RunSpec,
    ctx: &Context,
    tasks: &[Task],
    j: usize,
) -> Result<Option<(usize, usize)>, String> {
    let demo = demonstration(spec, ctx, &tasks[j].maze)?;
    for (i, t) in tasks[..j].iter().enumerate() {
        if let Some(k) = demonstration(spec, ctx, &t.maze)?.conflict_with(&demo) {
            return Ok(Some((i, k)));
        }
    }
    Ok(None)
}

/// Gives `learner` the sensation `sense` before task `before`, which conflicts with task
/// `conflict.0` at decision `conflict.1`, and the tasks with it; checks every earlier task's
/// greedy path unchanged (`tth_rl::sensation::unchanged_inputs`, a change is the run's error)
/// and keeps the solved ones, as now perceived, as the learner's successes.
fn add_sense(
    spec: &RunSpec,
    ctx: &Context,
    learner: &mut LearnerState,
    tasks: &mut Vec<Task>,
    (sense, before): (AddedSense, usize),
    conflict: (usize, usize),
    actions: &[AddedAction],
) -> Result<AddedSenseRecord, String> {
    let old = tasks[..before]
        .iter_mut()
        .map(|t| learner.path(t.env.as_mut()))
        .collect::<Result<Vec<_>, _>>()?;
    let first_column = learner.add_inputs(sense.columns())?;
    *tasks = self::tasks(spec, ctx, actions, &[sense])?;
    let (mut decisions_checked, mut kept) = (0, Vec::new());
    for (i, (old, t)) in old.iter().zip(tasks.iter_mut()).enumerate() {
        let now = learner.path(t.env.as_mut())?;
        tth_rl::sensation::unchanged_inputs(old, &now).map_err(|why| {
            format!("{sense} added before task {before}: task {i}'s greedy path changed: {why}")
        })?;
        decisions_checked += now.rows.len();
        if now.solved() {
            kept.push(tth_rl::sensation::stored_path(&now));
        }
    }
    let paths_kept = learner.keep_paths(kept);
    let mazes: Vec<Maze> = tasks.iter().map(|t| t.maze.clone()).collect();
    Ok(AddedSenseRecord {
        sense,
        before,
        conflict_with: conflict.0,
        decision: conflict.1,
        first_column,
        columns: sense.columns(),
        paths_checked: old.len(),
        decisions_checked,
        paths_kept,
        solvable_with_sense: tth_maze::sense::solvable_with(&mazes, &[sense]) == Ok(true),
    })
}

/// The run's learner before anything is learned, judging afresh if the context says so.
fn new_learner(spec: &RunSpec, ctx: &Context) -> Result<LearnerState, String> {
    let e = &spec.entry;
    let learner = LearnerState::new(&e.learner, e.seed, e.keep_trials)?;
    Ok(if ctx.judge_always {
        learner.judging_always()
    } else {
        learner
    })
}

fn go(spec: &RunSpec, ctx: &Context, record: &mut RunRecord) -> Result<(), String> {
    let mut tasks = tasks(spec, ctx, &[], &[])?;
    let (mut actions, mut senses) = (Vec::new(), Vec::new());
    let e = &spec.entry;
    let mut learner = new_learner(spec, ctx)?;
    for t in tasks.iter_mut() {
        record.initial.push(learner.solves(t.env.as_mut())?);
    }
    let name = &spec.entry.learner.name;
    for j in 0..tasks.len() {
        if let Some(add) = e.add_action.filter(|a| a.before == j) {
            let added = add_action(spec, ctx, &mut learner, &mut tasks, add, &senses)?;
            record.added_action = Some(added);
            actions.push(add.action);
        }
        if let Some(sense) = e.add_sense.filter(|_| senses.is_empty() && j > 0)
            && let Some(conflict) = first_conflict_before(spec, ctx, &tasks, j)?
        {
            let added = (sense, j);
            let added = add_sense(
                spec,
                ctx,
                &mut learner,
                &mut tasks,
                added,
                conflict,
                &actions,
            )?;
            record.added_sense = Some(added);
            senses.push(sense);
        }
        let started = Instant::now();
        let maze = tasks[j].maze.clone();
        let demo = || demonstration(spec, ctx, &maze);
        let mut stage = learner
            .learn(j, tasks[j].env.as_mut(), &demo)
            .map_err(|e| format!("task {j} ({name}): {e}"))?;
        stage.seconds = started.elapsed().as_secs_f64();
        record.stages.push(stage);
        let (mut row, mut tied) = (Vec::with_capacity(tasks.len()), Vec::new());
        for t in tasks.iter_mut() {
            let (solved, ties) = learner.check(t.env.as_mut())?;
            row.push(solved);
            tied.push(ties);
        }
        record.solved.push(row);
        record.tied.push(tied);
        if let Some(relearn) = record.relearn.as_mut() {
            let mut trials = Vec::with_capacity(j);
            for (i, earlier) in tasks[..j].iter_mut().enumerate() {
                let maze = earlier.maze.clone();
                let demo = || demonstration(spec, ctx, &maze);
                // The copy's trouble is its own: it counts as not relearned, and is kept.
                trials.push(
                    learner
                        .relearn(earlier.env.as_mut(), &demo)
                        .unwrap_or_else(|e| {
                            let e = format!("relearning task {i} after task {j} ({name}): {e}");
                            record.relearn_errors.push(e);
                            None
                        }),
                );
            }
            relearn.push(trials);
        }
    }
    if let Some(added) = record.added_action.as_mut() {
        for t in tasks.iter_mut() {
            let path = learner.path(t.env.as_mut())?;
            added.uses.push(
                path.rows
                    .iter()
                    .filter(|r| r.action == added.output)
                    .count(),
            );
        }
    }
    Ok(())
}
