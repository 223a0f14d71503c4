//! A new action in mid-life (the paper: "new input and output neurons can be added during the
//! learning process ... adding sensory and action units does not affect previously learned
//! behaviours"), and the check that it does not.
//!
//! A new action is a new output unit of both memories. Its weights from every observation
//! column start at `start_utility` (none from the bias, none through a high-level unit), so on
//! a one-hot observation its utility is exactly `start_utility` until it learns. The old
//! outputs are rows of their own: no weight, high-level unit or activation of theirs changes,
//! so their utilities keep every bit. What could change is the greedy choice, which compares
//! all utilities: the new one must stay below the best old one at every decision of a learned
//! path, ties included (the greedy path breaks ties at random, and a new tied action would
//! change the draw). [`ADDED_START_UTILITY`], one reward below the least return of a task whose
//! rewards are 0 or 1, is below every utility such a task's learned paths hold; the engine's
//! zero start would tie with the utility of a failing action. [`unchanged`] checks it on the
//! paths themselves, decision by decision and bit by bit, and [`add_action_phase`] refuses to
//! go on (an error) if anything moved.
//!
//! The new action then learns as any other: the continual learner's exploration and search
//! try it, and a success replayed into LTM gives it its utility where it is the way.

use crate::continual::ContinualLearner;
use crate::env::{Environment, Episode};
use crate::error::{Result, RlError};
use crate::record::TrialLog;
use crate::rollout::Rollout;
use crate::trial::{Learner, Trial};
use rand::RngExt;
use serde::{Deserialize, Serialize};
use tth_core::rng::stream;
use tth_core::{InputId, Link, Tth};

/// The utility a new action starts with on every one-hot observation: one reward below the
/// least return (0) of a task rewarded 0 or 1.
pub const ADDED_START_UTILITY: f64 = -1.0;

/// The stream, under the run's seed, of the environment seeds of the trials after an action
/// is added (after the phases' streams, `crate::phases::streams`).
pub const ADDED_ACTION_ENV: u64 = 5;

/// Adds an output unit to `net` whose weights from every observation column are
/// `start_utility` (the bias column, if any, stays at zero); returns its output index.
pub fn add_output_unit(net: &mut Tth, start_utility: f64) -> Result<usize> {
    if !start_utility.is_finite() {
        return Err(RlError::InvalidConfig {
            field: "start_utility",
            reason: format!("must be finite, got {start_utility}"),
        });
    }
    let unit = net.add_output();
    for j in 0..net.inputs() {
        let link = Link {
            to: unit,
            from: InputId(j as u32),
        };
        net.set_weight(link, start_utility)?;
    }
    // Outputs take the first rows, in output order: the new one is the last output.
    debug_assert_eq!(unit.0 as usize, net.outputs() - 1);
    Ok(net.outputs() - 1)
}

impl ContinualLearner {
    /// Gives both memories a new action ([`add_output_unit`]) and returns its output index.
    /// The kept successes stay as they are (their actions keep their indices); the search
    /// starts afresh for the new action set.
    pub fn add_action(&mut self, start_utility: f64) -> Result<usize> {
        self.change_structure(|net| add_output_unit(net, start_utility).map(|_| ()))?;
        Ok(self.ltm().outputs() - 1)
    }
}

/// Whether the greedy path `after` (with `added` new actions at the end of every row's
/// utilities) makes the decisions of `before`, with every old utility the same to the bit
/// and every new one below the chosen one; `Err` names the first difference.
pub fn unchanged(before: &Rollout, after: &Rollout) -> std::result::Result<(), String> {
    for (t, (b, a)) in before.rows.iter().zip(&after.rows).enumerate() {
        let at = t + 1;
        if b.action != a.action {
            return Err(format!(
                "t={at}: action {} before, {} after",
                b.action, a.action
            ));
        }
        if !same_bits(&b.input, &a.input) {
            return Err(format!("t={at}: another observation"));
        }
        let old = b.outputs.len();
        if a.outputs.len() < old || !same_bits(&b.outputs, &a.outputs[..old]) {
            return Err(format!("t={at}: the old actions' utilities changed"));
        }
        let chosen = a.outputs[a.action];
        if let Some(k) = (old..a.outputs.len()).find(|&k| a.outputs[k] >= chosen) {
            return Err(format!(
                "t={at}: the new action {k} has utility {} against the chosen {chosen}",
                a.outputs[k]
            ));
        }
        if b.reward.to_bits() != a.reward.to_bits() {
            return Err(format!("t={at}: another reward"));
        }
    }
    same_length_and_end(before, after)
}

