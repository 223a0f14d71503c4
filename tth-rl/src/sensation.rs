//! A new sensation in mid-life (the paper: "new input and output neurons can be added during
//! the learning process ... adding sensory and action units does not affect previously
//! learned behaviours"), and the check that it does not.
//!
//! A new sensation is new input columns of both memories ([`Tth::add_input`]): every weight
//! from them starts at zero and no high-level unit sits on them, so the forward pass adds
//! `x * 0.0` to every sum and an old utility keeps every bit (a sum of finite products is
//! never `-0.0`, the one value `+ 0.0` would change). The greedy choice then compares the same
//! utilities, so every learned path is the same path. [`unchanged_inputs`] checks it on the
//! paths themselves, decision by decision and bit by bit, the old columns of each observation
//! and every utility; [`add_sense_phase`] refuses to go on (an error) if anything moved.
//!
//! What LTM replays to keep its old tasks, its kept successes, were perceived without the
//! sense. [`ContinualLearner::add_inputs`] pads them with zero columns (a sense not perceived
//! gives no input and its weights no gradient); [`add_sense_phase`] replaces them by the
//! checked greedy paths of the earlier tasks as the robot now perceives them (the same
//! decisions, with the sense's columns as they are on the way), so that a replay after the
//! next success fits the utilities to the observations the robot will meet.

use crate::continual::ContinualLearner;
use crate::env::{Environment, Episode};
use crate::error::{Result, RlError};
use crate::midlife::{same_bits, same_length_and_end};
use crate::record::TrialEnd;
use crate::replay::{Experience, StoredTrial};
use crate::rollout::Rollout;
use crate::trial::Learner;
use serde::{Deserialize, Serialize};
use tth_core::Tth;

/// Adds `columns` input columns to `net`, after its inputs and before its bias; returns the
/// first new column.
pub fn add_input_columns(net: &mut Tth, columns: usize) -> usize {
    let first = net.inputs();
    for _ in 0..columns {
        net.add_input();
    }
    first
}

impl ContinualLearner {
    /// Gives both memories `columns` new inputs ([`add_input_columns`]) and returns the first.
    /// The kept successes are padded with zeros in the new columns; the search starts afresh
    /// (its histories are of the old observations).
    pub fn add_inputs(&mut self, columns: usize) -> Result<usize> {
        let first = self.ltm().inputs();
        self.change_structure(|net| {
            add_input_columns(net, columns);
            Ok(())
        })?;
        for s in self.successes_mut() {
            for e in &mut s.steps {
                e.observation.resize(first + columns, 0.0);
            }
            if let Some(o) = &mut s.last_observation {
                o.resize(first + columns, 0.0);
            }
        }
        Ok(first)
    }

    /// Replaces the kept successes by `paths` (oldest first), the newest `successes_kept`.
    pub fn keep_paths(&mut self, paths: Vec<StoredTrial>) {
        let kept = self.config.successes_kept;
        let successes = self.successes_mut();
        *successes = paths;
        let excess = successes.len().saturating_sub(kept);
        successes.drain(..excess);
    }
}

/// A solved greedy path as a stored success: its observations, actions and rewards, the last
/// decision terminal when the task ended it.
pub fn stored_path(path: &Rollout) -> StoredTrial {
    let n = path.rows.len();
    let terminal = matches!(path.end, TrialEnd::Terminated | TrialEnd::Rewarded);
    StoredTrial {
        steps: path
            .rows
            .iter()
            .enumerate()
            .map(|(i, r)| Experience {
                observation: r.input.clone(),
                action: r.action,
                reward: r.reward,
                terminal: terminal && i + 1 == n,
            })
            .collect(),
        last_observation: None,
    }
}

/// Whether the greedy path `after` (perceived with added input columns at the end of each
/// observation) makes the decisions of `before`, with the old columns and every utility the
/// same to the bit; `Err` names the first difference.
pub fn unchanged_inputs(before: &Rollout, after: &Rollout) -> std::result::Result<(), String> {
    for (t, (b, a)) in before.rows.iter().zip(&after.rows).enumerate() {
        let at = t + 1;
        if b.action != a.action {
            return Err(format!(
                "t={at}: action {} before, {} after",
                b.action, a.action
            ));
        }
        let old = b.input.len();
        if a.input.len() < old || !same_bits(&b.input, &a.input[..old]) {
            return Err(format!("t={at}: another observation"));
        }
        if !same_bits(&b.outputs, &a.outputs) {
            return Err(format!("t={at}: the utilities changed"));
        }
        if b.reward.to_bits() != a.reward.to_bits() {
            return Err(format!("t={at}: another reward"));
        }
    }
    same_length_and_end(before, after)
}

/// What adding a sensation in mid-life did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AddedSenseOutcome {
    /// The sense's first input column.
    pub first_column: usize,
    /// Its input columns.
    pub columns: usize,
    /// The learned greedy paths checked unchanged (decisions, old columns, utilities' bits).
    pub paths_checked: usize,
    /// Decisions on those paths.
    pub decisions_checked: usize,
    /// Solved paths kept as the successes LTM replays.
    pub paths_kept: usize,
}

/// Adds `columns` inputs to `learner` in mid-life, checks every learned greedy path unchanged
/// and keeps the solved ones, as perceived now, as its successes.
///
/// `before` holds the greedy paths of the earlier tasks taken before the change (without the
/// sense), `earlier` the same tasks' environments with the sense already in them (in the same
/// order); paths of `max_steps` decisions at most. Errors if a path changed (naming the task
/// and the decision).
pub fn add_sense_phase(
    learner: &mut ContinualLearner,
    columns: usize,
    before: &[Rollout],
    earlier: &mut [&mut dyn Environment],
    max_steps: usize,
) -> Result<AddedSenseOutcome> {
    if before.len() != earlier.len() {
        return Err(RlError::InvalidConfig {
            field: "earlier",
            reason: format!("{} paths for {} tasks", before.len(), earlier.len()),
        });
    }
    let first_column = learner.add_inputs(columns)?;
    let mut decisions_checked = 0;
    let mut kept = Vec::new();
    for (k, (old, env)) in before.iter().zip(earlier.iter_mut()).enumerate() {
        let now = learner.greedy(&mut **env, Episode::default(), max_steps)?;
        unchanged_inputs(old, &now).map_err(|why| {
            RlError::NotConverged(format!(
                "adding a sense at input {first_column} changed the learned path of earlier \
                 task {}: {why}",
                k + 1
            ))
        })?;
        decisions_checked += now.rows.len();
        if now.solved() {
            kept.push(stored_path(&now));
        }
    }
    let paths_kept = kept.len().min(learner.config.successes_kept);
    if !kept.is_empty() {
        learner.keep_paths(kept);
    }
    Ok(AddedSenseOutcome {
        first_column,
        columns,
        paths_checked: before.len(),
        decisions_checked,
        paths_kept,
    })
}
