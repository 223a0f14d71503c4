//! A learner while it runs through its task sequence: the one place in the sweep that calls
//! the learners of `tth-rl` to learn (`midlife.rs` changes them between tasks), so that a
//! change of their API touches these two files only.
//!
//! Random streams, all from the run's seed, as the paper's runner draws them
//! ([`tth_rl::phases::streams`]): bootstrapping its own; Q-learning and tabular exploration
//! `BOOTSTRAP` (a fresh stream, as `rl_comparison` had it); the continual learner's draws
//! `ADAPTATION`; every later trial's environment seed `ADAPTATION_ENV`. On the paper's two
//! tasks the continual learner's run is exactly `tth paper`'s.

use super::spec::{LearnerSpec, Method, Start, Until};
use crate::record::{BootstrapRecord, ImitationRecord, StageRecord, TrialRow, Trials};
use rand::RngExt;
use tth_core::Tth;
use tth_core::rng::{Rng, stream};
use tth_rl::continual::TaskMemory;
use tth_rl::phases::{PhasesConfig, bootstrap_phase, imitation_phase, streams};
use tth_rl::report::TrialSummary;
use tth_rl::rollout::{Rollout, greedy_rollout};
use tth_rl::tabular::TabularQ;
use tth_rl::windowed::{WindowedConfig, WindowedQ};
use tth_rl::{
    ContinualLearner, Demonstration, Environment, Episode, ExplorationConfig, Learner, QLearner,
    StoredTrial, Trial, TrialRecord, imitate,
};

/// What the learner holds (boxed: a network is large, a table small).
#[derive(Debug, Clone)]
pub(super) enum Body {
    /// A network no trial learner holds yet (before the first trial, after imitation).
    Net(Box<Tth>),
    Q(Box<QLearner>),
    Continual(Box<ContinualLearner>),
    Table(Box<TabularQ<ExplorationConfig>>),
    Window(Box<WindowedQ<ExplorationConfig>>),
}

/// A stage's trials, `solved_at`, `converged_at`, and its greedy checks that earned the
/// reward only through a tie (not counted as solved).
type Trained = (Trials, Option<usize>, Option<usize>, usize);

/// A learner part-way through its sequence.
#[derive(Debug, Clone)]
pub struct LearnerState {
    pub(super) spec: LearnerSpec,
    seed: u64,
    /// Keep every trial's row in the records.
    keep_trials: bool,
    pub(super) body: Body,
    env_seeds: Rng,
    /// The first task's demonstration, when the learner imitated it: `q-replay`'s lesson.
    taught: Option<Demonstration>,
    /// The demonstration as bootstrapping's last solved trial earned it: the continual
    /// learner keeps it among its successes (if its setting keeps more than one), as
    /// `tth paper` does.
    pub(super) lesson: Option<StoredTrial>,
    /// Each task's solved greedy path, when the spec keeps them (`tasks_kept`).
    pub(super) tasks: Option<TaskMemory>,
    /// Judge the greedy path after every trial even when the learner's greedy changes say
    /// it is the last one judged (the check that keeping the judgement changes no record).
    judge_always: bool,
}

/// What learning one task did, before the runner adds the task's place and time.
pub type StageOutcome = StageRecord;

/// A trial's summary row.
fn row(t: &TrialRecord) -> TrialRow {
    TrialRow(t.step_count, t.reward, t.high_level_units, t.largest_error)
}

/// Errors of the learners, as text for the record.
pub(super) fn text(e: impl std::fmt::Display) -> String {
    e.to_string()
}

