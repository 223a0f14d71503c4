//! What a trial leaves behind, and the measures taken over many: reward per trial, trials to the
//! first solution, units over time.
//!
//! A [`TrialRecord`] is a summary (reward, number of steps, how the trial ended, the largest
//! error, units); the per-step records are kept only when the trial asks for them
//! ([`Trial::keeping_steps`](crate::Trial::keeping_steps)), so long runs keep nothing per step.

use crate::env::Episode;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;

/// One decision of a trial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    /// What the learner saw before deciding.
    pub observation: Vec<f64>,
    /// The utilities it decided from (the network's outputs, before learning).
    pub outputs: Vec<f64>,
    /// The action taken.
    pub action: usize,
    /// The reward for it.
    pub reward: f64,
}

/// How a trial ended. Nothing ends a trial silently: a step limit, a hook or an error each has
/// its own value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrialEnd {
    /// The environment ended the episode by the task's own logic.
    Terminated,
    /// The environment cut the episode short (its own limit on steps or time).
    Truncated,
    /// The learner's step limit (`max_steps`) was reached first.
    StepLimit,
    /// The continual learner stops at the first reward (the paper's "suspend learning").
    Rewarded,
    /// The per-step hook asked to stop (a step budget, say).
    Stopped,
    /// An error ended it (the [`TrialError`](crate::TrialError) that carries this record says
    /// which).
    Failed,
}

impl TrialEnd {
    /// The name serde writes.
    pub fn name(self) -> &'static str {
        match self {
            TrialEnd::Terminated => "terminated",
            TrialEnd::Truncated => "truncated",
            TrialEnd::StepLimit => "step_limit",
            TrialEnd::Rewarded => "rewarded",
            TrialEnd::Stopped => "stopped",
            TrialEnd::Failed => "failed",
        }
    }
}

/// One trial from reset to its end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// The number the caller gave the trial (1-based within its phase, by convention).
    pub trial: usize,
    /// How the environment was reset.
    pub episode: Episode,
    /// Decisions taken.
    pub step_count: usize,
    /// Every decision, if the trial kept them; empty otherwise.
    pub steps: Vec<StepRecord>,
    /// The sum of the rewards.
    pub reward: f64,
    /// How the trial ended.
    pub end: TrialEnd,
    /// The trial earned a positive reward (its own path, exploring and learning as it went:
    /// whether the task is learned is the greedy path's judgement, [`Rollout::solved`]).
    ///
    /// [`Rollout::solved`]: crate::Rollout::solved
    pub solved: bool,
    /// The largest temporal-difference error of the chosen actions (how far from converged).
    pub largest_error: f64,
    /// High-level units of the learning network after the trial.
    pub high_level_units: usize,
    /// Why the environment ended the episode, in its own words
    /// ([`Environment::ending`](crate::Environment::ending)); `None` when the environment does
    /// not say, or when the learner, a hook or an error ended the trial first.
    pub ending: Option<Cow<'static, str>>,
}

impl TrialRecord {
    /// Trial number `trial` before its first step: no steps, no reward.
    pub fn new(trial: usize, episode: Episode) -> Self {
        TrialRecord {
            trial,
            episode,
            step_count: 0,
            steps: Vec::new(),
            reward: 0.0,
            end: TrialEnd::StepLimit,
            solved: false,
            largest_error: 0.0,
            high_level_units: 0,
            ending: None,
        }
    }

    /// The actions taken, in order (empty unless the trial kept its steps).
    pub fn actions(&self) -> Vec<usize> {
        self.steps.iter().map(|s| s.action).collect()
    }

    /// Whether the environment ended the trial by the task's own logic.
    pub fn terminated(&self) -> bool {
        self.end == TrialEnd::Terminated
    }

    /// Whether something outside the task cut the trial short: the environment's limit, the
    /// learner's step limit, or a hook.
    pub fn truncated(&self) -> bool {
        matches!(
            self.end,
            TrialEnd::Truncated | TrialEnd::StepLimit | TrialEnd::Stopped
        )
    }
}

/// Trials of one phase and the measures over them.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TrialLog {
    /// The trials, in order.
    pub trials: Vec<TrialRecord>,
}

impl TrialLog {
    /// Adds a trial.
    pub fn push(&mut self, record: TrialRecord) {
        self.trials.push(record);
    }

    /// Number of trials.
    pub fn len(&self) -> usize {
        self.trials.len()
    }

    /// Whether there are no trials.
    pub fn is_empty(&self) -> bool {
        self.trials.is_empty()
    }

    /// The number of the first solved trial.
    pub fn first_solution(&self) -> Option<usize> {
        self.trials.iter().find(|t| t.solved).map(|t| t.trial)
    }

    /// Reward of every trial, in order.
    pub fn rewards(&self) -> Vec<f64> {
        self.trials.iter().map(|t| t.reward).collect()
    }

    /// High-level units after every trial, in order.
    pub fn units(&self) -> Vec<usize> {
        self.trials.iter().map(|t| t.high_level_units).collect()
    }

    /// Decisions over all trials.
    pub fn steps(&self) -> usize {
        self.trials.iter().map(|t| t.step_count).sum()
    }
}

/// The median of trial counts, runs that never got there (`None`) counting as larger than any
/// number: the middle value, or the mean of the two middle values of an even count. `None`
/// when the median falls on a run that never got there (more than half of them, or exactly
/// half with an even count).
pub fn median_trials(counts: &[Option<usize>]) -> Option<f64> {
    let mut sorted: Vec<Option<usize>> = counts.to_vec();
    sorted.sort_by_key(|c| c.unwrap_or(usize::MAX));
    let n = sorted.len();
    if n == 0 {
        return None;
    }
    let (lower, upper) = (sorted[(n - 1) / 2]?, sorted[n / 2]?);
    Some((lower as f64 + upper as f64) / 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_counts_failures_as_largest() {
        assert_eq!(median_trials(&[Some(3), None, Some(1)]), Some(3.0));
        assert_eq!(median_trials(&[Some(3), None, None]), None);
        assert_eq!(
            median_trials(&[Some(4), Some(2), Some(9), Some(7)]),
            Some(5.5)
        );
        assert_eq!(median_trials(&[Some(4), Some(2), None, None]), None);
        assert_eq!(median_trials(&[Some(4), Some(2), Some(1), None]), Some(3.0));
        assert_eq!(median_trials(&[]), None);
    }
}
