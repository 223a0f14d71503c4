//! A test suite every [`Environment`] implementation can run on itself:
//!
//! ```
//! # use tth_rl::{Environment, Space, Transition, EnvError};
//! # #[derive(Debug)] struct Coin(Option<u32>);
//! # impl Environment for Coin {
//! #     fn observation_space(&self) -> Space { Space::Box { dim: 1, low: 0.0, high: 1.0 } }
//! #     fn action_space(&self) -> Space { Space::Discrete { names: vec!["a".into(), "b".into()] } }
//! #     fn reset(&mut self, _seed: u64) -> Vec<f64> { self.0 = Some(0); vec![0.0] }
//! #     fn step(&mut self, action: usize) -> Result<Transition, EnvError> {
//! #         if action > 1 { return Err(EnvError::InvalidAction { action, actions: 2 }); }
//! #         let n = self.0.ok_or(EnvError::EpisodeOver)? + 1;
//! #         let done = n == 3 || action == 1;
//! #         self.0 = (!done).then_some(n);
//! #         Ok(Transition { observation: vec![1.0], reward: 0.0, terminated: done, truncated: false })
//! #     }
//! # }
//! tth_rl::env_suite::check_environment(|| Coin(None), &[1, 2]);
//! ```
//!
//! It panics with a message saying which property failed: determinism for a seed, observations
//! inside the observation space, invalid actions refused with [`EnvError::InvalidAction`], and
//! `step` refused with [`EnvError::EpisodeOver`] before `reset` and after an episode ended.

use crate::env::{EnvError, Environment, Space, Transition};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The longest episode the suite plays before giving up on seeing it end.
pub const SUITE_MAX_STEPS: usize = 1000;

fn action_count(env: &dyn Environment) -> usize {
    match env.action_space() {
        Space::Discrete { names } => {
            assert!(!names.is_empty(), "the action space has no actions");
            names.len()
        }
        other => panic!("the action space must be discrete, got {other:?}"),
    }
}

/// Plays one episode with random actions from `actions_seed`; returns the first observation
/// and the transitions, checking spaces and invalid actions on the way.
fn play(env: &mut dyn Environment, seed: u64, actions_seed: u64) -> (Vec<f64>, Vec<Transition>) {
    let n = action_count(env);
    let space = env.observation_space();
    let first = env.reset(seed);
    assert!(
        space.contains(&first),
        "reset({seed}) gave {first:?}, outside {space:?}"
    );
    let mut rng = ChaCha8Rng::seed_from_u64(actions_seed);
    let mut transitions = Vec::new();
    for step in 0..SUITE_MAX_STEPS {
        for bad in [n, n + 7] {
            assert_eq!(
                env.step(bad),
                Err(EnvError::InvalidAction {
                    action: bad,
                    actions: n
                }),
                "step {step} of seed {seed}: action {bad} must be refused"
            );
        }
        let t = env
            .step(rng.random_range(0..n))
            .unwrap_or_else(|e| panic!("step {step} of seed {seed} failed: {e}"));
        assert!(
            space.contains(&t.observation),
            "step {step} of seed {seed}: observation {:?} outside {space:?}",
            t.observation
        );
        assert!(t.reward.is_finite(), "step {step}: reward {}", t.reward);
        let ended = t.terminated || t.truncated;
        transitions.push(t);
        if ended {
            assert_eq!(
                env.step(0),
                Err(EnvError::EpisodeOver),
                "seed {seed}: step after the episode ended must be refused"
            );
            break;
        }
    }
    (first, transitions)
}

/// Runs the suite on environments made by `factory`, one episode per seed in `seeds`.
pub fn check_environment<E: Environment>(factory: impl Fn() -> E, seeds: &[u64]) {
    let mut fresh = factory();
    assert_eq!(
        fresh.step(0),
        Err(EnvError::EpisodeOver),
        "step before the first reset must be refused"
    );
    let mut ended_once = false;
    for &seed in seeds {
        let mut a = factory();
        let mut b = factory();
        let run_a = play(&mut a, seed, seed ^ 0x5eed);
        let run_b = play(&mut b, seed, seed ^ 0x5eed);
        assert_eq!(
            run_a, run_b,
            "seed {seed}: two runs with the same seed differ"
        );
        // The same instance, reset again, must replay the episode too.
        let again = play(&mut a, seed, seed ^ 0x5eed);
        assert_eq!(
            run_a, again,
            "seed {seed}: a reset with the same seed does not replay"
        );
        ended_once |= run_a.1.last().is_some_and(|t| t.terminated || t.truncated);
    }
    assert!(
        seeds.is_empty() || ended_once,
        "no episode ended within {SUITE_MAX_STEPS} random steps"
    );
}
