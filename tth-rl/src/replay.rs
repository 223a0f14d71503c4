//! Replaying stored trials into a network, as Lin (1992) did: experience replay (recent trials
//! again, from a bounded buffer) and teaching (a teacher's lesson, here the imitation
//! demonstration, replayed as if the learner had walked it).
//!
//! A pass over a stored trial applies Lin's Q-learning rule to its decisions, without acting.
//! In time order ([`ReplayOrder::Forward`]) it makes exactly the calls an online trial with
//! the same decisions makes, so its update is the online one, to the bit. Backwards
//! ([`ReplayOrder::Backward`], Lin's order) the last decision is learned first, so the reward
//! reaches the first decision within one pass instead of one decision per pass; a TTH's
//! utilities depend on the trial's past through its high-level units, so each decision is
//! learned after running the network forward over the trial up to it, and each learn is an
//! online learn of that decision in its context. Only the last `H + 1` decisions up to it
//! matter (`H` the greatest unit height, [`Tth::memory_steps`]): the run up to decision `k`
//! starts at `k - H` after a reset and reaches it in the state of the run from the start, to
//! the bit, so a pass over `T` decisions takes about `T (H + 2)` forward steps, not
//! `T (T + 1) / 2`.

use crate::error::{Result, RlError, check_utilities};
use crate::imitation::{Demonstration, first_conflict};
use crate::qrule::q_target;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use tth_core::Tth;

/// One decision of a stored trial: what was seen, what was done, what it earned, and whether
/// the trial ended there (so the target has no next utility).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Experience {
    /// What the learner saw.
    pub observation: Vec<f64>,
    /// What it did.
    pub action: usize,
    /// What that earned.
    pub reward: f64,
    /// The episode ended there by the task's own logic.
    pub terminal: bool,
}

/// A trial as replay needs it: its decisions and, when it did not end in a terminal state
/// (cut short), the observation after the last decision, whose utilities its target uses.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct StoredTrial {
    /// The decisions, in order.
    pub steps: Vec<Experience>,
    /// The observation after the last decision, when the trial was cut short there.
    pub last_observation: Option<Vec<f64>>,
}

impl StoredTrial {
    /// The teacher's demonstration as a successful trial: each event's action taken, no reward
    /// until the last, which ends the trial with `reward`.
    pub fn from_demonstration(demo: &Demonstration, reward: f64) -> Self {
        let n = demo.steps.len();
        StoredTrial {
            steps: demo
                .steps
                .iter()
                .enumerate()
                .map(|(i, s)| Experience {
                    observation: s.observation.clone(),
                    action: s.action,
                    reward: if i + 1 == n { reward } else { 0.0 },
                    terminal: i + 1 == n,
                })
                .collect(),
            last_observation: None,
        }
    }

    /// Whether any reward was earned.
    pub fn solved(&self) -> bool {
        self.steps.iter().any(|e| e.reward > 0.0)
    }

    /// Whether `other` disagrees with this trial: the same observations and actions up to a
    /// decision made on the same observation with another action. One greedy network cannot
    /// follow both there.
    pub fn contradicts(&self, other: &StoredTrial) -> bool {
        first_conflict(self.decisions(), other.decisions()).is_some()
    }

    /// The decisions as (observation, action) pairs.
    fn decisions(&self) -> impl Iterator<Item = (&[f64], usize)> {
        self.steps
            .iter()
            .map(|e| (e.observation.as_slice(), e.action))
    }

    /// How many decisions from the start this trial shares with `other`: the same observation
    /// and the same action.
    pub fn shared_decisions(&self, other: &StoredTrial) -> usize {
        self.steps
            .iter()
            .zip(&other.steps)
            .take_while(|(a, b)| a.observation == b.observation && a.action == b.action)
            .count()
    }

    /// The observation after decision `k`, if the target of `k` bootstraps from one.
    fn next_observation(&self, k: usize) -> Option<&[f64]> {
        if self.steps[k].terminal {
            return None;
        }
        match self.steps.get(k + 1) {
            Some(next) => Some(&next.observation),
            None => self.last_observation.as_deref(),
        }
    }
}

/// The order of a replay pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReplayOrder {
    /// In time order: the online updates again.
    Forward,
    /// Last decision first (Lin's order).
    Backward,
}