impl LearnerState {
    /// The learner before anything is learned: a fresh network (the imitation network, or the
    /// utilities network from scratch) or an empty table.
    pub fn new(spec: &LearnerSpec, seed: u64, keep_trials: bool) -> Result<Self, String> {
        let p = &spec.phases;
        let body = match (spec.method, spec.start) {
            (Method::Tabular, _) => Body::Table(Box::new(TabularQ::new(
                p.network.outputs,
                p.network.learning_rate,
                p.bootstrap.q,
                spec.exploration,
                stream(seed, streams::BOOTSTRAP),
            ))),
            (Method::Windowed, _) => {
                let windowed = WindowedConfig {
                    window: spec.window.ok_or("the windowed learner needs a window")?,
                    learning_rate: p.network.learning_rate,
                };
                Body::Window(Box::new(
                    WindowedQ::new(
                        p.network.outputs,
                        windowed,
                        p.bootstrap.q,
                        spec.exploration,
                        stream(seed, streams::BOOTSTRAP),
                    )
                    .map_err(text)?,
                ))
            }
            (_, Start::Imitation) => Body::Net(Box::new(p.network.build().map_err(text)?)),
            (_, Start::Scratch) => {
                let mut config = p.network.clone();
                config.growth = p.utilities_growth.clone();
                Body::Net(Box::new(config.build().map_err(text)?))
            }
        };
        Ok(LearnerState {
            spec: spec.clone(),
            seed,
            keep_trials,
            body,
            env_seeds: stream(seed, streams::ADAPTATION_ENV),
            taught: None,
            lesson: None,
            tasks: (spec.tasks_kept > 0).then(|| TaskMemory::new(spec.tasks_kept)),
            judge_always: false,
        })
    }

    /// The same learner judging its greedy path after every trial afresh, never keeping the
    /// last judgement: slower, and every record the same (what a test compares).
    pub fn judging_always(mut self) -> Self {
        self.judge_always = true;
        self
    }

    /// The greedy path in `env` from the default episode, the learner untouched.
    fn greedy(&self, env: &mut dyn Environment) -> Result<Rollout, String> {
        let (start, max_steps) = (Episode::default(), self.spec.phases.bootstrap.q.max_steps);
        match &self.body {
            Body::Net(net) => greedy_rollout(net, env, start, max_steps),
            Body::Q(q) => q.greedy(env, start, max_steps),
            Body::Continual(c) => c.greedy(env, start, max_steps),
            Body::Table(t) => t.greedy(env, start, max_steps),
            Body::Window(w) => w.greedy(env, start, max_steps),
        }
        .map_err(text)
    }

    /// The greedy path in `env` (what the mid-life check compares).
    pub fn path(&self, env: &mut dyn Environment) -> Result<Rollout, String> {
        self.greedy(env)
    }

    /// Whether the greedy policy solves `env`: earns the reward with no tie for the best
    /// utility on the way ([`Rollout::solved`]; a tie broken at random in the right
    /// direction is luck, as the Python peers judge it too).
    pub fn solves(&self, env: &mut dyn Environment) -> Result<bool, String> {
        Ok(self.check(env)?.0)
    }

    /// Whether the greedy policy solves `env` ([`LearnerState::solves`]), and the tied
    /// decisions of its path if it earned the reward ([`Rollout::rewarded_ties`]).
    pub fn check(&self, env: &mut dyn Environment) -> Result<(bool, usize), String> {
        let path = self.greedy(env)?;
        Ok((path.solved(), path.rewarded_ties()))
    }

    /// The network that decides (LTM for the continual learner); none for tables.
    fn deciding_network(&self) -> Option<&Tth> {
        match &self.body {
            Body::Net(net) => Some(net),
            Body::Q(q) => Some(q.network()),
            Body::Continual(c) => Some(c.ltm()),
            Body::Table(_) | Body::Window(_) => None,
        }
    }

    /// High-level units of the network that decides (LTM's for the continual learner).
    pub fn units(&self) -> usize {
        self.deciding_network().map_or(0, Tth::high_level_units)
    }

    /// Units the network that decides was refused by its cap so far (the engine's count;
    /// LTM's for the continual learner, 0 for tables).
    pub fn refused_growth(&self) -> u64 {
        self.deciding_network().map_or(0, Tth::refused_growth)
    }

    /// The learner's greedy changes ([`tth_rl::rollout::GreedyChanges`]) where it counts
    /// them: a table's changes of its best actions (its judgement needs no utilities), the
    /// continual learner's changes of LTM; `None` (judge every time) for the others.
    fn greedy_changes(&self) -> Option<u64> {
        match &self.body {
            Body::Table(t) => Some(t.greedy_changes()),
            Body::Window(w) => Some(w.greedy_changes()),
            Body::Continual(c) => Some(c.greedy_changes()),
            Body::Net(_) | Body::Q(_) => None,
        }
    }

