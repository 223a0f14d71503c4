//! A memoryless tabular Q-learner: one utility per (observation, action), the observation taken
//! as it is, no context. The baseline that shows what the high-level units add: in the paper's
//! Fig. 1 task `no_light` needs three different actions (steps 1, 3 and 6), so no table of this
//! kind can hold a policy that solves it.

use crate::env::Environment;
use crate::error::Result;
use crate::explore::{Exploration, argmax};
use crate::qlearn::{QConfig, q_target};
use crate::record::{StepRecord, TrialRecord};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

/// Utilities keyed by the observation's bit pattern (exact match: for one-hot sensations).
#[derive(Debug, Clone, PartialEq)]
pub struct TabularQ {
    actions: usize,
    learning_rate: f64,
    table: BTreeMap<Vec<u64>, Vec<f64>>,
}

fn key(observation: &[f64]) -> Vec<u64> {
    observation.iter().map(|v| v.to_bits()).collect()
}

impl TabularQ {
    pub fn new(actions: usize, learning_rate: f64) -> Self {
        TabularQ {
            actions,
            learning_rate,
            table: BTreeMap::new(),
        }
    }

    /// The utilities of an observation (zero until learned).
    pub fn utilities(&self, observation: &[f64]) -> Vec<f64> {
        self.table
            .get(&key(observation))
            .cloned()
            .unwrap_or_else(|| vec![0.0; self.actions])
    }

    /// The greedy action of an observation.
    pub fn greedy(&self, observation: &[f64]) -> usize {
        argmax(&self.utilities(observation))
    }

    /// One trial of one-step Q-learning.
    pub fn trial(
        &mut self,
        env: &mut dyn Environment,
        exploration: &dyn Exploration,
        rng: &mut ChaCha8Rng,
        env_seed: u64,
        config: &QConfig,
        trial: usize,
    ) -> Result<TrialRecord> {
        let mut observation = env.reset(env_seed);
        let mut record = TrialRecord::new(trial);
        for _ in 0..config.max_steps {
            let outputs = self.utilities(&observation);
            let action = exploration.choose(&outputs, rng);
            let t = env.step(action)?;
            record.reward += t.reward;
            let next = (!t.terminated).then(|| self.utilities(&t.observation));
            let error = q_target(t.reward, config.gamma, next.as_deref()) - outputs[action];
            record.largest_error = record.largest_error.max(error.abs());
            let actions = self.actions;
            self.table
                .entry(key(&observation))
                .or_insert_with(|| vec![0.0; actions])[action] += self.learning_rate * error;
            record.steps.push(StepRecord {
                observation,
                outputs,
                action,
                reward: t.reward,
            });
            record.terminated = t.terminated;
            if t.terminated || t.truncated {
                break;
            }
            observation = t.observation;
        }
        record.solved = record.reward > 0.0;
        Ok(record)
    }

    /// Whether the greedy policy solves `env` (reset with `seed`).
    pub fn greedy_solves(
        &self,
        env: &mut dyn Environment,
        seed: u64,
        max_steps: usize,
    ) -> Result<bool> {
        let mut observation = env.reset(seed);
        let mut reward = 0.0;
        for _ in 0..max_steps {
            let t = env.step(self.greedy(&observation))?;
            reward += t.reward;
            if t.terminated || t.truncated {
                break;
            }
            observation = t.observation;
        }
        Ok(reward > 0.0)
    }
}
