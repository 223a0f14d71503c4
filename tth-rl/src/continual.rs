//! The continual learner of the paper's Fig. 4: a long-term memory (LTM) that learns from
//! successful trials only, and a short-term memory (STM), a copy of LTM, that takes the
//! trial-and-error updates of the search. When a trial earns reward, the stored trial is
//! replayed into LTM until its outputs converge, and STM becomes a fresh copy of the new LTM.
//!
//! Details the paper leaves open, decided here (all in [`ContinualConfig`]; the medians are
//! true medians of the trials to adapt to the paper's Fig. 5 task over seeds 1-20, measured
//! with the path task by `tth sweep plans/continual_ablation.toml`):
//! - which network's utilities decide is drawn once per trial, LTM with `ltm_probability`
//!   0.5, so a trial follows one memory throughout (median 11.5). Drawing at every decision
//!   ([`NetworkChoice::PerDecision`], the literal reading of Fig. 4's loop) mixes the two
//!   memories within a trial: median 24;
//! - the choice is utility-proportional (negative utilities count as zero) with
//!   `min_probability` 0.02 for every action. The floor is the only way to try an action no
//!   memory favours, and every floor also spoils steps that are right already: 0.015-0.02
//!   gave medians 11.5-12, 0.01 gave 21.5, 0.025-0.03 gave 23.5-24.5;
//! - "the chosen action's utility must not be smaller than the others'" ([`Dominance`]): when
//!   the trial goes on after the action, every other action whose utility exceeds the chosen
//!   action's new target gets an error pulling it down to that target. After a failure it is
//!   not applied by default: it would push the right action down with the wrong one
//!   ([`Dominance::Always`] gave 21.5, and one seed in 20 did not adapt within 500 trials;
//!   [`Dominance::Never`] gave 11.5 as the default). On the path task only right actions
//!   survive and their targets are mostly the largest utilities already, so the rule rarely fires there; it
//!   matters where wrong actions do not end the trial;
//! - STM learns at LTM's rate (`stm_learning_rate` None); a faster STM (1.0) forgot the old
//!   path within a few failures: median 29.5;
//! - the trial ends at the first reward (the paper's "suspend learning process");
//! - replay is online Q-learning over the stored trial, sweep after sweep, until the largest
//!   error of a sweep is below `replay_tolerance` (at most `max_replay_sweeps` sweeps; not
//!   converging is reported in the [`ReplayReport`]). A replay that stops contracting (a
//!   sweep error beyond any a utility can have, a non-finite utility, or `max_steps` sweeps
//!   without a new smallest error) starts again from LTM as it was, at half the rate, at
//!   most `replay_restarts` times; after that it is abandoned: LTM stays as it was, the
//!   success is not kept, and the search goes on ([`ReplayEnd::Abandoned`]). Under the
//!   paper's trial rule a success can live through wrong turns and come back to the same
//!   sensation many times with other actions; replaying such a trial can feed on itself
//!   (see `docs/long-trials.md`), and it must not end the learner.
//!
//! - "the successful action sequence" LTM is trained on is the trial with its loops erased
//!   ([`crate::loops`], `erase_loops`, where the task reports odometry): under the paper's
//!   trial rule a success can live through wrong turns that, by the robot's own odometry,
//!   brought it back where it had decided before; replayed whole they were learned as the
//!   way (on the default mazes, a way of 12-17 decisions in 7 of 10 seeds, against 8 in 10 of
//!   10 with the loops erased: `docs/long-trials.md`).
//!
//! Beyond the paper, for long paths and changes that need several new decisions
//! ([`ContinualConfig::robust`]; all off in the paper's default):
//! - a systematic search ([`crate::search`]): STM's memory of the trial histories after which
//!   an action failed or went on, so that a failure is not repeated and the known way is
//!   followed to the first decision not yet solved, instead of waiting for the minimum
//!   probability to find each new decision;
//! - LTM keeps its last `successes_kept` successes (and the imitation lesson, if the phase
//!   gives it) and replays them together, each only from where it parts from every newer one,
//!   so that the new success decides the values of the way they share and the old one keeps
//!   its own decisions: the original task is not forgotten where one network can solve both.
//!   A new success that contradicts an old one (the same observations and actions up to a
//!   decision made otherwise) replaces it;
//! - `replay_margin`: in replay, the other actions are pulled down to `(1 - margin)` times the
//!   chosen action's target rather than to the target itself. With no margin a replay that
//!   converges can leave another action tied with the right one, and a greedy path that
//!   breaks the tie the wrong way fails however often the trial is replayed.

