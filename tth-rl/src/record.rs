//! What a trial leaves behind, and the measures taken over many: reward per trial, trials to the
//! first solution, units over time.

use serde::{Deserialize, Serialize};

/// One decision of a trial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    /// What the learner saw before deciding.
    pub observation: Vec<f64>,
    /// The utilities it decided from (the network's outputs, before learning).
    pub outputs: Vec<f64>,
    pub action: usize,
    pub reward: f64,
}

/// One trial from reset to its end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// 1-based number of the trial within its phase.
    pub trial: usize,
    pub steps: Vec<StepRecord>,
    /// The sum of the rewards.
    pub reward: f64,
    /// The environment ended the trial (rather than a step limit).
    pub terminated: bool,
    /// The trial earned a positive reward: the task was solved.
    pub solved: bool,
    /// The largest temporal-difference error of the chosen actions (how far from converged).
    pub largest_error: f64,
    /// High-level units of the learning network after the trial.
    pub high_level_units: usize,
}

impl TrialRecord {
    /// Trial number `trial` before its first step: no steps, no reward.
    pub fn new(trial: usize) -> Self {
        TrialRecord {
            trial,
            steps: Vec::new(),
            reward: 0.0,
            terminated: false,
            solved: false,
            largest_error: 0.0,
            high_level_units: 0,
        }
    }

    /// The actions taken, in order.
    pub fn actions(&self) -> Vec<usize> {
        self.steps.iter().map(|s| s.action).collect()
    }
}

/// Trials of one phase and the measures over them.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TrialLog {
    pub trials: Vec<TrialRecord>,
}

impl TrialLog {
    pub fn push(&mut self, record: TrialRecord) {
        self.trials.push(record);
    }

    pub fn len(&self) -> usize {
        self.trials.len()
    }

    pub fn is_empty(&self) -> bool {
        self.trials.is_empty()
    }

    /// The 1-based number of the first solved trial.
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
}

/// The median of trial counts, unsolved runs (`None`) counting as larger than any number.
/// With an even count it is the lower middle value, so it is always a count that happened.
pub fn median_trials(counts: &[Option<usize>]) -> Option<usize> {
    let mut sorted: Vec<Option<usize>> = counts.to_vec();
    sorted.sort_by_key(|c| c.unwrap_or(usize::MAX));
    sorted
        .get(sorted.len().saturating_sub(1) / 2)
        .copied()
        .flatten()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_counts_failures_as_largest() {
        assert_eq!(median_trials(&[Some(3), None, Some(1)]), Some(3));
        assert_eq!(median_trials(&[Some(3), None, None]), None);
        assert_eq!(
            median_trials(&[Some(4), Some(2), Some(9), Some(7)]),
            Some(4)
        );
        assert_eq!(median_trials(&[]), None);
    }
}
