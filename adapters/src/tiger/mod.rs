//! The Tiger problem (Kaelbling, Littman and Cassandra 1998): a tiger is behind one of two
//! doors, a treasure behind the other, each way with probability 1/2. The agent may listen
//! (reward -1; it hears the tiger on the correct side with probability 0.85) or open a door:
//! +10 behind the treasure's, -100 behind the tiger's. Opening a door ends the episode and the
//! problem resets: the next episode places the tiger afresh.
//!
//! Observations, one-hot: `start` (nothing heard yet, the first decision of an episode),
//! `hear-left`, `hear-right`. In the original continuing problem the observation after an
//! opening carries no information; here the episode ends there instead, and the next starts
//! with `start`. An episode is cut short after a step limit (a policy that only listens).
//!
//! [`optimal`] gives the optimal policy exactly, as a function of the beliefs, and checks a
//! learner's greedy policy against it over every observation history up to a depth.

pub mod optimal;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tth_rl::{EnvError, Environment, Space, Transition};

/// The actions, in the order of the network's outputs.
pub const ACTIONS: [&str; 3] = ["listen", "open-left", "open-right"];
pub const LISTEN: usize = 0;
pub const OPEN_LEFT: usize = 1;
pub const OPEN_RIGHT: usize = 2;

/// The observations, in the order of the network's inputs.
pub const OBSERVATIONS: [&str; 3] = ["start", "hear-left", "hear-right"];
pub const START: usize = 0;
pub const HEAR_LEFT: usize = 1;
pub const HEAR_RIGHT: usize = 2;

/// The probability of hearing the tiger behind its own door.
pub const LISTEN_ACCURACY: f64 = 0.85;
/// The rewards: listening, opening the tiger's door, opening the treasure's.
pub const LISTEN_REWARD: f64 = -1.0;
pub const TIGER_REWARD: f64 = -100.0;
pub const TREASURE_REWARD: f64 = 10.0;

/// The Tiger problem as an [`Environment`].
#[derive(Debug, Clone)]
pub struct Tiger {
    max_steps: usize,
    /// The episode: where the tiger is (`true`: left), the decisions so far, the noise.
    episode: Option<(bool, usize, ChaCha8Rng)>,
}

impl Tiger {
    /// The problem with episodes cut short after `max_steps` decisions.
    pub fn new(max_steps: usize) -> Self {
        Tiger {
            max_steps,
            episode: None,
        }
    }
}

/// The one-hot vector of observation `o`.
pub fn observation(o: usize) -> Vec<f64> {
    let mut v = vec![0.0; OBSERVATIONS.len()];
    v[o] = 1.0;
    v
}

impl Environment for Tiger {
    fn observation_space(&self) -> Space {
        Space::Box {
            dim: OBSERVATIONS.len(),
            low: 0.0,
            high: 1.0,
        }
    }

    fn action_space(&self) -> Space {
        Space::Discrete {
            names: ACTIONS.iter().map(|a| a.to_string()).collect(),
        }
    }

    fn reset(&mut self, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let left = rng.random_bool(0.5);
        self.episode = Some((left, 0, rng));
        observation(START)
    }

    fn step(&mut self, action: usize) -> Result<Transition, EnvError> {
        if action >= ACTIONS.len() {
            return Err(EnvError::InvalidAction {
                action,
                actions: ACTIONS.len(),
            });
        }
        let (left, steps, mut rng) = self.episode.take().ok_or(EnvError::EpisodeOver)?;
        if action != LISTEN {
            let tiger = (action == OPEN_LEFT) == left;
            return Ok(Transition {
                observation: observation(START),
                reward: if tiger { TIGER_REWARD } else { TREASURE_REWARD },
                terminated: true,
                truncated: false,
            });
        }
        let heard_left = left == rng.random_bool(LISTEN_ACCURACY);
        let steps = steps + 1;
        let truncated = steps >= self.max_steps;
        if !truncated {
            self.episode = Some((left, steps, rng));
        }
        Ok(Transition {
            observation: observation(if heard_left { HEAR_LEFT } else { HEAR_RIGHT }),
            reward: LISTEN_REWARD,
            terminated: false,
            truncated,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn listening_is_right_85_percent_of_the_time_and_opening_ends() {
        let mut env = Tiger::new(1_000_000);
        let mut right = 0;
        let n = 20_000;
        for seed in 0..n {
            env.reset(seed);
            let heard = env.step(LISTEN).unwrap();
            assert_eq!(heard.reward, LISTEN_REWARD);
            // Opening the door it was heard behind: right hearing means the tiger.
            let opened = env
                .step(if heard.observation[HEAR_LEFT] == 1.0 {
                    OPEN_LEFT
                } else {
                    OPEN_RIGHT
                })
                .unwrap();
            assert!(opened.terminated);
            right += usize::from(opened.reward == TIGER_REWARD);
        }
        let rate = right as f64 / n as f64;
        assert!((rate - LISTEN_ACCURACY).abs() < 0.01, "{rate}");
    }
}