use crate::driver::{Steps, drive, recorded_trial};
use crate::env::{Environment, Episode, Odometry, Outcome};
use crate::error::{Result, RlError, check_utilities};
use crate::explore::{Exploration, UtilityProportional, draw_weights};
use crate::qrule::{QConfig, check_fit, q_target};
use crate::record::{TrialEnd, TrialRecord};
use crate::replay::{Experience, PassRule, ReplayOrder, StoredTrial, is_divergence, replay_pass};
use crate::rollout::{Rollout, greedy_rollout};
use crate::search::{MAX_ACTIONS, SearchMemory};
use crate::trial::{Flow, Learner, StepView, Trial, TrialError};
use rand::RngExt;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use tth_core::{Rng, Tth};

/// The parameters of the continual learner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContinualConfig {
    /// The discount and the step limit of a trial.
    pub q: QConfig,
    /// The probability that a decision uses LTM's utilities rather than STM's.
    pub ltm_probability: f64,
    /// Whether that draw is made at every decision or once per trial.
    pub choice: NetworkChoice,
    /// The least probability of every action.
    pub min_probability: f64,
    /// When the chosen action's utility is kept at least the others' (the paper's exception).
    pub dominance: Dominance,
    /// STM's learning rate during the search (`None`: LTM's). A short-term memory may learn
    /// faster than the long-term one: one failure then takes the failed action's utility to
    /// about zero, and the proportional choice spreads over the other actions.
    pub stm_learning_rate: Option<f64>,
    /// Replay stops when a sweep's largest error is below this.
    pub replay_tolerance: f64,
    /// The most sweeps of one replay.
    pub max_replay_sweeps: usize,
    /// Restarts of a diverging replay, each at half the rate of the last.
    pub replay_restarts: usize,
    /// In replay the other actions are pulled down to `(1 - replay_margin)` times the chosen
    /// action's target (0: to the target, the paper's rule).
    pub replay_margin: f64,
    /// The order of each replay pass.
    pub replay_order: ReplayOrder,
    /// Successes LTM keeps and replays together (1: the one just found, the paper's).
    pub successes_kept: usize,
    /// The systematic search, or `None` (the paper's: only the minimum probability tries an
    /// action no memory favours).
    pub search: Option<SearchConfig>,
    /// Replay a success with its loops erased ([`crate::loops`]): the decisions after which
    /// the robot, by its own odometry, came back to where it had decided before, facing the
    /// same way and seeing the same, are not part of the successful action sequence. Only
    /// where the task reports odometry ([`Environment::odometry`]).
    pub erase_loops: bool,
}

/// The systematic search's memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SearchConfig {
    /// The most trial histories remembered (the memory starts again empty when full).
    pub capacity: usize,
    /// Where the task reports odometry, know a decision by its place (facing the same way,
    /// seeing the same) rather than by the trial's loop-erased history: the search is then a
    /// depth first search of the maze's places ([`crate::search`]).
    pub by_place: bool,
}

/// The most successes LTM may keep (each is a stored trial replayed after every success).
pub const MAX_KEPT: usize = 10_000;

/// The largest memory of the systematic search, in trial histories.
pub const MAX_SEARCH_CAPACITY: usize = 1 << 24;

impl Default for SearchConfig {
    /// 65,536 histories.
    fn default() -> Self {
        SearchConfig {
            capacity: 1 << 16,
            by_place: true,
        }
    }
}

