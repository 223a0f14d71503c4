//! A Q-learning trial allocates nothing once its buffers are sized: the environment writes
//! into the learner's buffers, exploration draws without scratch vectors, and a summary-only
//! record keeps nothing per step. Counted over whole trials (reset, steps, learning), with a
//! network of fixed structure (growing a unit allocates, by design).

#[path = "../../tth-core/tests/counting/mod.rs"]
mod counting;

use counting::allocations_during;
use tth_core::{InputId, Link, NodeId};
use tth_rl::prelude::*;

/// A ring of `n` one-hot states: action 0 moves on, the others stay; reaching the last state
/// earns 1 and ends the episode. Allocates nothing.
#[derive(Debug)]
struct Ring {
    n: usize,
    at: Option<usize>,
}

impl Environment for Ring {
    fn observation_space(&self) -> Space {
        Space::Box {
            dim: self.n,
            low: 0.0,
            high: 1.0,
        }
    }
    fn action_space(&self) -> Space {
        Space::Discrete { n: 3 }
    }
    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        tth_rl::env::check_start(episode, 1)?;
        self.at = Some(0);
        observation.fill(0.0);
        observation[0] = 1.0;
        Ok(())
    }
    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        if action >= 3 {
            return Err(EnvError::InvalidAction { action, actions: 3 });
        }
        let k = self.at.ok_or(EnvError::EpisodeOver)? + usize::from(action == 0);
        let done = k + 1 == self.n;
        self.at = (!done).then_some(k);
        observation.fill(0.0);
        observation[k] = 1.0;
        Ok(Outcome {
            reward: if done { 1.0 } else { 0.0 },
            terminated: done,
            truncated: false,
        })
    }
}

#[test]
fn q_learning_trials_allocate_nothing() {
    for exploration in [
        ExplorationConfig::UtilityProportional {
            min_probability: 0.05,
        },
        ExplorationConfig::EpsilonGreedy { epsilon: 0.2 },
        ExplorationConfig::Boltzmann { temperature: 0.3 },
    ] {
        let mut env = Ring { n: 6, at: None };
        let config = Preset::PaperUtilities
            .config(6, 3)
            .with_growth(GrowthConfig {
                rule: GrowthRule::Never,
                ..GrowthConfig::default()
            });
        let mut net = config.build().unwrap();
        for (to, from) in [(0, 1), (1, 2), (2, 0)] {
            net.add_unit(Link {
                to: NodeId(to),
                from: InputId(from),
            })
            .unwrap();
        }
        let q = QConfig {
            max_steps: 30,
            ..QConfig::default()
        };
        let mut learner = QLearner::new(net, q, exploration, stream(1, 1)).unwrap();
        // The first trial sizes the buffers.
        learner.trial(&mut env, Trial::new(1)).unwrap();
        let mut steps = 0;
        let count = allocations_during(|| {
            for t in 2..=40 {
                let record = learner
                    .trial(&mut env, Trial::new(t).seeded(t as u64))
                    .unwrap();
                steps += record.step_count;
            }
        });
        assert!(steps > 200, "{exploration:?}: only {steps} steps");
        assert_eq!(
            count, 0,
            "{exploration:?}: {count} allocations in {steps} steps"
        );
    }
}
