//! Tabular Q-learning: one utility per (context, action), where the context is a key made of
//! what the learner has seen. [`TabularQ`] keys on the observation alone, no memory: the
//! baseline that shows what the high-level units add (in the paper's Fig. 1 task `no_light`
//! needs three different actions, at steps 1, 3 and 6, so no table of this kind can hold a
//! policy that solves it). [`WindowedQ`](crate::windowed::WindowedQ) keys on the last `k`
//! observations and actions: a fixed memory. Both run the same learning loop.

use crate::env::{Environment, Episode};
use crate::error::Result;
use crate::explore::Exploration;
use crate::policy::{GreedyPolicy, unique_argmax};
use crate::qrule::{QConfig, q_target};
use crate::record::{StepRecord, TrialEnd, TrialRecord};
use crate::rollout::{Rollout, rollout_with};
use crate::trial::{Flow, Learner, StepView, Trial, TrialError, recorded_trial};
use std::collections::BTreeMap;
use tth_core::Rng;

/// What a table's key is made of: it hears every observation and every action of an episode,
/// in order, and makes the key of the decision at hand.
pub trait Context: Clone {
    /// Forgets the episode.
    fn clear(&mut self);
    /// The next observation.
    fn observe(&mut self, observation: &[f64]);
    /// The action taken after the last observation.
    fn act(&mut self, action: usize);
    /// The key of the decision at hand.
    fn key(&self) -> Vec<u64>;
}

/// The observation's bit pattern alone (exact match: for one-hot sensations).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Memoryless {
    current: Vec<u64>,
}

impl Context for Memoryless {
    fn clear(&mut self) {
        self.current.clear();
    }
    fn observe(&mut self, observation: &[f64]) {
        self.current = observation.iter().map(|v| v.to_bits()).collect();
    }
    fn act(&mut self, _action: usize) {}
    fn key(&self) -> Vec<u64> {
        self.current.clone()
    }
}

/// Utilities keyed by a context `C`, with the exploration and the stream it learns with.
#[derive(Debug, Clone, PartialEq)]
pub struct TableQ<X, C> {
    actions: usize,
    learning_rate: f64,
    table: BTreeMap<Vec<u64>, Vec<f64>>,
    /// An empty context, cloned for each episode.
    context: C,
    /// The discount and the step limit.
    pub config: QConfig,
    /// How actions are chosen while learning.
    pub exploration: X,
    rng: Rng,
}

/// The memoryless table.
pub type TabularQ<X> = TableQ<X, Memoryless>;

impl<X: Exploration> TabularQ<X> {
    /// An empty memoryless table for `actions` actions, learning at `learning_rate`.
    pub fn new(
        actions: usize,
        learning_rate: f64,
        config: QConfig,
        exploration: X,
        rng: Rng,
    ) -> Self {
        TableQ::with_context(
            actions,
            learning_rate,
            Memoryless::default(),
            config,
            exploration,
            rng,
        )
    }

    /// The utilities of an observation (zero until learned).
    pub fn utilities(&self, observation: &[f64]) -> Vec<f64> {
        let mut context = Memoryless::default();
        context.observe(observation);
        self.utilities_of(&context.key())
    }
}

impl<X: Exploration, C: Context> TableQ<X, C> {
    /// An empty table keyed by `context` (as it is at an episode's start).
    pub fn with_context(
        actions: usize,
        learning_rate: f64,
        context: C,
        config: QConfig,
        exploration: X,
        rng: Rng,
    ) -> Self {
        TableQ {
            actions,
            learning_rate,
            table: BTreeMap::new(),
            context,
            config,
            exploration,
            rng,
        }
    }

    /// The context the keys are made of (as at an episode's start).
    pub fn context(&self) -> &C {
        &self.context
    }

    /// The keys with an entry: what the table has grown to.
    pub fn entries(&self) -> usize {
        self.table.len()
    }

    /// The utilities under `key` (zero until learned).
    pub fn utilities_of(&self, key: &[u64]) -> Vec<f64> {
        self.table
            .get(key)
            .cloned()
            .unwrap_or_else(|| vec![0.0; self.actions])
    }

    /// The greedy policy of the table as it is now, with a context of its own.
    pub fn greedy_policy(&self) -> TableGreedy<'_, X, C> {
        TableGreedy {
            q: self,
            context: self.context.clone(),
        }
    }

    /// One trial of one-step Q-learning, recording into `record`.
    fn run(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
        record: &mut TrialRecord,
    ) -> Result<()> {
        let mut observation = vec![0.0; env.observation_space().size()];
        let mut next = observation.clone();
        env.reset(trial.episode, &mut observation)?;
        let mut context = self.context.clone();
        context.observe(&observation);
        let mut key = context.key();
        for _ in 0..self.config.max_steps {
            let outputs = self.utilities_of(&key);
            let action = self.exploration.choose(&outputs, &mut self.rng);
            let outcome = env.step(action, &mut next)?;
            record.reward += outcome.reward;
            context.act(action);
            context.observe(&next);
            let next_key = context.key();
            let next_utilities = (!outcome.terminated).then(|| self.utilities_of(&next_key));
            let error = q_target(outcome.reward, self.config.gamma, next_utilities.as_deref())
                - outputs[action];
            record.largest_error = record.largest_error.max(error.abs());
            let actions = self.actions;
            self.table.entry(key).or_insert_with(|| vec![0.0; actions])[action] +=
                self.learning_rate * error;
            record.step_count += 1;
            record.high_level_units = self.table.len();
            if trial.keep_steps {
                record.steps.push(StepRecord {
                    observation: observation.clone(),
                    outputs: outputs.clone(),
                    action,
                    reward: outcome.reward,
                });
            }
            let flow = hook(&StepView {
                trial: trial.number,
                step: record.step_count,
                observation: &observation,
                utilities: &outputs,
                action,
                outcome,
                error,
                network: None,
            });
            if outcome.ended() || flow == Flow::Stop {
                record.end = if outcome.terminated {
                    TrialEnd::Terminated
                } else if outcome.truncated {
                    TrialEnd::Truncated
                } else {
                    TrialEnd::Stopped
                };
                return Ok(());
            }
            std::mem::swap(&mut observation, &mut next);
            key = next_key;
        }
        record.end = TrialEnd::StepLimit;
        Ok(())
    }
}

impl<X: Exploration, C: Context> Learner for TableQ<X, C> {
    fn trial_with(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
    ) -> Result<TrialRecord, TrialError> {
        recorded_trial(trial, env, |env, record| self.run(env, trial, hook, record))
    }

    fn greedy(
        &self,
        env: &mut dyn Environment,
        episode: Episode,
        max_steps: usize,
    ) -> Result<Rollout> {
        let mut context = self.context.clone();
        rollout_with(env, episode, max_steps, |observation, last| {
            if let Some(a) = last {
                context.act(a);
            }
            context.observe(observation);
            Ok(self.utilities_of(&context.key()))
        })
    }
}

/// The greedy policy of a [`TableQ`]: the table as it is, with a context of its own.
#[derive(Debug, Clone)]
pub struct TableGreedy<'a, X, C> {
    q: &'a TableQ<X, C>,
    context: C,
}

impl<X: Exploration, C: Context> GreedyPolicy for TableGreedy<'_, X, C> {
    fn reset(&mut self) {
        self.context.clear();
    }

    fn act(&mut self, observation: &[f64]) -> Result<Option<usize>> {
        self.context.observe(observation);
        let action = unique_argmax(&self.q.utilities_of(&self.context.key()));
        if let Some(a) = action {
            self.context.act(a);
        }
        Ok(action)
    }
}
