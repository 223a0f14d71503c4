//! Tabular Q-learning: one utility per (context, action), where the context is a key made of
//! what the learner has seen. [`TabularQ`] keys on the observation alone, no memory: the
//! baseline that shows what the high-level units add (in the paper's Fig. 1 task `no_light`
//! needs three different actions, at steps 1, 3 and 6, so no table of this kind can hold a
//! policy that solves it). [`WindowedQ`](crate::windowed::WindowedQ) keys on the last `k`
//! observations and actions: a fixed memory. Both run the same learning loop.

use crate::driver::{Steps, drive, recorded_trial};
use crate::env::{Environment, Episode, Outcome};
use crate::error::Result;
use crate::explore::Exploration;
use crate::policy::{GreedyPolicy, unique_argmax};
use crate::qrule::{QConfig, q_target};
use crate::record::{TrialEnd, TrialRecord};
use crate::rollout::{GreedyChanges, Rollout, Walk, best_actions, rollout_with, walk_with};
use crate::trial::{Flow, Learner, StepView, Trial, TrialError};
use std::collections::BTreeMap;
use tth_core::{Rng, Tth};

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
    /// The key of the decision at hand, into `key` (its buffer reused where the context
    /// can).
    fn key_into(&self, key: &mut Vec<u64>) {
        *key = self.key();
    }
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
        self.current.clear();
        self.current.extend(observation.iter().map(|v| v.to_bits()));
    }
    fn act(&mut self, _action: usize) {}
    fn key(&self) -> Vec<u64> {
        self.current.clone()
    }
    fn key_into(&self, key: &mut Vec<u64>) {
        key.clear();
        key.extend_from_slice(&self.current);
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
    /// Bumped whenever an entry's best actions change ([`best_actions`]): the greedy path's
    /// decisions depend on nothing else of the table.
    changes: GreedyChanges,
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
            changes: GreedyChanges::default(),
        }
    }

    /// Changes of the greedy path's decisions so far ([`GreedyChanges`]): while it reads the
    /// same, the greedy path takes the same decisions (its utilities may differ).
    pub fn greedy_changes(&self) -> u64 {
        self.changes.count()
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

    /// The [`Walk`] of the greedy path [`Learner::greedy`] takes: the same decisions, without
    /// the rows (nothing allocated per decision).
    pub fn greedy_walk(
        &self,
        env: &mut dyn Environment,
        episode: Episode,
        max_steps: usize,
    ) -> Result<Walk> {
        let (mut context, mut key) = (self.context.clone(), Vec::new());
        walk_with(env, episode, max_steps, |observation, last, outputs| {
            if let Some(a) = last {
                context.act(a);
            }
            context.observe(observation);
            context.key_into(&mut key);
            outputs.clear();
            match self.table.get(&key) {
                Some(u) => outputs.extend_from_slice(u),
                None => outputs.resize(self.actions, 0.0),
            }
            Ok(())
        })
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
        let mut steps = TableSteps {
            context: self.context.clone(),
            q: self,
            key: Vec::new(),
            next_key: Vec::new(),
            outputs: Vec::new(),
            zeros: Vec::new(),
            error: 0.0,
        };
        drive(
            &mut steps,
            env,
            trial,
            hook,
            record,
            &mut observation,
            &mut next,
        )
    }
}

/// A table's part of a trial: the episode's context, the key of the decision at hand and
/// of the next one, and the utilities the decision was made from.
struct TableSteps<'a, X, C> {
    q: &'a mut TableQ<X, C>,
    context: C,
    key: Vec<u64>,
    next_key: Vec<u64>,
    outputs: Vec<f64>,
    /// The utilities of a key not yet learned.
    zeros: Vec<f64>,
    /// The chosen action's error at the decision at hand.
    error: f64,
}

impl<X: Exploration, C: Context> Steps for TableSteps<'_, X, C> {
    fn max_steps(&self) -> usize {
        self.q.config.max_steps
    }

    fn start(&mut self, observation: &[f64]) -> Result<()> {
        self.context.observe(observation);
        self.context.key_into(&mut self.key);
        Ok(())
    }

    fn choose(&mut self, _step: usize, _observation: &[f64]) -> usize {
        // The utilities under the key (zero until learned), into the buffer kept per trial.
        self.outputs.clear();
        match self.q.table.get(&self.key) {
            Some(u) => self.outputs.extend_from_slice(u),
            None => self.outputs.resize(self.q.actions, 0.0),
        }
        self.q.exploration.choose(&self.outputs, &mut self.q.rng)
    }

    fn utilities(&self) -> &[f64] {
        &self.outputs
    }

    fn error(&mut self, _: &[f64], action: usize, outcome: Outcome, next: &[f64]) -> Result<f64> {
        self.context.act(action);
        self.context.observe(next);
        self.context.key_into(&mut self.next_key);
        if self.zeros.len() != self.q.actions {
            self.zeros = vec![0.0; self.q.actions];
        }
        let next_utilities = (!outcome.terminated).then(|| {
            self.q
                .table
                .get(&self.next_key)
                .map_or(self.zeros.as_slice(), Vec::as_slice)
        });
        self.error =
            q_target(outcome.reward, self.q.config.gamma, next_utilities) - self.outputs[action];
        Ok(self.error)
    }

    fn learn(&mut self, _: &[f64], action: usize, _: Outcome) -> Result<()> {
        let (actions, rate) = (self.q.actions, self.q.learning_rate);
        let table = &mut self.q.table;
        if !table.contains_key(&self.key) {
            table.insert(self.key.clone(), vec![0.0; actions]);
        }
        let entry = table.get_mut(&self.key).expect("inserted above");
        // A new entry's zeros are what the greedy path saw before it existed.
        let before = best_actions(entry);
        entry[action] += rate * self.error;
        if before.is_none() || best_actions(entry) != before {
            self.q.changes.bump();
        }
        Ok(())
    }

    fn units(&self) -> usize {
        self.q.table.len()
    }

    fn network(&self) -> Option<&Tth> {
        None
    }

    fn advance(&mut self) {
        std::mem::swap(&mut self.key, &mut self.next_key);
    }

    fn end(&mut self, _end: TrialEnd, _rewarded: bool, _last: &[f64]) {}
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
