//! Any [`DeterministicPomdp`] as an [`Environment`]: observations one-hot, one start state per
//! start of the task (the episode's `start`), and an episode cut short (truncated) after a
//! step limit. Nothing is random: the episode's seed changes nothing.

use crate::env::{EnvError, Environment, Episode, Outcome, Space, check_start};
use crate::pomdp::{DeterministicPomdp, one_hot};

/// A deterministic POMDP to act in.
#[derive(Debug, Clone)]
pub struct PomdpEnv<P: DeterministicPomdp> {
    pomdp: P,
    starts: Vec<P::State>,
    max_steps: usize,
    /// The current state and the decisions taken in the episode; `None` between episodes.
    state: Option<(P::State, usize)>,
}

impl<P: DeterministicPomdp> PomdpEnv<P> {
    /// `pomdp` with episodes truncated after `max_steps` decisions.
    pub fn new(pomdp: P, max_steps: usize) -> Self {
        PomdpEnv {
            starts: pomdp.starts(),
            pomdp,
            max_steps,
            state: None,
        }
    }

    /// The task.
    pub fn pomdp(&self) -> &P {
        &self.pomdp
    }
}

impl<P: DeterministicPomdp> Environment for PomdpEnv<P> {
    fn observation_space(&self) -> Space {
        Space::unit_box(self.pomdp.observations())
    }

    fn action_space(&self) -> Space {
        Space::Discrete {
            n: self.pomdp.actions(),
        }
    }

    fn action_names(&self) -> Vec<String> {
        self.pomdp.action_names()
    }

    fn start_states(&self) -> usize {
        self.starts.len()
    }

    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        check_start(episode, self.starts.len())?;
        let state = self.starts[episode.start];
        self.state = Some((state, 0));
        one_hot(self.pomdp.observe(state), observation);
        Ok(())
    }

    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        let actions = self.pomdp.actions();
        if action >= actions {
            return Err(EnvError::InvalidAction { action, actions });
        }
        let (state, steps) = self.state.ok_or(EnvError::EpisodeOver)?;
        let step = self.pomdp.transition(state, action);
        let steps = steps + 1;
        let truncated = !step.terminal && steps >= self.max_steps;
        self.state = (!step.terminal && !truncated).then_some((step.next, steps));
        one_hot(self.pomdp.observe(step.next), observation);
        Ok(Outcome {
            reward: step.reward,
            terminated: step.terminal,
            truncated,
        })
    }
}
