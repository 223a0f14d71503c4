//! One trial of any learner: what starts it ([`Trial`]), what a hook sees after every
//! decision ([`StepView`]) and how it answers ([`Flow`]), what a failed trial leaves
//! ([`TrialError`]), and the [`Learner`] trait every learner implements, so that a runner can
//! drive any of them trial by trial.
//!
//! A step budget over many trials, or an evaluation in the middle of one, is a hook:
//!
//! ```
//! # use tth_rl::prelude::*;
//! # #[derive(Debug)] struct Coin(bool);
//! # impl Environment for Coin {
//! #     fn observation_space(&self) -> Space { Space::Box { dim: 1, low: 0.0, high: 1.0 } }
//! #     fn action_space(&self) -> Space { Space::Discrete { n: 2 } }
//! #     fn reset(&mut self, _: Episode, o: &mut [f64]) -> Result<(), EnvError> { self.0 = true; o[0] = 1.0; Ok(()) }
//! #     fn step(&mut self, a: usize, o: &mut [f64]) -> Result<Outcome, EnvError> {
//! #         if a > 1 { return Err(EnvError::InvalidAction { action: a, actions: 2 }); }
//! #         if !self.0 { return Err(EnvError::EpisodeOver); }
//! #         o[0] = 1.0;
//! #         Ok(Outcome { reward: 0.0, terminated: false, truncated: false })
//! #     }
//! # }
//! let net = Preset::PaperUtilities.config(1, 2).build()?;
//! let mut learner = QLearner::new(net, QConfig::default(), ExplorationConfig::Greedy, stream(1, 1))?;
//! let mut budget = 250; // decisions over all trials
//! let mut trials = 0;
//! while budget > 0 {
//!     trials += 1;
//!     let record = learner.trial_with(&mut Coin(false), Trial::new(trials), &mut |_| {
//!         budget -= 1;
//!         if budget == 0 { Flow::Stop } else { Flow::Continue }
//!     })?;
//!     assert!(record.end == TrialEnd::StepLimit || record.end == TrialEnd::Stopped);
//! }
//! assert_eq!(trials, 3); // 100 + 100 + 50 decisions
//! # Ok::<(), RlError>(())
//! ```

use crate::env::{Environment, Episode, Outcome};
use crate::error::RlError;
use crate::record::{TrialEnd, TrialRecord};
use crate::rollout::Rollout;
use serde::{Deserialize, Serialize};
use tth_core::Tth;

/// How to run one trial: its number (for the record), the episode the environment is reset
/// to, and whether to keep a record of every step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Trial {
    /// The number the record carries.
    pub number: usize,
    /// The environment's seed and start state.
    pub episode: Episode,
    /// Keep a [`StepRecord`](crate::StepRecord) of every decision (off: a summary only).
    pub keep_steps: bool,
}

impl Trial {
    /// Trial `number` in the default episode (seed 0, first start state), summary only.
    pub fn new(number: usize) -> Self {
        Trial {
            number,
            episode: Episode::default(),
            keep_steps: false,
        }
    }

    /// The same trial in `episode`.
    pub fn in_episode(self, episode: Episode) -> Self {
        Trial { episode, ..self }
    }

    /// The same trial with the environment seeded with `seed`.
    pub fn seeded(self, seed: u64) -> Self {
        self.in_episode(Episode {
            seed,
            ..self.episode
        })
    }

    /// The same trial from start state `start`.
    pub fn from_start(self, start: usize) -> Self {
        self.in_episode(self.episode.from_start(start))
    }

    /// The same trial, keeping a record of every step.
    pub fn keeping_steps(self) -> Self {
        Trial {
            keep_steps: true,
            ..self
        }
    }
}

/// What a hook sees after each decision (after the learner has learned from it).
#[derive(Debug, Clone, Copy)]
pub struct StepView<'a> {
    /// The trial's number.
    pub trial: usize,
    /// Decisions taken in this trial so far, this one included (1 at the first).
    pub step: usize,
    /// The observation the decision was made on.
    pub observation: &'a [f64],
    /// The utilities it was made from.
    pub utilities: &'a [f64],
    /// The action taken.
    pub action: usize,
    /// What the environment reported.
    pub outcome: Outcome,
    /// The chosen action's temporal-difference error.
    pub error: f64,
    /// The network a greedy evaluation of the learner uses (the Q-learner's network, the
    /// continual learner's LTM; none for a tabular learner). Evaluating it with
    /// [`greedy_rollout`](crate::greedy_rollout) leaves the learner's trial undisturbed.
    pub network: Option<&'a Tth>,
}

/// A hook's answer: go on, or end the trial here ([`TrialEnd::Stopped`](crate::TrialEnd)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    /// Go on with the trial.
    Continue,
    /// End the trial after this decision.
    Stop,
}

/// A trial that failed: the error, where it happened, and the trial's record up to there
/// (its `end` is [`TrialEnd::Failed`](crate::TrialEnd)).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("trial {trial}, after {step} steps: {error}")]
pub struct TrialError {
    /// The trial's number.
    pub trial: usize,
    /// Decisions completed before the failure (0: at the reset or the first forward step).
    pub step: usize,
    /// What went wrong.
    pub error: RlError,
    /// The record of the trial up to the failure.
    pub record: Box<TrialRecord>,
}

impl From<TrialError> for RlError {
    fn from(failure: TrialError) -> Self {
        RlError::Trial {
            trial: failure.trial,
            step: failure.step,
            error: Box::new(failure.error),
            record: failure.record,
        }
    }
}

impl TrialError {
    /// Wraps `error` with the trial it ended, marking the record failed.
    pub(crate) fn new(error: RlError, mut record: TrialRecord) -> Self {
        record.end = TrialEnd::Failed;
        TrialError {
            trial: record.trial,
            step: record.step_count,
            error,
            record: Box::new(record),
        }
    }
}

/// A learner driven one trial at a time: Q-learning ([`QLearner`](crate::QLearner)), the
/// continual LTM/STM learner ([`ContinualLearner`](crate::ContinualLearner)) and the tabular
/// baseline ([`TabularQ`](crate::tabular::TabularQ)). Each owns its random stream, so a
/// learner's trials are a function of its state and the trials asked for.
pub trait Learner {
    /// One trial in `env`; `hook` sees every decision and may end the trial.
    fn trial_with(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
    ) -> Result<TrialRecord, TrialError>;

    /// One trial in `env`, without a hook.
    fn trial(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
    ) -> Result<TrialRecord, TrialError> {
        self.trial_with(env, trial, &mut |_| Flow::Continue)
    }

    /// The learner's greedy policy (always the best action, no learning, no exploration) in
    /// `env` from `episode`, for at most `max_steps` decisions. The learner is not changed.
    fn greedy(
        &self,
        env: &mut dyn Environment,
        episode: Episode,
        max_steps: usize,
    ) -> Result<Rollout, RlError>;
}
