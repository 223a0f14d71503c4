//! Windowed tabular Q-learning: one utility per (recent past, action), where the recent past
//! is the last `k` observations and the `k` actions before them,
//! `(o_t, a_{t-1}, o_{t-1}, ..., o_{t-k+1}, a_{t-k})`. With `k = 1` the key is the observation
//! and the action that led to it. The baseline for hidden-state tasks: it remembers exactly
//! `k` steps, no more and no less, where a TTH grows the context it needs. At the start of an
//! episode the window holds what there is (a shorter key, distinct from every full one). The
//! learning loop is the memoryless table's ([`TableQ`]), with the window as its context.

use crate::error::{Result, RlError};
use crate::explore::Exploration;
use crate::qrule::QConfig;
use crate::tabular::{Context, TableQ};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use tth_core::Rng;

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

    /// Observations (and actions) the key holds at most.
    pub fn size(&self) -> usize {
        self.k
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

impl Context for Window {
    fn clear(&mut self) {
        Window::clear(self);
    }
    fn observe(&mut self, observation: &[f64]) {
        Window::observe(self, observation);
    }
    fn act(&mut self, action: usize) {
        Window::act(self, action);
    }
    fn key(&self) -> Vec<u64> {
        Window::key(self)
    }
}

/// The windowed table: [`TableQ`] keyed by a [`Window`].
pub type WindowedQ<X> = TableQ<X, Window>;

impl<X: Exploration> WindowedQ<X> {
    /// An empty table for `actions` actions, keyed by windows of `windowed.window`.
    pub fn new(
        actions: usize,
        windowed: WindowedConfig,
        config: QConfig,
        exploration: X,
        rng: Rng,
    ) -> Result<Self> {
        windowed.validate()?;
        Ok(TableQ::with_context(
            actions,
            windowed.learning_rate,
            Window::new(windowed.window),
            config,
            exploration,
            rng,
        ))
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