/// How a pass turns a decision into errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PassRule {
    /// The discount.
    pub gamma: f64,
    /// Also pull every other action whose utility exceeds `(1 - margin) * target` down to
    /// that (the paper's rule that the chosen action's utility must not be smaller than the
    /// others', with margin 0); `None`: plain Q-learning, no error on the other actions.
    pub dominance_margin: Option<f64>,
}

/// Fills `errors` for decision `e` from the utilities it was made on and the next ones;
/// returns the largest error's size.
fn decision_errors(
    rule: &PassRule,
    e: &Experience,
    outputs: &[f64],
    next: Option<&[f64]>,
    errors: &mut [f64],
) -> f64 {
    let target = q_target(e.reward, rule.gamma, next);
    errors.fill(0.0);
    errors[e.action] = target - outputs[e.action];
    if let Some(margin) = rule.dominance_margin {
        let cap = target * (1.0 - margin);
        for (b, (&o, err)) in outputs.iter().zip(errors.iter_mut()).enumerate() {
            if b != e.action && o > cap {
                *err = cap - o;
            }
        }
    }
    errors.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Copies the utilities of the step just taken into `into`, refused if not finite (into
/// buffers kept for the pass, so that a step allocates nothing).
fn checked(into: &mut [f64], outputs: &[f64], what: &'static str) -> Result<()> {
    check_utilities(outputs, what)?;
    into.copy_from_slice(outputs);
    Ok(())
}

/// The largest input size of `trial` if every observation of it (the one after the last
/// included) is one `net` takes, of its width and finite; `None` if one is not, and a step on
/// it would be refused.
fn input_bound(net: &Tth, trial: &StoredTrial) -> Option<f64> {
    let observations = trial.steps.iter().map(|e| &e.observation);
    let mut bound: f64 = 0.0;
    for o in observations.chain(trial.last_observation.as_ref()) {
        if o.len() != net.inputs() || o.iter().any(|x| !x.is_finite()) {
            return None;
        }
        bound = o.iter().fold(bound, |b, x| b.max(x.abs()));
    }
    Some(bound)
}

/// Where the run up to decision `k` may start after a reset and reach it in the state of the
/// run from the start, to the bit: `k - H`, `H` the network's memory in steps
/// ([`Tth::memory_steps`], which says why). And it must miss nothing the run from the start
/// would have refused: its earlier steps' inputs are checked by [`input_bound`], and their
/// outputs cannot be other than finite when [`Tth::activations_bounded`] holds for the trial's
/// inputs. Otherwise (the clock held on repeated inputs, a wrong observation, weights so large
/// that an output might overflow) from the start, as before.
fn window_start(net: &Tth, k: usize, bound: Option<f64>) -> usize {
    match (net.memory_steps(), bound) {
        (Some(memory), Some(b)) if memory < k && net.activations_bounded(b) => k - memory,
        _ => 0,
    }
}

/// The largest error a pass may meet before it counts as diverging: utilities are sums of
/// discounted rewards, and no task here comes near this.
pub const DIVERGED_ERROR: f64 = 1e6;

/// Whether `error` is learning gone numerically wrong (a non-finite utility or weight, or an
/// error beyond [`DIVERGED_ERROR`]), which a smaller learning rate may cure.
pub fn is_divergence(error: &RlError) -> bool {
    use tth_core::TthError;
    match error {
        RlError::NonFinite { .. } | RlError::Diverged { .. } => true,
        RlError::Engine(e) => matches!(
            e,
            TthError::Diverged { .. } | TthError::Divergence { .. } | TthError::NonFinite { .. }
        ),
        RlError::Trial { error, .. } => is_divergence(error),
        _ => false,
    }
}

/// One pass over `trial` into `net`, learning its decisions from `from` on (the earlier ones
/// are only run through, to give the later ones their context); returns the largest error of
/// the pass (each decision's before its update). `what` names the network in errors.
pub fn replay_pass(
    net: &mut Tth,
    trial: &StoredTrial,
    order: ReplayOrder,
    rule: &PassRule,
    from: usize,
    what: &'static str,
) -> Result<f64> {
    if from >= trial.steps.len() {
        return Ok(0.0);
    }
    let largest = match order {
        ReplayOrder::Forward => forward_pass(net, trial, rule, from, what)?,
        ReplayOrder::Backward => backward_pass(net, trial, rule, from, what)?,
    };
    if largest > DIVERGED_ERROR {
        return Err(RlError::NonFinite {
            network: what,
            output: 0,
            value: largest,
        });
    }
    Ok(largest)
}

/// Steps `net` on the observation after decision `k` (its utilities into `next`, refused if
/// not finite), if the trial goes on after it: whether it does.
fn step_next(
    net: &mut Tth,
    trial: &StoredTrial,
    k: usize,
    next: &mut [f64],
    what: &'static str,
) -> Result<bool> {
    match trial.next_observation(k) {
        Some(o) => {
            checked(next, net.step(o)?, what)?;
            Ok(true)
        }
        None => Ok(false),
    }
}

/// The decisions in time order, each learned after the next step (the online updates).
fn forward_pass(
    net: &mut Tth,
    trial: &StoredTrial,
    rule: &PassRule,
    from: usize,
    what: &'static str,
) -> Result<f64> {
    let n = trial.steps.len();
    let m = net.outputs();
    let (mut outputs, mut next, mut errors) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    let mut largest: f64 = 0.0;
    net.reset();
    checked(&mut outputs, net.step(&trial.steps[0].observation)?, what)?;
    for k in 0..n {
        let has_next = step_next(net, trial, k, &mut next, what)?;
        if k >= from {
            let e = &trial.steps[k];
            let after = has_next.then_some(next.as_slice());
            let size = decision_errors(rule, e, &outputs, after, &mut errors);
            largest = largest.max(size);
            net.learn_errors(&errors, usize::from(has_next))?;
        }
        if !has_next || k + 1 == n {
            break;
        }
        std::mem::swap(&mut outputs, &mut next);
    }
    Ok(largest)
}

/// The decisions last first, each after running the network up to it again from a reset:
/// from [`window_start`] on, except for the last one learned (decision `from`), run from the
/// trial's start so that the network is left as the full runs leave it (its activations and
/// input history those of the trial's start; only its count of forward steps is smaller).
fn backward_pass(
    net: &mut Tth,
    trial: &StoredTrial,
    rule: &PassRule,
    from: usize,
    what: &'static str,
) -> Result<f64> {
    let m = net.outputs();
    let (mut outputs, mut next, mut errors) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    let mut largest: f64 = 0.0;
    let bound = input_bound(net, trial);
    for k in (from..trial.steps.len()).rev() {
        // The memory is read again for every decision: a learn may have grown a unit higher.
        let start = if k == from {
            0
        } else {
            window_start(net, k, bound)
        };
        net.reset();
        for e in &trial.steps[start..=k] {
            checked(&mut outputs, net.step(&e.observation)?, what)?;
        }
        let has_next = step_next(net, trial, k, &mut next, what)?;
        let e = &trial.steps[k];
        let after = has_next.then_some(next.as_slice());
        let size = decision_errors(rule, e, &outputs, after, &mut errors);
        largest = largest.max(size);
        net.learn_errors(&errors, usize::from(has_next))?;
    }
    Ok(largest)
}

/// Experience replay for a Q-learner: after each trial, the most recent `trials` trials are
/// replayed `passes` times each, newest first, in `order`; the teacher's lessons (if given to
/// the learner) `lesson_passes` times each, once the learner has earned a reward itself (a
/// lesson's last event earns the reward of the learner's first rewarded trial: a
/// demonstration records what the teacher did, not what it earned). `trials: 0` and
/// `lesson_passes: 0` is no replay, the paper's online Q-learning.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ReplayConfig {
    /// The buffer: how many recent trials are kept (newest first in replay).
    pub trials: usize,
    /// Passes over each kept trial after every trial.
    pub passes: usize,
    /// Passes over each lesson after every trial.
    pub lesson_passes: usize,
    /// The order of every pass.
    pub order: ReplayOrder,
}

impl Default for ReplayConfig {
    /// No replay (the paper's setting).
    fn default() -> Self {
        ReplayConfig {
            trials: 0,
            passes: 1,
            lesson_passes: 0,
            order: ReplayOrder::Backward,
        }
    }
}

impl ReplayConfig {
    /// Whether anything is replayed.
    pub fn is_off(&self) -> bool {
        (self.trials == 0 || self.passes == 0) && self.lesson_passes == 0
    }

    /// The most trials kept, and the most passes of either kind: replay costs their product
    /// after every trial.
    pub const MAX: usize = 10_000;

    /// Checks that every count is at most [`ReplayConfig::MAX`].
    pub fn validate(&self) -> Result<()> {
        for (field, n) in [
            ("trials", self.trials),
            ("passes", self.passes),
            ("lesson_passes", self.lesson_passes),
        ] {
            if n > Self::MAX {
                return Err(RlError::InvalidConfig {
                    field,
                    reason: format!("must be at most {}, got {n}", Self::MAX),
                });
            }
        }
        Ok(())
    }
}

/// The most recent trials, at most `capacity` of them (the oldest goes first).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ReplayBuffer {
    capacity: usize,
    trials: VecDeque<StoredTrial>,
}

