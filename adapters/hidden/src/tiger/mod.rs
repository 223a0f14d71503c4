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

use rand::RngExt;
use tth_rl::env::check_start;
use tth_rl::{EnvError, Environment, Episode, Outcome, Rng, Space, rng};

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

/// The Tiger problem as an [`Environment`]. Two start states: the tiger behind the left door
/// (0) or the right one (1); the episode's seed draws what is heard.
#[derive(Debug, Clone)]
pub struct Tiger {
    max_steps: usize,
    /// The episode: where the tiger is (`true`: left), the decisions so far, the noise.
    episode: Option<(bool, usize, Rng)>,
}

/// The stream of an episode's seed the noisy hearing is drawn from (the episode seed's
/// stream 0; `tth_rl::rollout::TIE_STREAM` is another of the same seed).
const OBSERVATION_STREAM: u64 = 0;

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
pub fn observation(o: usize) -> [f64; 3] {
    let mut v = [0.0; OBSERVATIONS.len()];
    v[o] = 1.0;
    v
}

impl Environment for Tiger {
    fn observation_space(&self) -> Space {
        Space::unit_box(OBSERVATIONS.len())
    }

    fn action_space(&self) -> Space {
        Space::Discrete { n: ACTIONS.len() }
    }

    fn action_names(&self) -> Vec<String> {
        ACTIONS.iter().map(|a| a.to_string()).collect()
    }

    fn start_states(&self) -> usize {
        2
    }

    fn reset(&mut self, episode: Episode, out: &mut [f64]) -> Result<(), EnvError> {
        check_start(episode, 2)?;
        self.episode = Some((
            episode.start == 0,
            0,
            rng::stream(episode.seed, OBSERVATION_STREAM),
        ));
        out.copy_from_slice(&observation(START));
        Ok(())
    }

    fn step(&mut self, action: usize, out: &mut [f64]) -> Result<Outcome, EnvError> {
        if action >= ACTIONS.len() {
            return Err(EnvError::InvalidAction {
                action,
                actions: ACTIONS.len(),
            });
        }
        let (left, steps, mut noise) = self.episode.take().ok_or(EnvError::EpisodeOver)?;
        if action != LISTEN {
            let tiger = (action == OPEN_LEFT) == left;
            out.copy_from_slice(&observation(START));
            return Ok(Outcome::new(
                if tiger { TIGER_REWARD } else { TREASURE_REWARD },
                true,
            ));
        }
        let heard_left = left == noise.random_bool(LISTEN_ACCURACY);
        let steps = steps + 1;
        let truncated = steps >= self.max_steps;
        if !truncated {
            self.episode = Some((left, steps, noise));
        }
        out.copy_from_slice(&observation(if heard_left {
            HEAR_LEFT
        } else {
            HEAR_RIGHT
        }));
        Ok(Outcome {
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
        let mut o = [0.0; 3];
        let mut right = 0;
        let n = 20_000;
        for seed in 0..n {
            env.reset(
                Episode {
                    seed,
                    start: (seed % 2) as usize,
                },
                &mut o,
            )
            .unwrap();
            let heard = env.step(LISTEN, &mut o).unwrap();
            assert_eq!(heard.reward, LISTEN_REWARD);
            // Opening the door it was heard behind: right hearing means the tiger.
            let door = if o[HEAR_LEFT] == 1.0 {
                OPEN_LEFT
            } else {
                OPEN_RIGHT
            };
            let opened = env.step(door, &mut o).unwrap();
            assert!(opened.terminated);
            right += usize::from(opened.reward == TIGER_REWARD);
        }
        let rate = right as f64 / n as f64;
        assert!((rate - LISTEN_ACCURACY).abs() < 0.01, "{rate}");
    }
}
