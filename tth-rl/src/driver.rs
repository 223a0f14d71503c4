//! The one trial loop every learner runs: reset, then decision after decision choose, step
//! the environment, record, learn, show the hook, and end the trial on the environment's
//! word, the hook's, the first reward (for a learner that stops there) or the step budget.
//! A learner supplies only what is its own ([`Steps`]): how it chooses, the error of the
//! chosen action, how it learns, and what it does when a trial ends. The record is closed
//! the same way for all ([`recorded_trial`]).
//!
//! The order within a decision is part of every learner's behaviour (a failure keeps the
//! record as far as it got; the hook sees the learner after it has learned), so it is
//! written once, here.

use crate::env::{Environment, Odometry, Outcome};
use crate::error::Result;
use crate::record::{StepRecord, TrialEnd, TrialRecord};
use crate::trial::{Flow, StepView, Trial, TrialError};
use std::borrow::Cow;
use tth_core::Tth;

/// A learner's part of a trial, called by [`drive`] in this order at each decision:
/// [`pose`](Steps::pose) (where the task has odometry), [`choose`](Steps::choose), (the environment steps), [`error`](Steps::error),
/// [`learn`](Steps::learn), (the step is recorded), [`recorded`](Steps::recorded), (the
/// hook), then [`advance`](Steps::advance) or [`end`](Steps::end).
pub(crate) trait Steps {
    /// Whether the trial ends at the first reward (the continual learner's "suspend the
    /// learning process"); Q-learning goes on until the environment ends the episode.
    const ENDS_ON_REWARD: bool = false;

    /// The most decisions of a trial.
    fn max_steps(&self) -> usize;

    /// The first observation, after the reset.
    fn start(&mut self, observation: &[f64]) -> Result<()>;

    /// Where the robot believes it is as decision `step` is about to be made (the task's
    /// odometry, only from a task that has one); most learners do not look.
    fn pose(&mut self, _odometry: Odometry) {}

    /// The action of decision `step` (0 at the first) on `observation`.
    fn choose(&mut self, step: usize, observation: &[f64]) -> usize;

    /// The utilities the decision at hand was made from.
    fn utilities(&self) -> &[f64];

    /// The chosen action's temporal-difference error, once the environment has answered
    /// with `outcome` and the `next` observation.
    fn error(
        &mut self,
        observation: &[f64],
        action: usize,
        outcome: Outcome,
        next: &[f64],
    ) -> Result<f64>;

    /// Learns from the decision (its error is known).
    fn learn(&mut self, observation: &[f64], action: usize, outcome: Outcome) -> Result<()>;

    /// What the learner has grown so far (high-level units, table entries).
    fn units(&self) -> usize;

    /// After the decision is recorded and before the hook sees it.
    fn recorded(&mut self, _outcome: Outcome) -> Result<()> {
        Ok(())
    }

    /// The network a greedy evaluation uses, for the hook.
    fn network(&self) -> Option<&Tth>;

    /// The next decision is made on the observation the last one led to.
    fn advance(&mut self);

    /// The trial ended as `end`; `rewarded` whether its last decision earned reward, `last`
    /// the last observation the environment gave.
    fn end(&mut self, end: TrialEnd, rewarded: bool, last: &[f64]);
}

/// How a decision ends the trial, if it does: the environment's word first, then the first
/// reward (if the learner stops there), then the hook's.
fn ending(outcome: Outcome, ends_on_reward: bool, flow: Flow) -> Option<TrialEnd> {
    if outcome.terminated {
        Some(TrialEnd::Terminated)
    } else if outcome.truncated {
        Some(TrialEnd::Truncated)
    } else if ends_on_reward && outcome.reward > 0.0 {
        Some(TrialEnd::Rewarded)
    } else if flow == Flow::Stop {
        Some(TrialEnd::Stopped)
    } else {
        None
    }
}

/// Runs the decisions of one trial of `steps` in `env`, recording into `record`;
/// `observation` and `next` are the buffers the environment writes into (sized for it).
pub(crate) fn drive<S: Steps>(
    steps: &mut S,
    env: &mut dyn Environment,
    trial: Trial,
    hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
    record: &mut TrialRecord,
    observation: &mut Vec<f64>,
    next: &mut Vec<f64>,
) -> Result<()> {
    env.reset(trial.episode, observation)?;
    steps.start(observation)?;
    for step in 0..steps.max_steps() {
        if let Some(odometry) = env.odometry() {
            steps.pose(odometry);
        }
        let action = steps.choose(step, observation);
        let outcome = env.step(action, next)?;
        record.reward += outcome.reward;
        let error = steps.error(observation, action, outcome, next)?;
        record.largest_error = record.largest_error.max(error.abs());
        steps.learn(observation, action, outcome)?;
        record.step_count += 1;
        record.high_level_units = steps.units();
        if trial.keep_steps {
            record.steps.push(StepRecord {
                observation: observation.clone(),
                outputs: steps.utilities().to_vec(),
                action,
                reward: outcome.reward,
            });
        }
        steps.recorded(outcome)?;
        let flow = hook(&StepView {
            trial: trial.number,
            step: record.step_count,
            observation: observation.as_slice(),
            utilities: steps.utilities(),
            action,
            outcome,
            error,
            network: steps.network(),
        });
        if let Some(end) = ending(outcome, S::ENDS_ON_REWARD, flow) {
            record.end = end;
            steps.end(end, outcome.reward > 0.0, next);
            return Ok(());
        }
        std::mem::swap(observation, next);
        steps.advance();
    }
    record.end = TrialEnd::StepLimit;
    steps.end(TrialEnd::StepLimit, false, observation);
    Ok(())
}

/// Runs one trial's steps (`run`, in `env`) into a fresh record and closes it the same way for
/// every learner: solved when rewarded, the environment's word on how it ended, and a failure
/// keeps the record as far as it got.
pub(crate) fn recorded_trial(
    trial: Trial,
    env: &mut dyn Environment,
    run: impl FnOnce(&mut dyn Environment, &mut TrialRecord) -> Result<()>,
) -> Result<TrialRecord, TrialError> {
    let mut record = TrialRecord::new(trial.number, trial.episode);
    let result = run(env, &mut record);
    record.solved = record.reward > 0.0;
    // Only an episode the environment ended has its word; one the learner's step limit, a
    // hook or an error cut is still running there.
    if matches!(
        record.end,
        TrialEnd::Terminated | TrialEnd::Truncated | TrialEnd::Rewarded
    ) {
        record.ending = env.ending().map(Cow::Borrowed);
    }
    match result {
        Ok(()) => Ok(record),
        Err(error) => Err(TrialError::new(error, record)),
    }
}