impl ReplayBuffer {
    /// An empty buffer for `capacity` trials.
    pub fn new(capacity: usize) -> Self {
        ReplayBuffer {
            capacity,
            trials: VecDeque::with_capacity(capacity),
        }
    }

    /// Keeps `trial`, dropping the oldest if full (nothing is kept at capacity 0).
    pub fn push(&mut self, trial: StoredTrial) {
        if self.capacity == 0 {
            return;
        }
        if self.trials.len() == self.capacity {
            self.trials.pop_front();
        }
        self.trials.push_back(trial);
    }

    /// Trials kept.
    pub fn len(&self) -> usize {
        self.trials.len()
    }

    /// Whether no trial is kept.
    pub fn is_empty(&self) -> bool {
        self.trials.is_empty()
    }

    /// Newest first.
    pub fn newest_first(&self) -> impl Iterator<Item = &StoredTrial> {
        self.trials.iter().rev()
    }
}

/// The replay part of a learner: its configuration, the buffer of recent trials, the lessons,
/// and the trial being recorded.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Replayer {
    /// What is replayed, and how often.
    pub config: ReplayConfig,
    buffer: ReplayBuffer,
    lessons: Vec<Demonstration>,
    /// The reward of the learner's first rewarded trial, which its lessons end with.
    lesson_reward: Option<f64>,
    #[serde(skip)]
    current: StoredTrial,
}

