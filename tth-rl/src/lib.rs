//! Reinforcement, imitation and continual learning on temporal transition hierarchies.
//!
//! The layers of the paper's sections 4 to 6, generic over any [`Environment`]:
//!
//! - [`env`](mod@env): the environment interface (Gymnasium's shape, no allocation per step);
//!   [`env_suite`]: the tests every implementation runs.
//! - [`trial`]: one trial of any learner ([`Trial`], the per-step hook, [`TrialError`]) and the
//!   [`Learner`] trait.
//! - [`qrule`]: what every Q-learner shares ([`QConfig`], the target, the fit check);
//!   [`limits`]: the ranges every setting is checked against.
//! - [`qlearn`]: Lin's connectionist Q-learning on a TTH ([`QLearner`]), online with the
//!   delayed learn; the learning-rate guidance is there.
//! - [`continual`]: the LTM/STM learner of the paper's Fig. 4 ([`ContinualLearner`]).
//! - [`replay`]: Lin's experience replay and teaching: stored trials replayed into a network,
//!   in time order or backwards, from a bounded buffer.
//! - [`search`]: the continual learner's systematic search (which actions failed or went on
//!   after each trial history).
//! - [`tabular`]: a memoryless tabular Q-learner, the baseline without context.
//! - [`windowed`]: tabular Q-learning on the last k observations and actions, the baseline
//!   with a fixed memory.
//! - [`policy`]: a greedy policy as a function of the observation history.
//! - [`pomdp`]: deterministic POMDPs, the exact optimum over histories, evaluation of a greedy
//!   policy from every start state; [`pomdp_env`]: any of them as an environment.
//! - [`explore`]: exploration strategies (utility-proportional, epsilon-greedy, Boltzmann,
//!   greedy; ties broken at random from the seeded stream).
//! - [`fewest`]: the fewest units a network needs for a task (its exact utilities fitted by
//!   supervised training with growth; an upper bound on the true minimum).
//! - [`imitation`]: demonstrations to supervised sequences, and training on them (within a
//!   budget that grows with the events, restarting at a smaller rate when it diverges).
//! - [`record`]: trial records (summaries, per-step records on request) and measures.
//! - [`rollout`]: the greedy path (the network untouched) and the paper's table layout.
//! - [`phases`]: the three phases (imitation, bootstrapping, adaptation) as one runner.
//! - [`midlife`]: a new action in mid-life, and the check that every learned greedy path
//!   is unchanged by it; [`sensation`]: a new sensation (input columns) the same way.
//! - [`progress`]: the same phases one at a time, resumable after any of them.
//! - [`report`]: the `tth paper --json` report.
//! - [`error`]: the crate's error type.
//!
//! Every random choice comes from a seeded [`Rng`] ([`rng::stream`] makes one); each learner
//! owns its stream, so the same seed gives the same run.
//!
//! Q-learning on a two-step task (action 0 twice earns 1; anything else ends the trial), then
//! the greedy path:
//!
//! ```
//! use tth_rl::prelude::*;
//!
//! #[derive(Debug)]
//! struct TwoSteps(Option<usize>);
//! impl Environment for TwoSteps {
//!     fn observation_space(&self) -> Space { Space::Box { dim: 2, low: 0.0, high: 1.0 } }
//!     fn action_space(&self) -> Space { Space::Discrete { n: 2 } }
//!     fn reset(&mut self, episode: Episode, obs: &mut [f64]) -> Result<(), EnvError> {
//!         tth_rl::env::check_start(episode, 1)?;
//!         self.0 = Some(0);
//!         obs.copy_from_slice(&[1.0, 0.0]);
//!         Ok(())
//!     }
//!     fn step(&mut self, action: usize, obs: &mut [f64]) -> Result<Outcome, EnvError> {
//!         if action > 1 { return Err(EnvError::InvalidAction { action, actions: 2 }); }
//!         let k = self.0.take().ok_or(EnvError::EpisodeOver)?;
//!         let on = action == 0 && k == 0;
//!         if on { self.0 = Some(1); }
//!         obs.copy_from_slice(&[0.0, 1.0]);
//!         let reward = if action == 0 && k == 1 { 1.0 } else { 0.0 };
//!         Ok(Outcome { reward, terminated: !on, truncated: false })
//!     }
//! }
//!
//! let mut env = TwoSteps(None);
//! let net = Preset::PaperUtilities.config(2, 2).build()?;
//! let exploration = ExplorationConfig::EpsilonGreedy { epsilon: 0.1 };
//! let mut learner = QLearner::new(net, QConfig::default(), exploration, stream(1, 1))?;
//! for trial in 1..=50 {
//!     learner.trial(&mut env, Trial::new(trial))?;
//! }
//! let path = learner.greedy(&mut env, Episode::default(), 10)?;
//! assert!(path.solved()); // the reward earned, no tie for the best utility broken on the way
//! let u = path.chosen_utilities(); // gamma^(T-t): 0.91, then 1
//! assert!((u[0] - 0.91).abs() < 1e-2 && (u[1] - 1.0).abs() < 1e-2);
//! # Ok::<(), RlError>(())
//! ```