impl Default for ContinualConfig {
    /// The choices the module documentation gives, with their measured medians.
    fn default() -> Self {
        ContinualConfig {
            q: QConfig::default(),
            ltm_probability: 0.5,
            choice: NetworkChoice::PerTrial,
            min_probability: 0.02,
            dominance: Dominance::WhenTrialGoesOn,
            stm_learning_rate: None,
            replay_tolerance: 1e-3,
            max_replay_sweeps: 1000,
            replay_restarts: 3,
            replay_margin: 0.0,
            replay_order: ReplayOrder::Forward,
            successes_kept: 1,
            search: None,
            erase_loops: true,
        }
    }
}

impl ContinualConfig {
    /// The robust setting, chosen on generated maze families (generator seeds 101-200, never
    /// the paper's tasks): the systematic search with no minimum probability (the search
    /// tries unfavoured actions; a floor only spoils decisions that are right), four
    /// successes kept, others pulled to 0.9 times the target in replay, and replay converged
    /// at 0.01, the precision the utilities' growth test resolves (at 0.001 one replay in ten
    /// on long paths ran its 1,000 sweeps without getting there).
    pub fn robust() -> Self {
        ContinualConfig {
            min_probability: 0.0,
            replay_tolerance: 0.01,
            replay_margin: 0.1,
            successes_kept: 4,
            search: Some(SearchConfig::default()),
            ..ContinualConfig::default()
        }
    }
}

impl ContinualConfig {
    /// Checks the parameters' ranges for a network with `actions` outputs.
    pub fn validate(&self, actions: usize) -> Result<()> {
        self.q.validate()?;
        let bad = |field, reason: String| Err(RlError::InvalidConfig { field, reason });
        if !(0.0..=1.0).contains(&self.ltm_probability) {
            return bad(
                "ltm_probability",
                format!("{} not in [0, 1]", self.ltm_probability),
            );
        }
        if !(self.min_probability >= 0.0 && self.min_probability * actions as f64 <= 1.0) {
            return bad(
                "min_probability",
                format!("{} not in [0, 1/{actions}]", self.min_probability),
            );
        }
        if !(self.replay_tolerance.is_finite() && self.replay_tolerance > 0.0) {
            return bad("replay_tolerance", "must be positive".into());
        }
        if !(0.0..1.0).contains(&self.replay_margin) {
            return bad(
                "replay_margin",
                format!("{} not in [0, 1)", self.replay_margin),
            );
        }
        if self.successes_kept == 0 || self.successes_kept > MAX_KEPT {
            return bad(
                "successes_kept",
                format!("must be from 1 to {MAX_KEPT}, got {}", self.successes_kept),
            );
        }
        if let Some(eta) = self.stm_learning_rate
            && !(eta.is_finite() && eta > 0.0)
        {
            return bad(
                "stm_learning_rate",
                format!("must be a positive number, got {eta}"),
            );
        }
        if self.max_replay_sweeps == 0 || self.max_replay_sweeps > crate::limits::MAX_TRIALS {
            return bad(
                "max_replay_sweeps",
                format!(
                    "must be from 1 to {}, got {}",
                    crate::limits::MAX_TRIALS,
                    self.max_replay_sweeps
                ),
            );
        }
        if self.replay_restarts > crate::limits::MAX_RESTARTS {
            return bad(
                "replay_restarts",
                format!("must be at most {}", crate::limits::MAX_RESTARTS),
            );
        }
        if let Some(search) = self.search
            && !(1..=MAX_SEARCH_CAPACITY).contains(&search.capacity)
        {
            return bad(
                "search.capacity",
                format!(
                    "must be from 1 to {MAX_SEARCH_CAPACITY}, got {}",
                    search.capacity
                ),
            );
        }
        if self.search.is_some() && actions > MAX_ACTIONS {
            return bad(
                "search",
                format!("the search handles at most {MAX_ACTIONS} actions, not {actions}"),
            );
        }
        Ok(())
    }
}

/// How often the network whose utilities decide is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NetworkChoice {
    /// At every decision (the paper's Fig. 4 draws inside the decision loop).
    PerDecision,
    /// Once per trial: a trial follows one memory throughout.
    PerTrial,
}

