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
//! learned after running the network forward over the trial up to it (a pass over `T`
//! decisions takes `T (T + 1) / 2` forward steps, and each learn is an online learn of that
//! decision in its context).

use crate::error::{Result, RlError};
use crate::imitation::Demonstration;
use crate::qlearn::q_target;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use tth_core::Tth;

/// One decision of a stored trial: what was seen, what was done, what it earned, and whether
/// the trial ended there (so the target has no next utility).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Experience {
    pub observation: Vec<f64>,
    pub action: usize,
    pub reward: f64,
    pub terminal: bool,
}

/// A trial as replay needs it: its decisions and, when it did not end in a terminal state
/// (cut short), the observation after the last decision, whose utilities its target uses.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct StoredTrial {
    pub steps: Vec<Experience>,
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
        for (a, b) in self.steps.iter().zip(&other.steps) {
            if a.observation != b.observation {
                return false;
            }
            if a.action != b.action {
                return true;
            }
        }
        false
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

/// The utilities of the step just taken, refused if not finite.
fn checked(outputs: &[f64], what: &str) -> Result<Vec<f64>> {
    match outputs.iter().position(|o| !o.is_finite()) {
        Some(i) => Err(RlError::NonFinite(format!("{what}, output {i}"))),
        None => Ok(outputs.to_vec()),
    }
}

/// One pass over `trial` into `net`; returns the largest error of the pass (before its
/// updates). `what` names the network in errors.
pub fn replay_pass(
    net: &mut Tth,
    trial: &StoredTrial,
    order: ReplayOrder,
    rule: &PassRule,
    what: &str,
) -> Result<f64> {
    let n = trial.steps.len();
    let mut errors = vec![0.0; net.outputs()];
    let mut largest: f64 = 0.0;
    if n == 0 {
        return Ok(0.0);
    }
    match order {
        ReplayOrder::Forward => {
            net.reset();
            let mut outputs = checked(net.step(&trial.steps[0].observation)?, what)?;
            for k in 0..n {
                let next = match trial.next_observation(k) {
                    Some(o) => Some(checked(net.step(o)?, what)?),
                    None => None,
                };
                let e = &trial.steps[k];
                let size = decision_errors(rule, e, &outputs, next.as_deref(), &mut errors);
                largest = largest.max(size);
                net.learn_errors(&errors, usize::from(next.is_some()))?;
                match next {
                    Some(o) if k + 1 < n => outputs = o,
                    _ => break,
                }
            }
        }
        ReplayOrder::Backward => {
            for k in (0..n).rev() {
                net.reset();
                let mut outputs = Vec::new();
                for e in &trial.steps[..=k] {
                    outputs = checked(net.step(&e.observation)?, what)?;
                }
                let next = match trial.next_observation(k) {
                    Some(o) => Some(checked(net.step(o)?, what)?),
                    None => None,
                };
                let e = &trial.steps[k];
                let size = decision_errors(rule, e, &outputs, next.as_deref(), &mut errors);
                largest = largest.max(size);
                net.learn_errors(&errors, usize::from(next.is_some()))?;
            }
        }
    }
    Ok(largest)
}

/// Experience replay for a Q-learner: after each trial, the most recent `trials` trials are
/// replayed `passes` times each, newest first, in `order`; the teacher's lessons (if given to
/// the learner) `lesson_passes` times each. `trials: 0` and `lesson_passes: 0` is no replay,
/// the paper's online Q-learning.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ReplayConfig {
    /// The buffer: how many recent trials are kept.
    pub trials: usize,
    /// Passes over each kept trial after every trial.
    pub passes: usize,
    /// Passes over each lesson after every trial.
    pub lesson_passes: usize,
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
}

/// The most recent trials, at most `capacity` of them (the oldest goes first).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ReplayBuffer {
    capacity: usize,
    trials: VecDeque<StoredTrial>,
}

impl ReplayBuffer {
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

    pub fn len(&self) -> usize {
        self.trials.len()
    }

    pub fn is_empty(&self) -> bool {
        self.trials.is_empty()
    }

    /// Newest first.
    pub fn newest_first(&self) -> impl Iterator<Item = &StoredTrial> {
        self.trials.iter().rev()
    }
}