#![warn(missing_docs)]

pub mod bound;
pub mod continual;
mod driver;
pub mod env;
pub mod env_suite;
pub mod error;
pub mod explore;
pub mod fewest;
pub mod imitation;
pub mod limits;
pub mod loops;
pub mod midlife;
pub mod phases;
pub mod policy;
pub mod pomdp;
pub mod pomdp_env;
pub mod preset;
pub mod progress;
pub mod qlearn;
pub mod qrule;
pub mod record;
pub mod replay;
pub mod report;
pub mod rollout;
pub mod search;
pub mod sensation;
pub mod tabular;
pub mod trial;
pub mod windowed;

pub use tth_core::Rng;
/// Seeded random streams (re-exported from the engine).
pub use tth_core::rng;

pub use continual::{
    ContinualConfig, ContinualLearner, Dominance, NetworkChoice, ReplayEnd, ReplayReport,
    SearchConfig,
};
pub use env::{EnvError, Environment, Episode, Outcome, Space};
pub use error::{Result, RlError};
pub use explore::{
    Boltzmann, EpsilonGreedy, Exploration, ExplorationConfig, Greedy, UtilityProportional,
};
pub use imitation::{
    DemoStep, Demonstration, ImitationConfig, demonstrations_to_dataset, imitate,
    imitate_with_control,
};
pub use phases::{
    AdaptationOutcome, BootstrapConfig, BootstrapOutcome, ImitationOutcome, PhasesConfig,
    PhasesOutcome, run_phases,
};
pub use policy::{GreedyPolicy, TthPolicy};
pub use pomdp::{DeterministicPomdp, PomdpStep};
pub use pomdp_env::PomdpEnv;
pub use preset::Preset;
pub use progress::{Phase, PhasedRun};
pub use qlearn::QLearner;
pub use qrule::QConfig;
pub use record::{StepRecord, TrialEnd, TrialLog, TrialRecord, median_trials};
pub use replay::{ReplayConfig, ReplayOrder, StoredTrial};
pub use rollout::{Rollout, TableRow, greedy_rollout};
pub use tabular::TabularQ;
pub use trial::{Flow, Learner, StepView, Trial, TrialError};
pub use windowed::{WindowedConfig, WindowedQ};

/// The types most programs need: `use tth_rl::prelude::*;` (it includes the engine's prelude).
pub mod prelude {
    pub use crate::{
        ContinualConfig, ContinualLearner, EnvError, Environment, Episode, Exploration,
        ExplorationConfig, Flow, Learner, Outcome, QConfig, QLearner, RlError, Rollout, Space,
        StepView, TabularQ, Trial, TrialEnd, TrialError, TrialLog, TrialRecord, greedy_rollout,
    };
    pub use tth_core::prelude::*;
}

/// The README's code examples, compiled and run as doctests so that they stay true (here, where
/// both crates are in reach).
#[doc = include_str!("../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;

/// The Rust examples of the book's library chapter, run the same way (`tests/book.rs` checks
/// that no other page of the book holds a Rust block).
#[doc = include_str!("../../docs/library.md")]
#[cfg(doctest)]
pub struct BookLibraryDoctests;
