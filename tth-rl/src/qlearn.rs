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
//! [`RlError::Diverged`] naming the network and output once a utility is far beyond any
//! return the rewards allow; see [`crate::bound`]).

use crate::bound::UtilityBound;
use crate::env::{Environment, Episode};
use crate::error::Result;
use crate::explore::Exploration;
use crate::imitation::Demonstration;
use crate::record::{StepRecord, TrialEnd, TrialRecord};
use crate::replay::{ReplayConfig, Replayer};
use crate::rollout::{Rollout, greedy_rollout};
use crate::trial::{Flow, Learner, StepView, Trial, TrialError, recorded_trial};
use serde::{Deserialize, Serialize};
use tth_core::{Rng, Tth};

/// Kept here too, where they were first (`tth_rl::qlearn::QConfig` and the rest).
pub use crate::qrule::{QConfig, check_fit, q_target};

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
        let gamma = self.config.gamma;
        let b = &mut self.buffers;
        b.fit(self.net.inputs(), self.net.outputs());
        self.net.reset();
        self.replay.start();
        env.reset(trial.episode, &mut b.observation)?;
        let out = self.net.step(&b.observation)?;
        self.bound.check(out, "Q-learning", &self.config)?;
        b.outputs.copy_from_slice(out);
        for _ in 0..self.config.max_steps {
            let action = self.exploration.choose(&b.outputs, &mut self.rng);
            let outcome = env.step(action, &mut b.next)?;
            record.reward += outcome.reward;
            self.bound.see(outcome.reward);
            let next = if outcome.terminated {
                None
            } else {
                let out = self.net.step(&b.next)?;
                self.bound.check(out, "Q-learning", &self.config)?;
                b.next_outputs.copy_from_slice(out);
                Some(b.next_outputs.as_slice())
            };
            let error = q_target(outcome.reward, gamma, next) - b.outputs[action];
            b.errors.fill(0.0);
            b.errors[action] = error;
            record.largest_error = record.largest_error.max(error.abs());
            // A terminal step is learned at once; otherwise the next step has been taken.
            self.net
                .learn_errors(&b.errors, usize::from(next.is_some()))?;
            self.replay
                .record(&b.observation, action, outcome.reward, outcome.terminated);
            record.step_count += 1;
            if trial.keep_steps {
                record.steps.push(StepRecord {
                    observation: b.observation.clone(),
                    outputs: b.outputs.clone(),
                    action,
                    reward: outcome.reward,
                });
            }
            let flow = hook(&StepView {
                trial: trial.number,
                step: record.step_count,
                observation: &b.observation,
                utilities: &b.outputs,
                action,
                outcome,
                error,
                network: Some(&self.net),
            });
            if outcome.terminated {
                record.end = TrialEnd::Terminated;
                return Ok(());
            }
            if outcome.truncated || flow == Flow::Stop {
                record.end = if outcome.truncated {
                    TrialEnd::Truncated
                } else {
                    TrialEnd::Stopped
                };
                self.replay.cut_short(&b.next);
                return Ok(());
            }
            std::mem::swap(&mut b.observation, &mut b.next);
            std::mem::swap(&mut b.outputs, &mut b.next_outputs);
        }
        record.end = TrialEnd::StepLimit;
        self.replay.cut_short(&b.observation);
        Ok(())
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