    /// Whether the greedy path solves `env` (no tie on the way), has converged, and earned
    /// the reward only through a tie.
    fn judge(&self, env: &mut dyn Environment) -> Result<(bool, bool, bool), String> {
        // A table's judgement takes no utilities: its walk, without the rows.
        let (start, max_steps) = (Episode::default(), self.spec.phases.bootstrap.q.max_steps);
        let walk = match &self.body {
            Body::Table(t) if !self.judge_always => Some(t.greedy_walk(env, start, max_steps)),
            Body::Window(w) if !self.judge_always => Some(w.greedy_walk(env, start, max_steps)),
            _ => None,
        };
        if let Some(walk) = walk {
            let walk = walk.map_err(text)?;
            return Ok((walk.solved(), walk.solved(), walk.rewarded_ties() > 0));
        }
        let path = self.greedy(env)?;
        let tolerance = self.spec.phases.bootstrap.tolerance;
        let gamma = self.spec.phases.bootstrap.q.gamma;
        let solved = path.solved();
        let converged = solved
            && (matches!(self.body, Body::Table(_) | Body::Window(_))
                || path.td_error(gamma) < tolerance);
        Ok((solved, converged, path.rewarded_ties() > 0))
    }

    /// A copy of the network of a `Net` body, to hand to a phase or a trial learner (which
    /// then replaces the body).
    fn take_network(&self) -> Result<Tth, String> {
        match &self.body {
            Body::Net(net) => Ok((**net).clone()),
            _ => Err("the network is held by a trial learner already".into()),
        }
    }

    /// One trial of the learner's method in `env`; the first makes the trial learner from
    /// the network (Q-learning's exploration stream fresh, as `rl_comparison` had it).
    fn trial(&mut self, env: &mut dyn Environment, number: usize) -> Result<TrialRecord, String> {
        let env_seed = self.env_seeds.random();
        if let Body::Net(_) = self.body {
            let net = self.take_network()?;
            let spec = &self.spec;
            self.body = match spec.method {
                Method::Continual => {
                    let mut learner = ContinualLearner::new(
                        net,
                        spec.phases.continual,
                        stream(self.seed, streams::ADAPTATION),
                    )
                    .map_err(text)?;
                    if let Some(lesson) = self.lesson.clone() {
                        learner = learner.with_lesson(lesson);
                    }
                    Body::Continual(Box::new(learner))
                }
                _ => Body::Q(Box::new(
                    QLearner::new(
                        net,
                        spec.phases.bootstrap.q,
                        spec.exploration,
                        stream(self.seed, streams::BOOTSTRAP),
                    )
                    .map_err(text)?
                    .with_replay(spec.replay, self.taught.iter().cloned().collect()),
                )),
            };
        }
        let trial = Trial::new(number).seeded(env_seed);
        match &mut self.body {
            Body::Q(q) => q.trial(env, trial),
            Body::Continual(c) => c.trial(env, trial),
            Body::Table(t) => t.trial(env, trial),
            Body::Window(w) => w.trial(env, trial),
            Body::Net(_) => unreachable!("replaced above"),
        }
        .map_err(text)
    }

    /// Trials of the learner's method until its criterion holds (checked before the first
    /// trial too) or `max_trials`: the rows, `solved_at`, `converged_at`.
    fn train(&mut self, env: &mut dyn Environment) -> Result<Trained, String> {
        let mut rows = Trials::new(self.keep_trials);
        let (mut solved_at, mut converged_at, mut lucky) = (None, None, 0);
        // The last judgement and the learner's greedy changes when it was made: a trial that
        // left them as they were leaves the greedy path's judgement as it was.
        let mut judged: Option<(u64, (bool, bool, bool))> = None;
        for trial in 0..=self.spec.max_trials {
            if trial > 0 {
                let t = self.trial(env, trial)?;
                rows.push(row(&t), &TrialSummary::of(&t).end);
                self.protect_tasks(trial)?;
            }
            let changes = self.greedy_changes();
            let (solved, converged, tied) = match (changes, judged) {
                (Some(now), Some((then, judgement))) if now == then && !self.judge_always => {
                    judgement
                }
                _ => {
                    let judgement = self.judge(env)?;
                    judged = changes.map(|c| (c, judgement));
                    judgement
                }
            };
            lucky += usize::from(tied);
            if solved && solved_at.is_none() {
                solved_at = Some(trial);
            }
            if converged {
                converged_at = Some(trial);
            }
            let done = match self.spec.until {
                Until::Solved => solved_at.is_some(),
                Until::Converged => converged_at.is_some(),
            };
            if done {
                break;
            }
        }
        Ok((rows, solved_at, converged_at, lucky))
    }

