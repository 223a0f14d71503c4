//! Lin's connectionist Q-learning on a TTH: one output per action, read as its utility in the
//! context the high-level units hold. After acting at `t` and seeing `r` and the next
//! observation, the action taken is pulled towards `r + gamma * max_b O_b(t+1)` (or `r` when the
//! episode terminates); the other actions get no error. The target is known only after the
//! next forward step, so the engine's delayed learn applies it to step `t` (`lag = 1`).
//!
//! A [`QLearner`] owns its network, its exploration and its random stream, and runs one trial
//! at a time ([`Learner::trial`]); a trial allocates nothing per step (unless it keeps its
//! steps), and a hook ([`Learner::trial_with`]) sees every decision.
//!
//! The learning rate: the engine's step changes a chosen utility by about
//! `eta * active inputs * error`, and a high-level unit adds its own share, so with one-hot
//! observations the paper's `eta = 0.5` ([`Preset::PaperUtilities`](tth_core::Preset)) moves
//! a utility halfway to its target per visit. That suits short deterministic tasks (the
//! paper's seven decisions). With multi-hot observations, rewards much larger than 1, or
//! stochastic transitions, lower it (0.05 to 0.2): the utilities of a state are then averages
//! over many visits, and too large a rate oscillates or diverges (an
//! [`RlError::Diverged`](crate::error::RlError::Diverged) naming the network and output once a utility is far beyond any
//! return the rewards allow; see [`crate::bound`]).

use crate::bound::UtilityBound;
use crate::driver::{Steps, drive, recorded_trial};
use crate::env::{Environment, Episode, Outcome};
use crate::error::Result;
use crate::explore::Exploration;
use crate::imitation::Demonstration;
use crate::record::{TrialEnd, TrialRecord};
use crate::replay::{ReplayConfig, Replayer};
use crate::rollout::{Rollout, greedy_rollout};
use crate::trial::{Flow, Learner, StepView, Trial, TrialError};
use serde::{Deserialize, Serialize};
use tth_core::{Rng, Tth};

/// Kept here too, where they were first (`tth_rl::qlearn::QConfig` and the rest).
pub use crate::qrule::{QConfig, check_fit, q_target};

/// Whether a learner on `net` reads the next decision's utilities again, as the weights now
/// stand (as Lin's rule computes them), after a delayed learn of `lag` steps, rather than
/// keeping them from before the update: with stable steps ([`StepSize::Stable`](tth_core::StepSize))
/// and only after an update that moved them ([`Tth::moved_newest`]: a coupled update, whose
/// bound `k <= 1` assumes an error that is not stale). After any other update the
/// utilities are kept as the paper's learners keep them: the next step's outputs are then
/// unchanged, and only the units' activations, which reach the decision after it, would be
/// read again. Reading those again too slows the paper's bootstrapping on its taught path from
/// 14 to 36 trials (docs/long-trials.md, "Fresh errors on the taught path").
pub fn refreshes(net: &Tth, lag: usize) -> bool {
    net.config().step_size == tth_core::StepSize::Stable && net.moved_newest(lag)
}

/// The buffers of a trial, sized once for the environment, so that steps allocate nothing.
#[derive(Debug, Clone, Default, PartialEq)]
struct Buffers {
    observation: Vec<f64>,
    next: Vec<f64>,
    outputs: Vec<f64>,
    next_outputs: Vec<f64>,
    errors: Vec<f64>,
}

impl Buffers {
    fn fit(&mut self, observations: usize, actions: usize) {
        for (v, n) in [
            (&mut self.observation, observations),
            (&mut self.next, observations),
            (&mut self.outputs, actions),
            (&mut self.next_outputs, actions),
            (&mut self.errors, actions),
        ] {
            v.resize(n, 0.0);
        }
    }
}

/// Online Q-learning on a TTH: the network, how it explores, and the stream it draws from.
///
/// ```
/// use tth_rl::prelude::*;
///
/// let net = Preset::PaperUtilities.config(4, 4).build()?;
/// let learner = QLearner::new(net, QConfig::default(), ExplorationConfig::Greedy, stream(1, 1))?;
/// assert_eq!(learner.network().outputs(), 4);
/// # Ok::<(), RlError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct QLearner<X = crate::explore::ExplorationConfig> {
    net: Tth,
    /// The discount and the step limit.
    pub config: QConfig,
    /// How actions are chosen while learning.
    pub exploration: X,
    rng: Rng,
    /// Experience replay and lessons (none by default: the paper's online Q-learning).
    pub replay: Replayer,
    #[serde(skip)]
    buffers: Buffers,
    /// Saved with the learner, so that a resumed one checks as an uninterrupted one would.
    bound: UtilityBound,
}

impl<X: Exploration> QLearner<X> {
    /// A learner that trains `net`, choosing with `exploration` from `rng`.
    pub fn new(net: Tth, config: QConfig, exploration: X, rng: Rng) -> Result<Self> {
        config.validate()?;
        Ok(QLearner {
            net,
            config,
            exploration,
            rng,
            replay: Replayer::default(),
            buffers: Buffers::default(),
            bound: UtilityBound::default(),
        })
    }