impl Replayer {
    /// Replay as `config` says, with the teacher's `lessons`.
    pub fn new(config: ReplayConfig, lessons: Vec<Demonstration>) -> Self {
        Replayer {
            config,
            buffer: ReplayBuffer::new(config.trials),
            lessons,
            lesson_reward: None,
            current: StoredTrial::default(),
        }
    }

    /// The recent trials kept.
    pub fn buffer(&self) -> &ReplayBuffer {
        &self.buffer
    }

    fn keeps_trials(&self) -> bool {
        self.config.trials > 0
    }

    /// A trial starts.
    pub fn start(&mut self) {
        self.current.steps.clear();
        self.current.last_observation = None;
    }

    /// One decision of the running trial (kept only if trials are replayed).
    pub fn record(&mut self, observation: &[f64], action: usize, reward: f64, terminal: bool) {
        if self.keeps_trials() {
            self.current.steps.push(Experience {
                observation: observation.to_vec(),
                action,
                reward,
                terminal,
            });
        }
    }

    /// The running trial was cut short: its last target bootstrapped from `observation`.
    pub fn cut_short(&mut self, observation: &[f64]) {
        if self.keeps_trials() {
            self.current.last_observation = Some(observation.to_vec());
        }
    }

    /// The trial is over (it earned `reward`): keep it, then replay into `net` with plain
    /// Q-learning at discount `gamma`.
    pub fn after_trial(&mut self, net: &mut Tth, reward: f64, gamma: f64) -> Result<()> {
        if reward > 0.0 && self.lesson_reward.is_none() {
            self.lesson_reward = Some(reward);
        }
        if self.keeps_trials() && !self.current.steps.is_empty() {
            self.buffer.push(std::mem::take(&mut self.current));
        }
        let rule = PassRule {
            gamma,
            dominance_margin: None,
        };
        let order = self.config.order;
        for trial in self.buffer.newest_first() {
            for _ in 0..self.config.passes {
                replay_pass(net, trial, order, &rule, 0, "Q-learning")?;
            }
        }
        if let Some(reward) = self.lesson_reward {
            for lesson in &self.lessons {
                let lesson = StoredTrial::from_demonstration(lesson, reward);
                for _ in 0..self.config.lesson_passes {
                    replay_pass(net, &lesson, order, &rule, 0, "Q-learning")?;
                }
            }
        }
        Ok(())
    }
}