    fn replays(&self) -> usize {
        match &self.body {
            Body::Continual(c) => c.replays().len(),
            _ => 0,
        }
    }

    /// The episodes the latest `replays` replays ran to cut their successes' detours.
    fn detour_trials(&self, replays: usize) -> usize {
        match &self.body {
            Body::Continual(c) => c
                .replays()
                .iter()
                .rev()
                .take(replays)
                .map(|r| r.shortcut_trials)
                .sum(),
            _ => 0,
        }
    }

    fn network_mut(&mut self) -> Result<&mut Tth, String> {
        match &mut self.body {
            Body::Net(net) => Ok(&mut **net),
            Body::Q(q) => Ok(q.network_mut()),
            _ => Err("imitation needs a single network".into()),
        }
    }

    /// Learns task `task` in `env`; `demo` gives the teacher's demonstration of it when the
    /// learner imitates.
    pub fn learn(
        &mut self,
        task: usize,
        env: &mut dyn Environment,
        demo: &dyn Fn() -> Result<Demonstration, String>,
    ) -> Result<StageOutcome, String> {
        let replays_before = self.replays();
        let mut stage = StageRecord {
            task,
            imitation: None,
            bootstrap: None,
            trials: Trials::new(self.keep_trials),
            solved_at: None,
            converged_at: None,
            trials_to_learn: None,
            learned: false,
            units: 0,
            refused_growth: 0,
            tied_decisions: 0,
            lucky_checks: 0,
            shortcut_trials: 0,
            detour_trials: 0,
            utilities: Vec::new(),
            replays: 0,
            seconds: 0.0,
        };
        let p = self.spec.phases.clone();
        let imitates = (task == 0 && self.spec.start == Start::Imitation)
            || self.spec.method == Method::Imitation;
        let mut trained = false;
        let demo = if imitates { Some(demo()?) } else { None };
        if let Some(demo) = &demo {
            trained = self.imitation_stage(task, env, demo, &p, &mut stage)?;
        }
        if let Some(demo) = demo.as_ref().filter(|_| task == 0 && self.spec.bootstrap) {
            self.bootstrap_stage(env, demo, &p, &mut stage)?;
            trained = true;
        }
        if !trained {
            let (rows, solved_at, converged_at, lucky) = self.train(env)?;
            stage.trials = rows;
            stage.lucky_checks = lucky;
            stage.solved_at = solved_at;
            stage.converged_at = converged_at;
            stage.trials_to_learn = match self.spec.until {
                Until::Solved => solved_at,
                Until::Converged => converged_at,
            };
        }
        let (path, shortcut_trials) = self.final_path(env, stage.trials_to_learn.unwrap_or(0))?;
        stage.shortcut_trials = shortcut_trials;
        stage.learned = path.solved();
        stage.tied_decisions = path.rewarded_ties();
        stage.utilities = path.chosen_utilities();
        stage.units = self.units();
        stage.refused_growth = self.refused_growth();
        stage.replays = self.replays() - replays_before;
        stage.detour_trials = self.detour_trials(stage.replays);
        Ok(stage)
    }

    /// Imitation of task `task`'s demonstration: the first task's from a new network, a
    /// later one's by the network there is; whether that was the whole of the learning (the
    /// imitation method), else the network set to grow as the utilities need.
    fn imitation_stage(
        &mut self,
        task: usize,
        env: &mut dyn Environment,
        demo: &Demonstration,
        p: &PhasesConfig,
        stage: &mut StageRecord,
    ) -> Result<bool, String> {
        let train = if task == 0 {
            let (net, outcome) = imitation_phase(env, demo, p).map_err(text)?;
            self.body = Body::Net(Box::new(net));
            self.taught = Some(demo.clone());
            outcome.train
        } else {
            let demos = [demo.clone()];
            let trainer = p.imitation.trainer_for(&demos);
            imitate(self.network_mut()?, &demos, &trainer).map_err(text)?
        };
        stage.imitation = Some(ImitationRecord {
            epochs: train.epochs,
            converged: train.converged,
            units: train.high_level_units,
        });
        if self.spec.method == Method::Imitation {
            stage.trials_to_learn = Some(0);
            return Ok(true);
        }
        self.network_mut()?
            .set_growth(p.utilities_growth.clone())
            .map_err(text)?;
        Ok(false)
    }