/// When STM applies the paper's rule "the utility of the selected action must not be smaller
/// than the utilities of the other actions" (replay into LTM always applies it: every step of
/// a successful trial went on).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dominance {
    /// Never: plain Q-learning in STM.
    Never,
    /// Only on steps after which the trial went on (or earned reward).
    WhenTrialGoesOn,
    /// On every step, failures included: after a failed action every other action is pulled
    /// down to its target too, so STM forgets the context's preference and explores it evenly.
    Always,
}

/// One replay of a successful trial into LTM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReplayReport {
    /// The trial replayed.
    pub trial: usize,
    /// Successes replayed together (the trial's and those kept from before).
    pub successes: usize,
    /// Sweeps over the stored successes (of the attempt that ended the replay).
    pub sweeps: usize,
    /// Attempts given up because they diverged; each restart halved the rate.
    pub restarts: usize,
    /// The learning rate of the attempt that ended the replay.
    pub learning_rate: f64,
    /// The last sweep's largest error was below the tolerance.
    pub converged: bool,
    /// The largest error of the last sweep.
    pub largest_error: f64,
    /// LTM's high-level units after the replay.
    pub high_level_units: usize,
    /// How the replay ended.
    pub end: ReplayEnd,
    /// Decisions in the successes replayed (the trial's length, when it is replayed alone).
    pub decisions: usize,
    /// The most decisions one success makes on the same observation: a trial that lives
    /// through wrong turns comes back to the same sensation again and again, and each time
    /// replay pulls the same weights towards another target.
    pub most_repeats: usize,
    /// The largest sweep error of any attempt (the first sweep's, when replay contracts).
    pub peak_error: f64,
    /// High-level units the replay's attempts grew, all together (kept or not).
    pub units_grown: usize,
    /// Decisions of the trial erased as loops before the replay ([`crate::loops`]).
    pub erased: usize,
}

/// How a replay of successes into LTM ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReplayEnd {
    /// A sweep's largest error went below the tolerance.
    Converged,
    /// The sweeps ran out while the error was still going down.
    SweepLimit,
    /// Every attempt stopped contracting or diverged: LTM was left as it was before the
    /// replay and the new success was not kept. The learner goes on searching.
    Abandoned,
}

/// Why an attempt at a replay stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Attempt {
    Converged,
    SweepLimit,
    /// The sweep error grew beyond any a utility can have, or went `patience` sweeps
    /// without a new smallest value.
    NotContracting,
}

/// The most decisions one of `successes` makes on the same observation.
fn most_repeats(successes: &[StoredTrial]) -> usize {
    successes
        .iter()
        .map(|s| {
            s.steps
                .iter()
                .map(|e| {
                    s.steps
                        .iter()
                        .filter(|o| o.observation == e.observation)
                        .count()
                })
                .max()
                .unwrap_or(0)
        })
        .max()
        .unwrap_or(0)
}

/// The largest error a contracting replay can meet: utilities and their targets both lie
/// within the largest return the successes' rewards allow, `r_max / (1 - gamma)` (`r_max`
/// at least 1), so no error between them is more than twice that. An error beyond it is
/// learning that feeds on itself (bootstrapped targets chasing the utilities they are made
/// of), however long before it reaches [`crate::replay::DIVERGED_ERROR`].
fn expansion_limit(successes: &[StoredTrial], gamma: f64) -> f64 {
    let largest = successes
        .iter()
        .flat_map(|s| &s.steps)
        .map(|e| e.reward.abs())
        .fold(1.0, f64::max);
    let horizon = if gamma < 1.0 {
        1.0 / (1.0 - gamma)
    } else {
        successes.iter().map(|s| s.steps.len()).max().unwrap_or(1) as f64
    };
    2.0 * largest * horizon
}

/// The replays a learner keeps: the latest, so that a learner living for millions of trials
/// does not grow with them (its trial records say which trials earned reward).
pub const KEPT_REPLAYS: usize = 1000;

