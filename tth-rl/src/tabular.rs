//! A memoryless tabular Q-learner: one utility per (observation, action), the observation taken
//! as it is, no context. The baseline that shows what the high-level units add: in the paper's
//! Fig. 1 task `no_light` needs three different actions (steps 1, 3 and 6), so no table of this
//! kind can hold a policy that solves it.

use crate::env::{Environment, Episode};
use crate::error::Result;
use crate::explore::Exploration;
use crate::qlearn::{QConfig, q_target};
use crate::record::{StepRecord, TrialEnd, TrialRecord};
use crate::rollout::{Rollout, rollout_with};
use crate::trial::{Flow, Learner, StepView, Trial, TrialError};
use std::collections::BTreeMap;
use tth_core::Rng;

/// Utilities keyed by the observation's bit pattern (exact match: for one-hot sensations),
/// with the exploration and the stream it learns with.
#[derive(Debug, Clone, PartialEq)]
pub struct TabularQ<X> {
    actions: usize,
    learning_rate: f64,
    table: BTreeMap<Vec<u64>, Vec<f64>>,
    /// The discount and the step limit.
    pub config: QConfig,
    /// How actions are chosen while learning.
    pub exploration: X,
    rng: Rng,
}

fn key(observation: &[f64]) -> Vec<u64> {
    observation.iter().map(|v| v.to_bits()).collect()
}

impl<X: Exploration> TabularQ<X> {
    /// An empty table for `actions` actions, learning at `learning_rate`.
    pub fn new(
        actions: usize,
        learning_rate: f64,
        config: QConfig,
        exploration: X,
        rng: Rng,
    ) -> Self {
        TabularQ {
            actions,
            learning_rate,
            table: BTreeMap::new(),
            config,
            exploration,
            rng,
        }
    }

    /// The utilities of an observation (zero until learned).
    pub fn utilities(&self, observation: &[f64]) -> Vec<f64> {
        self.table
            .get(&key(observation))
            .cloned()
            .unwrap_or_else(|| vec![0.0; self.actions])
    }

    /// One trial of one-step Q-learning, recording into `record`.
    fn run(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
        record: &mut TrialRecord,
    ) -> Result<()> {
        let mut observation = vec![0.0; env.observation_space().size()];
        let mut next = observation.clone();
        env.reset(trial.episode, &mut observation)?;
        for _ in 0..self.config.max_steps {
            let outputs = self.utilities(&observation);
            let action = self.exploration.choose(&outputs, &mut self.rng);
            let outcome = env.step(action, &mut next)?;
            record.reward += outcome.reward;
            let next_utilities = (!outcome.terminated).then(|| self.utilities(&next));
            let error = q_target(outcome.reward, self.config.gamma, next_utilities.as_deref())
                - outputs[action];
            record.largest_error = record.largest_error.max(error.abs());
            let actions = self.actions;
            self.table
                .entry(key(&observation))
                .or_insert_with(|| vec![0.0; actions])[action] += self.learning_rate * error;
            record.step_count += 1;
            if trial.keep_steps {
                record.steps.push(StepRecord {
                    observation: observation.clone(),
                    outputs: outputs.clone(),
                    action,
                    reward: outcome.reward,
                });
            }
            let flow = hook(&StepView {
                trial: trial.number,
                step: record.step_count,
                observation: &observation,
                utilities: &outputs,
                action,
                outcome,
                error,
                network: None,
            });
            if outcome.ended() || flow == Flow::Stop {
                record.end = if outcome.terminated {
                    TrialEnd::Terminated
                } else if outcome.truncated {
                    TrialEnd::Truncated
                } else {
                    TrialEnd::Stopped
                };
                return Ok(());
            }
            std::mem::swap(&mut observation, &mut next);
        }
        record.end = TrialEnd::StepLimit;
        Ok(())
    }
}

impl<X: Exploration> Learner for TabularQ<X> {
    fn trial_with(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
    ) -> Result<TrialRecord, TrialError> {
        let mut record = TrialRecord::new(trial.number, trial.episode);
        let result = self.run(env, trial, hook, &mut record);
        record.solved = record.reward > 0.0;
        match result {
            Ok(()) => Ok(record),
            Err(error) => Err(TrialError::new(error, record)),
        }
    }

    fn greedy(
        &self,
        env: &mut dyn Environment,
        episode: Episode,
        max_steps: usize,
    ) -> Result<Rollout> {
        rollout_with(env, episode, max_steps, |observation| {
            Ok(self.utilities(observation))
        })
    }
}