/// Whether two float slices are the same to the bit (a mid-life addition's check).
pub(crate) fn same_bits(x: &[f64], y: &[f64]) -> bool {
    x.len() == y.len() && x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits())
}

/// The part of a mid-life addition's check after the decisions: as many of them, and the
/// path ending the same way.
pub(crate) fn same_length_and_end(
    before: &Rollout,
    after: &Rollout,
) -> std::result::Result<(), String> {
    if before.rows.len() != after.rows.len() {
        return Err(format!(
            "{} decisions before, {} after",
            before.rows.len(),
            after.rows.len()
        ));
    }
    if before.rewarded != after.rewarded || before.end != after.end {
        return Err("the path ends otherwise".into());
    }
    Ok(())
}

/// What adding an action in mid-life did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AddedActionOutcome {
    /// The new action's output index.
    pub action: usize,
    /// The learned greedy paths checked unchanged (decisions and utilities' bits).
    pub paths_checked: usize,
    /// Decisions on those paths.
    pub decisions_checked: usize,
    /// The trials on the task learned after.
    pub log: TrialLog,
    /// The first trial after which LTM's greedy path solves that task.
    pub solved_at: Option<usize>,
    /// LTM's greedy path on it.
    pub rollout: Rollout,
    /// Decisions of that path that take the new action.
    pub uses_added: usize,
    /// Whether LTM still solves each earlier task afterwards, in the order given.
    pub solves_earlier: Vec<bool>,
    /// The learner as the stage left it.
    pub learner: ContinualLearner,
}

/// Adds an action to `learner` in mid-life, checks every learned greedy path unchanged, then
/// learns the task `next` with it.
///
/// `max_trials` trials at most, each and every greedy path `max_steps` decisions at most.
/// `before` holds the greedy paths of the earlier tasks taken before the change (with the old
/// actions), `earlier` the same tasks' environments with the new action already in them (in
/// the same order), `next` a task with the new action. Errors if a path changed (naming the
/// task and the decision).
pub fn add_action_phase(
    mut learner: ContinualLearner,
    before: &[Rollout],
    earlier: &mut [&mut dyn Environment],
    next: &mut dyn Environment,
    max_trials: usize,
    max_steps: usize,
    seed: u64,
) -> Result<AddedActionOutcome> {
    let start = Episode::default();
    if before.len() != earlier.len() {
        return Err(RlError::InvalidConfig {
            field: "earlier",
            reason: format!("{} paths for {} tasks", before.len(), earlier.len()),
        });
    }
    let action = learner.add_action(ADDED_START_UTILITY)?;
    let mut decisions_checked = 0;
    for (k, (old, env)) in before.iter().zip(earlier.iter_mut()).enumerate() {
        let now = learner.greedy(&mut **env, start, max_steps)?;
        unchanged(old, &now).map_err(|why| {
            RlError::NotConverged(format!(
                "adding action {action} changed the learned path of earlier task {}: {why}",
                k + 1
            ))
        })?;
        decisions_checked += now.rows.len();
    }
    let mut env_seeds = stream(seed, ADDED_ACTION_ENV);
    let mut log = TrialLog::default();
    let mut solved_at = None;
    for trial in 1..=max_trials {
        let record = learner.trial(next, Trial::new(trial).seeded(env_seeds.random()))?;
        let solved = record.solved;
        log.push(record);
        if solved && learner.greedy(next, start, max_steps)?.solved() {
            solved_at = Some(trial);
            break;
        }
    }
    let rollout = learner.greedy(next, start, max_steps)?;
    let uses_added = rollout.rows.iter().filter(|r| r.action == action).count();
    let mut solves_earlier = Vec::with_capacity(earlier.len());
    for env in earlier.iter_mut() {
        solves_earlier.push(learner.greedy(&mut **env, start, max_steps)?.solved());
    }
    Ok(AddedActionOutcome {
        action,
        paths_checked: before.len(),
        decisions_checked,
        log,
        solved_at,
        rollout,
        uses_added,
        solves_earlier,
        learner,
    })
}