/// The Fig. 4 learner: its two networks, its random stream and its latest replays. Driven
/// one trial at a time through [`Learner`]; a greedy evaluation uses LTM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContinualLearner {
    /// The learner's parameters.
    pub config: ContinualConfig,
    ltm: Tth,
    stm: Tth,
    rng: Rng,
    replays: VecDeque<ReplayReport>,
    /// The successes LTM replays, oldest first.
    successes: Vec<StoredTrial>,
    search: Option<SearchMemory>,
}

/// The errors of one step: the Q error of the chosen action and, if asked, errors pulling the
/// others down to its target.
fn step_errors(outputs: &[f64], action: usize, target: f64, dominate: bool) -> Vec<f64> {
    let mut errors = vec![0.0; outputs.len()];
    errors[action] = target - outputs[action];
    if dominate {
        for (b, (&o, e)) in outputs.iter().zip(errors.iter_mut()).enumerate() {
            if b != action && o > target {
                *e = target - o;
            }
        }
    }
    errors
}

/// The utilities of `net` for `observation`, refused if not finite.
fn utilities(net: &mut Tth, observation: &[f64], name: &'static str) -> Result<Vec<f64>> {
    let outputs = net.step(observation)?;
    check_utilities(outputs, name)?;
    Ok(outputs.to_vec())
}

impl ContinualLearner {
    /// Starts from a trained network: LTM is it, STM a copy (the paper's step 1); every
    /// random choice comes from `rng`.
    pub fn new(ltm: Tth, config: ContinualConfig, rng: Rng) -> Result<Self> {
        config.validate(ltm.outputs())?;
        let mut learner = ContinualLearner {
            config,
            stm: ltm.clone(),
            search: config
                .search
                .map(|s| SearchMemory::new(ltm.outputs(), s.capacity).by_place(s.by_place)),
            ltm,
            rng,
            replays: VecDeque::new(),
            successes: Vec::new(),
        };
        learner.copy_ltm_to_stm()?;
        Ok(learner)
    }

    /// Gives LTM a success to keep and replay with its own (the imitation lesson, Lin's
    /// teaching), as the oldest; kept only when `successes_kept` is more than 1.
    pub fn with_lesson(mut self, lesson: StoredTrial) -> Self {
        if self.config.successes_kept > 1 {
            self.successes.insert(0, lesson);
        }
        self
    }

    /// The successes LTM keeps, oldest first.
    pub fn successes(&self) -> &[StoredTrial] {
        &self.successes
    }

    /// The kept successes, for a change of the observations in mid-life
    /// ([`crate::sensation`]).
    pub(crate) fn successes_mut(&mut self) -> &mut Vec<StoredTrial> {
        &mut self.successes
    }

    /// STM = a fresh copy of LTM, with STM's learning rate.
    fn copy_ltm_to_stm(&mut self) -> Result<()> {
        self.stm = self.ltm.clone();
        if let Some(eta) = self.config.stm_learning_rate {
            self.stm.set_learning_rate(eta)?;
        }
        Ok(())
    }

    /// Applies one structure change to both memories alike (a unit added in mid-life,
    /// [`crate::midlife`]) and starts the search's memory again for the new actions (its
    /// histories are of the old action set).
    pub(crate) fn change_structure(
        &mut self,
        change: impl Fn(&mut Tth) -> Result<()>,
    ) -> Result<()> {
        change(&mut self.ltm)?;
        change(&mut self.stm)?;
        self.search = self
            .config
            .search
            .map(|s| SearchMemory::new(self.ltm.outputs(), s.capacity));
        Ok(())
    }

    /// The long-term memory: the network that has learned from successes only.
    pub fn ltm(&self) -> &Tth {
        &self.ltm
    }

    /// The short-term memory: the copy of LTM that takes the search's updates.
    pub fn stm(&self) -> &Tth {
        &self.stm
    }

    /// LTM, giving up the learner.
    pub fn into_ltm(self) -> Tth {
        self.ltm
    }

    /// The latest replays, oldest first: every one, up to [`KEPT_REPLAYS`].
    pub fn replays(&self) -> &VecDeque<ReplayReport> {
        &self.replays
    }

    /// The random stream, at its current position.
    pub fn rng(&self) -> &Rng {
        &self.rng
    }

