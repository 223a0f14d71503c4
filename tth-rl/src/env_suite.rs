//! A test suite every [`Environment`] implementation can run on itself:
//!
//! ```
//! # use tth_rl::prelude::*;
//! # #[derive(Debug)] struct Coin(Option<u32>);
//! # impl Environment for Coin {
//! #     fn observation_space(&self) -> Space { Space::Box { dim: 1, low: 0.0, high: 1.0 } }
//! #     fn action_space(&self) -> Space { Space::Discrete { n: 2 } }
//! #     fn reset(&mut self, e: Episode, o: &mut [f64]) -> Result<(), EnvError> {
//! #         tth_rl::env::check_start(e, 1)?; self.0 = Some(0); o[0] = 0.0; Ok(())
//! #     }
//! #     fn step(&mut self, action: usize, o: &mut [f64]) -> Result<Outcome, EnvError> {
//! #         if action > 1 { return Err(EnvError::InvalidAction { action, actions: 2 }); }
//! #         let n = self.0.ok_or(EnvError::EpisodeOver)? + 1;
//! #         let done = n == 3 || action == 1;
//! #         self.0 = (!done).then_some(n);
//! #         o[0] = 1.0;
//! #         Ok(Outcome { reward: 0.0, terminated: done, truncated: false })
//! #     }
//! # }
//! tth_rl::env_suite::check_environment(|| Coin(None), &[1, 2]);
//! ```
//!
//! It panics with a message saying which property failed: determinism for an episode (seed
//! and start state, every start state tried), observations inside the observation space,
//! invalid actions refused with [`EnvError::InvalidAction`], a start state beyond
//! `start_states()` refused with [`EnvError::InvalidStart`], and `step` refused with
//! [`EnvError::EpisodeOver`] before `reset` and after an episode ended.

use crate::env::{EnvError, Environment, Episode, Outcome, Space};
use rand::RngExt;

/// The longest episode the suite plays before giving up on seeing it end.
pub const SUITE_MAX_STEPS: usize = 1000;

fn action_count(env: &dyn Environment) -> usize {
    match env.action_space() {
        Space::Discrete { n } => {
            assert!(n > 0, "the action space has no actions");
            assert_eq!(env.action_names().len(), n, "one name per action");
            n
        }
        other => panic!("the action space must be discrete, got {other:?}"),
    }
}

/// What one episode showed: the first observation, then each step's observation and outcome.
type Run = (Vec<f64>, Vec<(Vec<f64>, Outcome)>);

/// The stream of an episode's seed the suite draws its actions from: an id no environment
/// of the workspace uses for its own draws, so the actions are not the environment's noise.
const SUITE_ACTIONS_STREAM: u64 = 0x5eed;

/// Plays one episode with random actions from [`SUITE_ACTIONS_STREAM`] of its seed, checking
/// spaces and invalid actions on the way.
fn play(env: &mut dyn Environment, episode: Episode) -> Run {
    let n = action_count(env);
    let space = env.observation_space();
    let mut observation = vec![f64::NAN; space.size()];
    env.reset(episode, &mut observation)
        .unwrap_or_else(|e| panic!("reset({episode:?}) failed: {e}"));
    assert!(
        space.contains(&observation),
        "reset({episode:?}) gave {observation:?}, outside {space:?}"
    );
    let first = observation.clone();
    let mut rng = tth_core::rng::stream(episode.seed, SUITE_ACTIONS_STREAM);
    let mut steps = Vec::new();
    for step in 0..SUITE_MAX_STEPS {
        for bad in [n, n + 7] {
            assert_eq!(
                env.step(bad, &mut observation),
                Err(EnvError::InvalidAction {
                    action: bad,
                    actions: n
                }),
                "step {step} of {episode:?}: action {bad} must be refused"
            );
        }
        observation.fill(f64::NAN);
        let outcome = env
            .step(rng.random_range(0..n), &mut observation)
            .unwrap_or_else(|e| panic!("step {step} of {episode:?} failed: {e}"));
        assert!(
            space.contains(&observation),
            "step {step} of {episode:?}: observation {observation:?} outside {space:?}"
        );
        assert!(
            outcome.reward.is_finite(),
            "step {step}: reward {}",
            outcome.reward
        );
        steps.push((observation.clone(), outcome));
        if outcome.ended() {
            assert_eq!(
                env.step(0, &mut observation),
                Err(EnvError::EpisodeOver),
                "{episode:?}: step after the episode ended must be refused"
            );
            break;
        }
    }
    (first, steps)
}

/// Runs the suite on environments made by `factory`: one episode per seed in `seeds` from
/// every start state.
pub fn check_environment<E: Environment>(factory: impl Fn() -> E, seeds: &[u64]) {
    let mut fresh = factory();
    let mut observation = vec![0.0; fresh.observation_space().size()];
    assert_eq!(
        fresh.step(0, &mut observation),
        Err(EnvError::EpisodeOver),
        "step before the first reset must be refused"
    );
    let starts = fresh.start_states();
    assert!(starts >= 1, "an environment has at least one start state");
    assert_eq!(
        fresh.reset(Episode::seeded(1).from_start(starts), &mut observation),
        Err(EnvError::InvalidStart {
            start: starts,
            starts
        }),
        "start state {starts} of {starts} must be refused"
    );
    let mut ended_once = false;
    for &seed in seeds {
        for start in 0..starts {
            let episode = Episode { seed, start };
            let mut a = factory();
            let mut b = factory();
            let run_a = play(&mut a, episode);
            let run_b = play(&mut b, episode);
            assert_eq!(
                run_a, run_b,
                "{episode:?}: two runs with the same episode differ"
            );
            // The same instance, reset again, must replay the episode too.
            let again = play(&mut a, episode);
            assert_eq!(
                run_a, again,
                "{episode:?}: a reset with the same episode does not replay"
            );
            ended_once |= run_a.1.last().is_some_and(|(_, o)| o.ended());
        }
    }
    assert!(
        seeds.is_empty() || ended_once,
        "no episode ended within {SUITE_MAX_STEPS} random steps"
    );
}
