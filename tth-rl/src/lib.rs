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
//! - [`record`]: trial records and the measures over them.
//! - [`rollout`]: the greedy path and the paper's table layout.
//! - [`phases`]: the three phases (imitation, bootstrapping, adaptation) as one runner.
//! - [`report`]: the `tth paper --json` report.
//! - [`error`]: the crate's error type.

pub mod continual;
pub mod env;
pub mod env_suite;
pub mod error;
pub mod explore;
pub mod imitation;
pub mod phases;
pub mod qlearn;
pub mod record;
pub mod report;
pub mod rollout;
pub mod tabular;

pub use continual::{ContinualConfig, ContinualLearner, Dominance, ReplayReport};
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
pub use qlearn::{QConfig, q_learning_trial};
pub use record::{StepRecord, TrialLog, TrialRecord};
pub use rollout::{Rollout, TableRow, greedy_rollout};