    /// One trial (the paper's steps 2 to 8), recording into `record`.
    fn run(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
        record: &mut TrialRecord,
    ) -> Result<()> {
        check_fit(&self.ltm, env)?;
        let choose = UtilityProportional {
            min_probability: self.config.min_probability,
        };
        self.ltm.reset();
        self.stm.reset();
        if let Some(search) = &mut self.search {
            search.start_from(trial.episode.start);
        }
        let mut observation = vec![0.0; self.ltm.inputs()];
        let mut next_observation = observation.clone();
        let mut steps = ContinualSteps {
            learner: self,
            trial: trial.number,
            choose,
            memory: Vec::new(),
            poses: Vec::new(),
            pose: None,
            ltm_out: Vec::new(),
            stm_out: Vec::new(),
            from_ltm: false,
            next: None,
            errors: Vec::new(),
        };
        drive(
            &mut steps,
            env,
            trial,
            hook,
            record,
            &mut observation,
            &mut next_observation,
        )
    }

    /// A trial without reward tells the search that its last action failed (at its place
    /// too, when the task ended the trial rather than a budget).
    fn search_failed(&mut self, rewarded: bool, end: TrialEnd) {
        if let Some(search) = self.search.as_mut().filter(|_| !rewarded) {
            search.failed_by(end == TrialEnd::Terminated);
        }
    }

    /// Keeps the successful trial in `memory` (a contradicted older success goes, and the
    /// oldest beyond `successes_kept`) and replays the successes into LTM; if the replay is
    /// abandoned, the successes are as they were.
    fn learn_success(
        &mut self,
        memory: Vec<Experience>,
        trial: usize,
        erased: usize,
    ) -> Result<()> {
        let success = StoredTrial {
            steps: memory,
            last_observation: None,
        };
        let kept = self.successes.clone();
        self.successes.retain(|old| !old.contradicts(&success));
        self.successes.push(success);
        let excess = self
            .successes
            .len()
            .saturating_sub(self.config.successes_kept);
        self.successes.drain(..excess);
        if self.replay(trial, erased)? == ReplayEnd::Abandoned {
            self.successes = kept;
        }
        Ok(())
    }

    /// Replays the kept successes into LTM until its outputs converge (the paper's step 6).
    /// An attempt that stops contracting or diverges starts again from LTM as it was at half
    /// the rate, at most `replay_restarts` times; after that the replay is abandoned and LTM
    /// stays as it was (reported, never an error: a success LTM cannot take in is not worth
    /// a learner).
    fn replay(&mut self, trial: usize, erased: usize) -> Result<ReplayEnd> {
        let cfg = self.config;
        let before = self.ltm.clone();
        let rate = before.config().learning_rate;
        let mut report = ReplayReport {
            trial,
            successes: self.successes.len(),
            sweeps: 0,
            restarts: 0,
            learning_rate: rate,
            converged: false,
            largest_error: f64::INFINITY,
            high_level_units: 0,
            end: ReplayEnd::Abandoned,
            decisions: self.successes.iter().map(|s| s.steps.len()).sum(),
            most_repeats: most_repeats(&self.successes),
            peak_error: 0.0,
            units_grown: 0,
            erased,
        };
        loop {
            let attempt = self.sweep_until_converged(&mut report);
            report.units_grown += self
                .ltm
                .high_level_units()
                .saturating_sub(before.high_level_units());
            let failed = match attempt {
                Ok(Attempt::Converged) => {
                    report.end = ReplayEnd::Converged;
                    false
                }
                Ok(Attempt::SweepLimit) => {
                    report.end = ReplayEnd::SweepLimit;
                    false
                }
                Ok(Attempt::NotContracting) => true,
                Err(e) if is_divergence(&e) => {
                    // The sweep that diverged counts, with the error it met.
                    report.sweeps += 1;
                    report.largest_error = crate::replay::DIVERGED_ERROR;
                    report.peak_error = report.peak_error.max(report.largest_error);
                    true
                }
                Err(e) => return Err(e),
            };
            if !failed {
                break;
            }
            self.ltm = before.clone();
            if report.restarts == cfg.replay_restarts {
                report.end = ReplayEnd::Abandoned;
                report.converged = false;
                break;
            }
            report.restarts += 1;
            report.learning_rate *= 0.5;
            self.ltm.set_learning_rate(report.learning_rate)?;
        }
        self.ltm.set_learning_rate(rate)?;
        report.high_level_units = self.ltm.high_level_units();
        let end = report.end;
        if self.replays.len() == KEPT_REPLAYS {
            self.replays.pop_front();
        }
        self.replays.push_back(report);
        Ok(end)
    }

