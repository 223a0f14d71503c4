//! The task of the tie tests (`tth-rl/tests/greedy_ties.rs`, `sweep/tests/greedy_ties.rs`):
//! one decision on one observation, so that a network's utilities there decide the path.

use tth_rl::{EnvError, Environment, Episode, Outcome, Space};

/// One decision on one observation; `rewarded` earns 1 and every action ends the episode.
pub struct OneDecision {
    /// The action that earns the reward.
    pub rewarded: usize,
}

impl Environment for OneDecision {
    fn observation_space(&self) -> Space {
        Space::unit_box(4)
    }

    fn action_space(&self) -> Space {
        Space::Discrete { n: 4 }
    }

    fn reset(&mut self, _: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        observation.copy_from_slice(&[1.0, 0.0, 0.0, 0.0]);
        Ok(())
    }

    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        observation.copy_from_slice(&[1.0, 0.0, 0.0, 0.0]);
        Ok(Outcome::new(
            f64::from(u8::from(action == self.rewarded)),
            true,
        ))
    }
}
