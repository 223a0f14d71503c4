//! Any [`DeterministicPomdp`] as an [`Environment`]: observations one-hot, an episode cut
//! short (truncated) after a step limit, and the start state drawn uniformly from the reset's
//! seed or chosen ([`PomdpEnv::reset_to`]) for evaluations from every start.

use crate::env::{EnvError, Environment, Space, Transition};
use crate::pomdp::{DeterministicPomdp, one_hot};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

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

    /// How many start states there are.
    pub fn start_states(&self) -> usize {
        self.starts.len()
    }

    /// Starts an episode in start state `start` (in the order of `starts()`).
    pub fn reset_to(&mut self, start: usize) -> Result<Vec<f64>, EnvError> {
        let state = *self.starts.get(start).ok_or_else(|| {
            EnvError::Failure(format!(
                "start state {start} does not exist ({} start states)",
                self.starts.len()
            ))
        })?;
        self.state = Some((state, 0));
        Ok(self.observation_of(state))
    }

    fn observation_of(&self, state: P::State) -> Vec<f64> {
        let mut o = vec![0.0; self.pomdp.observations()];
        one_hot(self.pomdp.observe(state), &mut o);
        o
    }
}

impl<P: DeterministicPomdp> Environment for PomdpEnv<P> {
    fn observation_space(&self) -> Space {
        Space::Box {
            dim: self.pomdp.observations(),
            low: 0.0,
            high: 1.0,
        }
    }

    fn action_space(&self) -> Space {
        Space::Discrete {
            names: self.pomdp.action_names(),
        }
    }

    fn reset(&mut self, seed: u64) -> Vec<f64> {
        let start = ChaCha8Rng::seed_from_u64(seed).random_range(0..self.starts.len());
        self.reset_to(start)
            .expect("a start drawn among the start states")
    }

    fn step(&mut self, action: usize) -> Result<Transition, EnvError> {
        let actions = self.pomdp.actions();
        if action >= actions {
            return Err(EnvError::InvalidAction { action, actions });
        }
        let (state, steps) = self.state.ok_or(EnvError::EpisodeOver)?;
        let step = self.pomdp.transition(state, action);
        let steps = steps + 1;
        let truncated = !step.terminal && steps >= self.max_steps;
        self.state = (!step.terminal && !truncated).then_some((step.next, steps));
        Ok(Transition {
            observation: self.observation_of(step.next),
            reward: step.reward,
            terminated: step.terminal,
            truncated,
        })
    }
}