    /// Sweeps over the kept successes, each from where it parts from every newer one, until
    /// a sweep's largest error is below the tolerance, the sweeps run out, or the sweeps stop
    /// contracting. Replay of a deterministic success is value iteration along it: once the
    /// reward has travelled back (one decision per forward sweep, so at most `max_steps`
    /// sweeps), each sweep shrinks the error by about `gamma`. A sweep error beyond
    /// [`expansion_limit`], or `max_steps` sweeps without a new smallest error, is learning
    /// that does not contract, and more sweeps only grow units and weights.
    fn sweep_until_converged(&mut self, report: &mut ReplayReport) -> Result<Attempt> {
        let cfg = self.config;
        let rule = PassRule {
            gamma: cfg.q.gamma,
            dominance_margin: Some(cfg.replay_margin),
        };
        let starts: Vec<usize> = (0..self.successes.len())
            .map(|i| {
                self.successes[i + 1..]
                    .iter()
                    .map(|newer| self.successes[i].shared_decisions(newer))
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let limit = expansion_limit(&self.successes, cfg.q.gamma);
        let patience = cfg.q.max_steps;
        let (mut best, mut since_best) = (f64::INFINITY, 0);
        report.sweeps = 0;
        report.converged = false;
        while report.sweeps < cfg.max_replay_sweeps {
            let mut sweep_error: f64 = 0.0;
            for (success, &from) in self.successes.iter().zip(&starts) {
                let error =
                    replay_pass(&mut self.ltm, success, cfg.replay_order, &rule, from, "LTM")?;
                sweep_error = sweep_error.max(error);
            }
            report.sweeps += 1;
            report.largest_error = sweep_error;
            report.peak_error = report.peak_error.max(sweep_error);
            if sweep_error < cfg.replay_tolerance {
                report.converged = true;
                return Ok(Attempt::Converged);
            }
            if sweep_error > limit {
                return Ok(Attempt::NotContracting);
            }
            if sweep_error < best {
                (best, since_best) = (sweep_error, 0);
            } else {
                since_best += 1;
                if since_best >= patience {
                    return Ok(Attempt::NotContracting);
                }
            }
        }
        Ok(Attempt::SweepLimit)
    }
}

impl Learner for ContinualLearner {
    /// One trial; the record's units are LTM's.
    fn trial_with(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
    ) -> Result<TrialRecord, TrialError> {
        recorded_trial(trial, env, |env, record| {
            let result = self.run(env, trial, hook, record);
            record.high_level_units = self.ltm.high_level_units();
            result
        })
    }

    /// LTM's greedy path.
    fn greedy(
        &self,
        env: &mut dyn Environment,
        episode: Episode,
        max_steps: usize,
    ) -> Result<Rollout> {
        greedy_rollout(&self.ltm, env, episode, max_steps)
    }
}

/// The continual learner's part of a trial: the trial so far (kept for replay if it
/// succeeds), both memories' utilities, and which of them decides.
struct ContinualSteps<'a> {
    learner: &'a mut ContinualLearner,
    trial: usize,
    choose: UtilityProportional,
    memory: Vec<Experience>,
    /// The robot's odometry at each decision, while the task reports it and loops are
    /// erased.
    poses: Vec<Odometry>,
    /// The odometry of the decision being made, for the search (where the task reports it).
    pose: Option<Odometry>,
    ltm_out: Vec<f64>,
    stm_out: Vec<f64>,
    from_ltm: bool,
    /// LTM's and STM's utilities of the next observation (none after a terminal step).
    next: Option<(Vec<f64>, Vec<f64>)>,
    errors: Vec<f64>,
}

impl Steps for ContinualSteps<'_> {
    const ENDS_ON_REWARD: bool = true;