    /// The same learner replaying as `config` says after every trial, with the teacher's
    /// `lessons` (Lin's experience replay and teaching, [`crate::replay`]).
    pub fn with_replay(mut self, config: ReplayConfig, lessons: Vec<Demonstration>) -> Self {
        self.replay = Replayer::new(config, lessons);
        self
    }

    /// The network.
    pub fn network(&self) -> &Tth {
        &self.net
    }

    /// The network, to change between trials (its growth or learning rate, say).
    pub fn network_mut(&mut self) -> &mut Tth {
        &mut self.net
    }

    /// The network, giving up the learner.
    pub fn into_network(self) -> Tth {
        self.net
    }

    /// The random stream, at its current position.
    pub fn rng(&self) -> &Rng {
        &self.rng
    }

    /// The trial's steps, recording into `record`; errors leave the record as far as it got.
    fn run(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
        record: &mut TrialRecord,
    ) -> Result<()> {
        check_fit(&self.net, env)?;
        let b = &mut self.buffers;
        b.fit(self.net.inputs(), self.net.outputs());
        self.net.reset();
        self.replay.start();
        let mut steps = QSteps {
            net: &mut self.net,
            config: self.config,
            exploration: &self.exploration,
            rng: &mut self.rng,
            replay: &mut self.replay,
            bound: &mut self.bound,
            outputs: &mut b.outputs,
            next_outputs: &mut b.next_outputs,
            errors: &mut b.errors,
            bootstrapped: false,
        };
        drive(
            &mut steps,
            env,
            trial,
            hook,
            record,
            &mut b.observation,
            &mut b.next,
        )
    }
}

/// A Q-learner's part of a trial: the network, its buffers, and what it learns with.
struct QSteps<'a, X> {
    net: &'a mut Tth,
    config: QConfig,
    exploration: &'a X,
    rng: &'a mut Rng,
    replay: &'a mut Replayer,
    bound: &'a mut UtilityBound,
    outputs: &'a mut Vec<f64>,
    next_outputs: &'a mut Vec<f64>,
    errors: &'a mut Vec<f64>,
    /// The last target was bootstrapped from the next observation's utilities.
    bootstrapped: bool,
}

impl<X: Exploration> Steps for QSteps<'_, X> {
    fn max_steps(&self) -> usize {
        self.config.max_steps
    }

    fn start(&mut self, observation: &[f64]) -> Result<()> {
        let out = self.net.step(observation)?;
        self.bound.check(out, "Q-learning", &self.config)?;
        self.outputs.copy_from_slice(out);
        Ok(())
    }

    fn choose(&mut self, _step: usize, _observation: &[f64]) -> usize {
        self.exploration
            .choose(self.outputs.as_slice(), &mut *self.rng)
    }

    fn utilities(&self) -> &[f64] {
        self.outputs
    }

    fn error(&mut self, _: &[f64], action: usize, outcome: Outcome, next: &[f64]) -> Result<f64> {
        self.bound.see(outcome.reward);
        let next = if outcome.terminated {
            None
        } else {
            let out = self.net.step(next)?;
            self.bound.check(out, "Q-learning", &self.config)?;
            self.next_outputs.copy_from_slice(out);
            Some(self.next_outputs.as_slice())
        };
        self.bootstrapped = next.is_some();
        let error = q_target(outcome.reward, self.config.gamma, next) - self.outputs[action];
        self.errors.fill(0.0);
        self.errors[action] = error;
        Ok(error)
    }

    fn learn(&mut self, observation: &[f64], action: usize, outcome: Outcome) -> Result<()> {
        // A terminal step is learned at once; otherwise the next step has been taken.
        self.net
            .learn_errors(self.errors.as_slice(), usize::from(self.bootstrapped))?;
        if self.bootstrapped && refreshes(self.net, 1) {
            self.next_outputs.copy_from_slice(self.net.refresh());
        }
        self.replay
            .record(observation, action, outcome.reward, outcome.terminated);
        Ok(())
    }

    fn units(&self) -> usize {
        self.net.high_level_units()
    }

    fn network(&self) -> Option<&Tth> {
        Some(self.net)
    }

    fn advance(&mut self) {
        std::mem::swap(self.outputs, self.next_outputs);
    }

    fn end(&mut self, end: TrialEnd, _rewarded: bool, last: &[f64]) {
        // A trial the environment did not end is stored as cut short after `last`.
        if end != TrialEnd::Terminated {
            self.replay.cut_short(last);
        }
    }
}

impl<X: Exploration> Learner for QLearner<X> {
    fn trial_with(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
    ) -> Result<TrialRecord, TrialError> {
        recorded_trial(trial, env, |env, record| {
            let result = self.run(env, trial, hook, record).and_then(|()| {
                self.replay
                    .after_trial(&mut self.net, record.reward, self.config.gamma)
            });
            record.high_level_units = self.net.high_level_units();
            result
        })
    }

    fn greedy(
        &self,
        env: &mut dyn Environment,
        episode: Episode,
        max_steps: usize,
    ) -> Result<Rollout> {
        greedy_rollout(&self.net, env, episode, max_steps)
    }
}
