//! Reinforcement, imitation and continual learning on temporal transition hierarchies.
//!
//! The layers of the paper's sections 4 to 6, generic over any [`Environment`]:
//!
//! - [`env`]: the environment interface; [`env_suite`]: the tests every implementation runs.
//! - [`explore`]: exploration strategies (utility-proportional, epsilon-greedy, Boltzmann,
//!   greedy).
//! - [`qlearn`]: Lin's connectionist Q-learning on a TTH, online with the delayed learn.
//! - [`imitation`]: demonstrations to supervised sequences, and training on them.
//! - [`continual`]: the LTM/STM learner of the paper's Fig. 4.
//! - [`tabular`]: a memoryless tabular Q-learner, the baseline without context.
//! - [`windowed`]: tabular Q-learning on the last k observations and actions, the baseline
//!   with a fixed memory.
//! - [`policy`]: a greedy policy as a function of the observation history.
//! - [`pomdp`]: deterministic POMDPs, the exact optimum over histories, evaluation of a greedy
//!   policy from every start state; [`pomdp_env`]: any of them as an environment.
//! - [`record`]: trial records and the measures over them.
//! - [`rollout`]: the greedy path and the paper's table layout.
//! - [`phases`]: the three phases (imitation, bootstrapping, adaptation) as one runner.
//! - [`progress`]: the same phases one at a time, resumable after any of them.
//! - [`report`]: the `tth paper --json` report.
//! - [`error`]: the crate's error type.
//!
//! Q-learning on a two-step task (action 0 twice earns 1; anything else ends the trial):
//!
//! ```
//! use tth_rl::{Environment, EnvError, Space, Transition, Greedy, QConfig, q_learning_trial};
//! use tth_rl::{greedy_rollout, phases::stream};
//!
//! #[derive(Debug)]
//! struct TwoSteps(Option<usize>);
//! impl Environment for TwoSteps {
//!     fn observation_space(&self) -> Space { Space::Box { dim: 2, low: 0.0, high: 1.0 } }
//!     fn action_space(&self) -> Space { Space::Discrete { names: vec!["go".into(), "no".into()] } }
//!     fn reset(&mut self, _seed: u64) -> Vec<f64> { self.0 = Some(0); vec![1.0, 0.0] }
//!     fn step(&mut self, action: usize) -> Result<Transition, EnvError> {
//!         if action > 1 { return Err(EnvError::InvalidAction { action, actions: 2 }); }
//!         let k = self.0.take().ok_or(EnvError::EpisodeOver)?;
//!         let on = action == 0 && k == 0;
//!         if on { self.0 = Some(1); }
//!         let reward = if action == 0 && k == 1 { 1.0 } else { 0.0 };
//!         Ok(Transition { observation: vec![0.0, 1.0], reward, terminated: !on, truncated: false })
//!     }
//! }
//!
//! let mut env = TwoSteps(None);
//! let mut net = tth_core::Preset::PaperUtilities.config(2, 2).build()?;
//! let mut rng = stream(1, 1);
//! for trial in 1..=50 {
//!     q_learning_trial(&mut net, &mut env, &Greedy, &mut rng, 0, &QConfig::default(), trial)?;
//! }
//! let path = greedy_rollout(&net, &mut env, 0, 10)?;
//! assert!(path.solved);
//! let u = path.chosen_utilities(); // gamma^(T-t): 0.91, then 1
//! assert!((u[0] - 0.91).abs() < 1e-3 && (u[1] - 1.0).abs() < 1e-3);
//! # Ok::<(), tth_rl::RlError>(())
//! ```

pub mod continual;
pub mod env;
pub mod env_suite;
pub mod error;
pub mod explore;
pub mod imitation;
pub mod phases;
pub mod policy;
pub mod pomdp;
pub mod pomdp_env;
pub mod progress;
pub mod qlearn;
pub mod record;
pub mod report;
pub mod rollout;
pub mod tabular;
pub mod windowed;

pub use continual::{ContinualConfig, ContinualLearner, Dominance, NetworkChoice, ReplayReport};
pub use env::{EnvError, Environment, Space, Transition};
pub use error::{Result, RlError};
pub use explore::{
    Boltzmann, EpsilonGreedy, Exploration, ExplorationConfig, Greedy, UtilityProportional,
};
pub use imitation::{DemoStep, Demonstration, demonstrations_to_dataset, imitate};
pub use phases::{
    AdaptationOutcome, BootstrapConfig, BootstrapOutcome, ImitationOutcome, PhasesConfig,
    PhasesOutcome, run_phases,
};
pub use policy::{GreedyPolicy, TthPolicy};
pub use pomdp::{DeterministicPomdp, PomdpStep};
pub use pomdp_env::PomdpEnv;
pub use progress::{Phase, PhasedRun};
pub use qlearn::{QConfig, q_learning_trial};
pub use record::{StepRecord, TrialLog, TrialRecord};
pub use rollout::{Rollout, TableRow, greedy_rollout};
pub use windowed::{WindowedConfig, WindowedQ};