    /// Bootstrapping from the demonstration (the first task only), its trials recorded.
    fn bootstrap_stage(
        &mut self,
        env: &mut dyn Environment,
        demo: &Demonstration,
        p: &PhasesConfig,
        stage: &mut StageRecord,
    ) -> Result<(), String> {
        let net = self.take_network()?;
        let (net, outcome) =
            bootstrap_phase(net, env, demo, &p.bootstrap, self.seed).map_err(text)?;
        self.body = Body::Net(Box::new(net));
        self.lesson = outcome.lesson(demo);
        let mut trials = Trials::new(self.keep_trials);
        for t in &outcome.log.trials {
            trials.push(row(t), &TrialSummary::of(t).end);
        }
        stage.bootstrap = Some(BootstrapRecord {
            trials,
            converged_at: outcome.converged_at,
        });
        stage.trials_to_learn = outcome.converged_at;
        Ok(())
    }

    /// After a trial that earned reward (a replay into LTM), the kept tasks' paths replayed
    /// with the successes that do not contradict them ([`TaskMemory::protect`]).
    fn protect_tasks(&mut self, trial: usize) -> Result<(), String> {
        if let (Some(tasks), Body::Continual(c)) = (&self.tasks, &mut self.body)
            && c.replays().back().is_some_and(|r| r.trial == trial)
        {
            tasks.protect(c, trial).map_err(text)?;
        }
        Ok(())
    }

    /// The greedy path at a task's end, after the task memory (if the spec keeps one) has
    /// taken it in, and the episodes of the task run to shorten it.
    fn final_path(
        &mut self,
        env: &mut dyn Environment,
        trial: usize,
    ) -> Result<(Rollout, usize), String> {
        let path = self.greedy(env)?;
        if !path.solved() {
            return Ok((path, 0));
        }
        let (changed, trials) = self.end_task(env, &path, trial)?;
        if changed {
            return Ok((self.greedy(env)?, trials));
        }
        Ok((path, trials))
    }

    /// Keeps the solved greedy path of the task just learned, shortened to the task's own
    /// way by shortcuts tried in `env` ([`tth_rl::continual::shortest_way`]), when the spec
    /// keeps one per task, and replays every kept path into the continual learner's LTM;
    /// whether LTM may have changed, and the episodes the shortcuts took.
    fn end_task(
        &mut self,
        env: &mut dyn Environment,
        path: &Rollout,
        trial: usize,
    ) -> Result<(bool, usize), String> {
        let Some(tasks) = &mut self.tasks else {
            return Ok((false, 0));
        };
        let way = tth_rl::continual::shortest_way(env, Episode::default(), path).map_err(text)?;
        let kept = way
            .path
            .unwrap_or_else(|| tth_rl::sensation::stored_path(path));
        match &mut self.body {
            Body::Continual(c) => {
                tasks.end_task(c, kept, trial).map_err(text)?;
                Ok((true, way.trials))
            }
            _ => {
                tasks.keep(kept);
                Ok((false, way.trials))
            }
        }
    }

    /// Trials a copy of the learner needs to solve `env` again (0 if it still does), by its
    /// own method (imitation: 1, the demonstration shown once more, if that gives the task
    /// back); `None` if not within the budget.
    pub fn relearn(
        &self,
        env: &mut dyn Environment,
        demo: &dyn Fn() -> Result<Demonstration, String>,
    ) -> Result<Option<usize>, String> {
        if self.solves(env)? {
            return Ok(Some(0));
        }
        let mut copy = self.clone();
        if self.spec.method == Method::Imitation {
            let demos = [demo()?];
            let trainer = self.spec.phases.imitation.trainer_for(&demos);
            imitate(copy.network_mut()?, &demos, &trainer).map_err(text)?;
            return Ok(copy.solves(env)?.then_some(1));
        }
        let until = copy.spec.until;
        copy.spec.until = Until::Solved;
        let (_, solved_at, _, _) = copy.train(env)?;
        copy.spec.until = until;
        Ok(solved_at)
    }
}
