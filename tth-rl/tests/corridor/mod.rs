//! The corridor the learners' tests run in: distinct one-hot observations, one right action
//! per point.

use tth_core::{Preset, TthConfig};
use tth_rl::prelude::*;

/// `len` decision points, one-hot observations; `right[k]` goes on, anything else ends the
/// trial without reward; the right action at the last point earns 1.
#[derive(Debug, Clone)]
pub struct Corridor {
    right: Vec<usize>,
    at: Option<usize>,
}

impl Environment for Corridor {
    fn observation_space(&self) -> Space {
        Space::unit_box(self.right.len())
    }
    fn action_space(&self) -> Space {
        Space::Discrete { n: 3 }
    }
    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        tth_rl::env::check_start(episode, 1)?;
        self.at = Some(0);
        self.observe(0, observation);
        Ok(())
    }
    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        if action >= 3 {
            return Err(EnvError::InvalidAction { action, actions: 3 });
        }
        let k = self.at.ok_or(EnvError::EpisodeOver)?;
        let last = k + 1 == self.right.len();
        if action == self.right[k] && !last {
            self.at = Some(k + 1);
            self.observe(k + 1, observation);
            return Ok(Outcome {
                reward: 0.0,
                terminated: false,
                truncated: false,
            });
        }
        self.at = None;
        observation.fill(0.0);
        Ok(Outcome {
            reward: if action == self.right[k] { 1.0 } else { 0.0 },
            terminated: true,
            truncated: false,
        })
    }
}

impl Corridor {
    /// The corridor whose right actions are `right`.
    pub fn new(right: &[usize]) -> Self {
        Corridor {
            right: right.to_vec(),
            at: None,
        }
    }
    fn observe(&self, k: usize, observation: &mut [f64]) {
        observation.fill(0.0);
        observation[k] = 1.0;
    }
}

/// The paper's utility network for a corridor of `states` points.
pub fn utilities_config(states: usize) -> TthConfig {
    Preset::PaperUtilities.config(states, 3)
}
