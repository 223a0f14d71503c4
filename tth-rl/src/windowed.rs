//! Windowed tabular Q-learning: one utility per (recent past, action), where the recent past
//! is the last `k` observations and the `k` actions before them,
//! `(o_t, a_{t-1}, o_{t-1}, ..., o_{t-k+1}, a_{t-k})`. With `k = 1` the key is the observation
//! and the action that led to it. The baseline for hidden-state tasks: it remembers exactly
//! `k` steps, no more and no less, where a TTH grows the context it needs. At the start of an
//! episode the window holds what there is (a shorter key, distinct from every full one).

use crate::env::Environment;
use crate::error::{Result, RlError};
use crate::explore::Exploration;
use crate::policy::{GreedyPolicy, unique_argmax};
use crate::qlearn::{QConfig, q_target};
use crate::record::{StepRecord, TrialRecord};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::{HashMap, VecDeque};

/// The parameters of windowed tabular Q-learning.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindowedConfig {
    /// Observations (and actions) in the key, at least 1.
    pub window: usize,
    /// The step size towards each target, in (0, 1].
    pub learning_rate: f64,
}

impl WindowedConfig {
    /// Checks the parameters' ranges.
    pub fn validate(&self) -> Result<()> {
        if self.window == 0 {
            return Err(RlError::InvalidConfig {
                field: "window",
                reason: "must be at least 1 (the memoryless table is TabularQ)".into(),
            });
        }
        if !(self.learning_rate > 0.0 && self.learning_rate <= 1.0) {
            return Err(RlError::InvalidConfig {
                field: "learning_rate",
                reason: format!("{} must be in (0, 1]", self.learning_rate),
            });
        }
        Ok(())
    }
}

/// The last `k` observations (as bit patterns: exact matches, for discrete observations) and
/// the `k` actions before them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Window {
    k: usize,
    observations: VecDeque<Vec<u64>>,
    actions: VecDeque<usize>,
}

impl Window {
    /// An empty window of `k`.
    pub fn new(k: usize) -> Self {
        Window {
            k,
            observations: VecDeque::with_capacity(k + 1),
            actions: VecDeque::with_capacity(k + 1),
        }
    }

    /// Forgets everything (a new episode).
    pub fn clear(&mut self) {
        self.observations.clear();
        self.actions.clear();
    }

    /// A new observation: the most recent one from now on.
    pub fn observe(&mut self, observation: &[f64]) {
        self.observations
            .push_front(observation.iter().map(|v| v.to_bits()).collect());
        self.observations.truncate(self.k);
    }

    /// The action taken after the most recent observation.
    pub fn act(&mut self, action: usize) {
        self.actions.push_front(action);
        self.actions.truncate(self.k);
    }

    /// The table key: how many observations and actions, then the observations (most recent
    /// first), then the actions.
    pub fn key(&self) -> Vec<u64> {
        let mut key = vec![self.observations.len() as u64, self.actions.len() as u64];
        key.extend(self.observations.iter().flatten());
        key.extend(self.actions.iter().map(|&a| a as u64));
        key
    }
}

/// The table of utilities, keyed by the window.
#[derive(Debug, Clone, PartialEq)]
pub struct WindowedQ {
    actions: usize,
    config: WindowedConfig,
    table: HashMap<Vec<u64>, Vec<f64>>,
}

impl WindowedQ {
    /// An empty table for `actions` actions.
    pub fn new(actions: usize, config: WindowedConfig) -> Result<Self> {
        config.validate()?;
        Ok(WindowedQ {
            actions,
            config,
            table: HashMap::new(),
        })
    }

    /// The parameters.
    pub fn config(&self) -> WindowedConfig {
        self.config
    }

    /// The keys with an entry: the table's size, what it has grown to.
    pub fn entries(&self) -> usize {
        self.table.len()
    }

    /// The utilities under `key` (zero until learned).
    pub fn utilities(&self, key: &[u64]) -> Vec<f64> {
        self.table
            .get(key)
            .cloned()
            .unwrap_or_else(|| vec![0.0; self.actions])
    }

    /// One trial of one-step Q-learning in `env`, reset with `env_seed`.
    pub fn trial(
        &mut self,
        env: &mut dyn Environment,
        exploration: &dyn Exploration,
        rng: &mut ChaCha8Rng,
        env_seed: u64,
        config: &QConfig,
        trial: usize,
    ) -> Result<TrialRecord> {
        let mut window = Window::new(self.config.window);
        let mut observation = env.reset(env_seed);
        window.observe(&observation);
        let mut key = window.key();
        let mut record = TrialRecord::new(trial);
        for _ in 0..config.max_steps {
            let outputs = self.utilities(&key);
            let action = exploration.choose(&outputs, rng);
            let t = env.step(action)?;
            record.reward += t.reward;
            window.act(action);
            window.observe(&t.observation);
            let next_key = window.key();
            let next = (!t.terminated).then(|| self.utilities(&next_key));
            let error = q_target(t.reward, config.gamma, next.as_deref()) - outputs[action];
            record.largest_error = record.largest_error.max(error.abs());
            let actions = self.actions;
            self.table.entry(key).or_insert_with(|| vec![0.0; actions])[action] +=
                self.config.learning_rate * error;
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
            key = next_key;
        }
        record.solved = record.reward > 0.0;
        record.high_level_units = self.entries();
        Ok(record)
    }

    /// The greedy policy of the table as it is now.
    pub fn greedy(&self) -> WindowedGreedy<'_> {
        WindowedGreedy {
            q: self,
            window: Window::new(self.config.window),
        }
    }
}

/// The greedy policy of a [`WindowedQ`]: it keeps its own window.
#[derive(Debug, Clone)]
pub struct WindowedGreedy<'a> {
    q: &'a WindowedQ,
    window: Window,
}

impl GreedyPolicy for WindowedGreedy<'_> {
    fn reset(&mut self) {
        self.window.clear();
    }

    fn act(&mut self, observation: &[f64]) -> Result<Option<usize>> {
        self.window.observe(observation);
        let action = unique_argmax(&self.q.utilities(&self.window.key()));
        if let Some(a) = action {
            self.window.act(a);
        }
        Ok(action)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_holds_k_observations_and_the_k_actions_before_them() {
        let mut w = Window::new(2);
        w.observe(&[1.0, 0.0]);
        let first = w.key();
        assert_eq!(first[..2], [1, 0], "one observation, no action yet");
        w.act(3);
        w.observe(&[0.0, 1.0]);
        w.act(1);
        w.observe(&[1.0, 0.0]);
        let key = w.key();
        // o_t, o_{t-1}, then a_{t-1} = 1, a_{t-2} = 3.
        let bits = |v: [f64; 2]| v.map(f64::to_bits);
        let mut expected = vec![2, 2];
        expected.extend(bits([1.0, 0.0]));
        expected.extend(bits([0.0, 1.0]));
        expected.extend([1, 3]);
        assert_eq!(key, expected);
        assert_ne!(key, first);
        assert!(
            WindowedConfig {
                window: 0,
                learning_rate: 0.5
            }
            .validate()
            .is_err()
        );
    }
}