    fn max_steps(&self) -> usize {
        self.learner.config.q.max_steps
    }

    fn start(&mut self, observation: &[f64]) -> Result<()> {
        let l = &mut *self.learner;
        self.ltm_out = utilities(&mut l.ltm, observation, "LTM")?;
        self.stm_out = utilities(&mut l.stm, observation, "STM")?;
        self.from_ltm = l.rng.random_bool(l.config.ltm_probability);
        Ok(())
    }

    fn pose(&mut self, odometry: Odometry) {
        self.pose = Some(odometry);
        if self.learner.config.erase_loops {
            self.poses.push(odometry);
        }
    }

    fn choose(&mut self, step: usize, observation: &[f64]) -> usize {
        let l = &mut *self.learner;
        if step > 0 && l.config.choice == NetworkChoice::PerDecision {
            self.from_ltm = l.rng.random_bool(l.config.ltm_probability);
        }
        let deciding = if self.from_ltm {
            &self.ltm_out
        } else {
            &self.stm_out
        };
        match &mut l.search {
            None => self.choose.choose(deciding, &mut l.rng),
            Some(search) => {
                search.observe_at(observation, self.pose.take());
                let mut weights = self.choose.probabilities(deciding);
                search.restrict(&mut weights);
                draw_weights(&weights, &mut l.rng)
            }
        }
    }

    fn utilities(&self) -> &[f64] {
        if self.from_ltm {
            &self.ltm_out
        } else {
            &self.stm_out
        }
    }

    fn error(
        &mut self,
        observation: &[f64],
        action: usize,
        outcome: Outcome,
        next: &[f64],
    ) -> Result<f64> {
        let l = &mut *self.learner;
        if let Some(search) = &mut l.search {
            search.acted(action, !outcome.ended());
        }
        self.memory.push(Experience {
            observation: observation.to_vec(),
            action,
            reward: outcome.reward,
            terminal: outcome.terminated,
        });
        self.next = if outcome.terminated {
            None
        } else {
            let n = utilities(&mut l.ltm, next, "LTM")?;
            Some((n, utilities(&mut l.stm, next, "STM")?))
        };
        let next_stm = self.next.as_ref().map(|n| n.1.as_slice());
        let target = q_target(outcome.reward, l.config.q.gamma, next_stm);
        let survived = self.next.is_some() || outcome.reward > 0.0;
        let dominate = match l.config.dominance {
            Dominance::Never => false,
            Dominance::WhenTrialGoesOn => survived,
            Dominance::Always => true,
        };
        self.errors = step_errors(&self.stm_out, action, target, dominate);
        Ok(self.errors[action])
    }

    fn learn(&mut self, _: &[f64], _: usize, _: Outcome) -> Result<()> {
        let lag = usize::from(self.next.is_some());
        self.learner.stm.learn_errors(&self.errors, lag)?;
        Ok(())
    }

    fn units(&self) -> usize {
        self.learner.ltm.high_level_units()
    }

    fn recorded(&mut self, outcome: Outcome) -> Result<()> {
        if outcome.reward > 0.0 {
            let l = &mut *self.learner;
            let mut memory = std::mem::take(&mut self.memory);
            let erased = if self.poses.len() == memory.len() {
                crate::loops::erase_loops(&mut memory, &self.poses)
            } else {
                0
            };
            l.learn_success(memory, self.trial, erased)?;
            l.copy_ltm_to_stm()?;
            if let Some(search) = &mut l.search {
                search.clear();
            }
        }
        Ok(())
    }

    fn network(&self) -> Option<&Tth> {
        Some(&self.learner.ltm)
    }

    fn advance(&mut self) {
        if let Some((l, s)) = self.next.take() {
            self.ltm_out = l;
            self.stm_out = s;
        }
    }

    fn end(&mut self, end: TrialEnd, rewarded: bool, _last: &[f64]) {
        self.learner.search_failed(rewarded, end);
    }
}
