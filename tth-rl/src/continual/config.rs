//! The continual learner's settings: the paper's (the default) and the robust ones, the
//! systematic search's memory, and the one check of their ranges.

use crate::error::{Result, RlError};
use crate::qrule::QConfig;
use crate::replay::ReplayOrder;
use crate::search::MAX_ACTIONS;
use serde::{Deserialize, Serialize};
use tth_core::StatisticsMode;

/// The parameters of the continual learner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContinualConfig {
    /// The discount and the step limit of a trial.
    pub q: QConfig,
    /// The probability that a decision uses LTM's utilities rather than STM's.
    pub ltm_probability: f64,
    /// Whether that draw is made at every decision or once per trial.
    pub choice: NetworkChoice,
    /// The least probability of every action.
    pub min_probability: f64,
    /// When the chosen action's utility is kept at least the others' (the paper's exception).
    pub dominance: Dominance,
    /// STM's learning rate during the search (`None`: LTM's). A short-term memory may learn
    /// faster than the long-term one: one failure then takes the failed action's utility to
    /// about zero, and the proportional choice spreads over the other actions.
    pub stm_learning_rate: Option<f64>,
    /// Replay stops when a sweep's largest error is below this.
    pub replay_tolerance: f64,
    /// The most sweeps of one replay.
    pub max_replay_sweeps: usize,
    /// Restarts of a diverging replay, each at half the rate of the last.
    pub replay_restarts: usize,
    /// In replay the other actions are pulled down to `(1 - replay_margin)` times the chosen
    /// action's target (0: to the target, the paper's rule).
    pub replay_margin: f64,
    /// The order of each replay pass.
    pub replay_order: ReplayOrder,
    /// Successes LTM keeps and replays together (1: the one just found, the paper's).
    pub successes_kept: usize,
    /// Kept successes a new one contradicted, set aside rather than dropped (at most this
    /// many, each a stored trial) and followed, newest first, after a trial without reward
    /// (0: none, the paper's; `aside`).
    pub successes_aside: usize,
    /// The systematic search, or `None` (the paper's: only the minimum probability tries an
    /// action no memory favours).
    pub search: Option<SearchConfig>,
    /// Replay a success with its loops erased ([`crate::loops`]): the decisions after which
    /// the robot, by its own odometry, came back to where it had decided before, facing the
    /// same way and seeing the same, are not part of the successful action sequence. Only
    /// where the task reports odometry ([`Environment::odometry`](crate::Environment::odometry)).
    pub erase_loops: bool,
    /// Replay a success with its detours cut ([`shortest_actions`](super::shortest_actions)):
    /// where the robot, by its own odometry, was at the same place at two decisions (facing
    /// any way), the decisions between are replaced by the one action that leaves the place
    /// as the success left it, kept only if the shorter sequence, replayed in the task from
    /// the trial's episode, still earns the reward. Each replay is an episode of the task,
    /// counted in the replay's report ([`ReplayReport::shortcut_trials`](super::ReplayReport)).
    /// A turn on the spot that faced a wall and the turn back that drove on is such a detour
    /// and no loop (the robot never decided again facing the way it first faced). Only where
    /// the task reports odometry, after the loops are erased (when they are).
    pub cut_detours: bool,
    /// The growth statistics of a replay's restarts, once an attempt has stopped contracting
    /// or diverged (`None`: the network's own throughout, the paper's). A replay that cannot
    /// fit the kept successes with the units LTM has is the learner's own evidence that a
    /// decision of theirs is contradicted; with every-step statistics a conflict met once per
    /// sweep is diluted by the sweep's other steps until the growth test never sees it, and
    /// on-change statistics let it through. Only there: a replay that converges never
    /// changes them, so a task LTM fits with its units grows no more than before.
    pub retry_statistics: Option<StatisticsMode>,
    /// Keep an attempt at a replay that stopped contracting when LTM, as the attempt left it,
    /// takes every kept success's action at each of its decisions, ahead of every other
    /// action (`false`: every such attempt is taken back, the paper's reading of "until the
    /// outputs converge"). Its units are then what made the success learnable; taking them
    /// back leaves LTM as it was, and the search finds the same success again and replays
    /// it to the same end. The error left changes no decision; a replay that converges is
    /// kept as before, so a task LTM fits to the tolerance learns nothing else.
    pub keep_followed: bool,
}

/// The systematic search's memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SearchConfig {
    /// The most trial histories remembered (the memory starts again empty when full).
    pub capacity: usize,
    /// Where the task reports odometry, know a decision by its place (facing the same way,
    /// seeing the same) rather than by the trial's loop-erased history: the search is then a
    /// depth first search of the maze's places ([`crate::search`]).
    pub by_place: bool,
}

/// The most successes LTM may keep (each is a stored trial replayed after every success).
pub const MAX_KEPT: usize = 10_000;

/// The largest memory of the systematic search, in trial histories.
pub const MAX_SEARCH_CAPACITY: usize = 1 << 24;

impl Default for SearchConfig {
    /// 65,536 histories.
    fn default() -> Self {
        SearchConfig {
            capacity: 1 << 16,
            by_place: true,
        }
    }
}

impl Default for ContinualConfig {
    /// The choices the module documentation gives, with their measured medians.
    fn default() -> Self {
        ContinualConfig {
            q: QConfig::default(),
            ltm_probability: 0.5,
            choice: NetworkChoice::PerTrial,
            min_probability: 0.02,
            dominance: Dominance::WhenTrialGoesOn,
            stm_learning_rate: None,
            replay_tolerance: 1e-3,
            max_replay_sweeps: 1000,
            replay_restarts: 3,
            replay_margin: 0.0,
            replay_order: ReplayOrder::Forward,
            successes_kept: 1,
            successes_aside: 0,
            search: None,
            erase_loops: true,
            cut_detours: true,
            retry_statistics: None,
            keep_followed: false,
        }
    }
}

impl ContinualConfig {
    /// The robust setting, chosen on generated maze families (generator seeds 101-200, never
    /// the paper's tasks): the systematic search with no minimum probability (the search
    /// tries unfavoured actions; a floor only spoils decisions that are right), four
    /// successes kept, others pulled to 0.9 times the target in replay, and replay converged
    /// at 0.01, the precision the utilities' growth test resolves (at 0.001 one replay in ten
    /// on long paths ran its 1,000 sweeps without getting there).
    pub fn robust() -> Self {
        ContinualConfig {
            min_probability: 0.0,
            replay_tolerance: 0.01,
            replay_margin: 0.1,
            successes_kept: 4,
            successes_aside: 4,
            search: Some(SearchConfig::default()),
            ..ContinualConfig::default()
        }
    }
}

impl ContinualConfig {
    /// Checks the parameters' ranges for a network with `actions` outputs.
    pub fn validate(&self, actions: usize) -> Result<()> {
        self.q.validate()?;
        let bad = |field, reason: String| Err(RlError::InvalidConfig { field, reason });
        if !(0.0..=1.0).contains(&self.ltm_probability) {
            return bad(
                "ltm_probability",
                format!("{} not in [0, 1]", self.ltm_probability),
            );
        }
        if !(self.min_probability >= 0.0 && self.min_probability * actions as f64 <= 1.0) {
            return bad(
                "min_probability",
                format!("{} not in [0, 1/{actions}]", self.min_probability),
            );
        }
        if !(self.replay_tolerance.is_finite() && self.replay_tolerance > 0.0) {
            return bad("replay_tolerance", "must be positive".into());
        }
        if !(0.0..1.0).contains(&self.replay_margin) {
            return bad(
                "replay_margin",
                format!("{} not in [0, 1)", self.replay_margin),
            );
        }
        if self.successes_kept == 0 || self.successes_kept > MAX_KEPT {
            return bad(
                "successes_kept",
                format!("must be from 1 to {MAX_KEPT}, got {}", self.successes_kept),
            );
        }
        if self.successes_aside > MAX_KEPT {
            return bad(
                "successes_aside",
                format!("must be at most {MAX_KEPT}, got {}", self.successes_aside),
            );
        }
        if let Some(eta) = self.stm_learning_rate
            && !(eta.is_finite() && eta > 0.0)
        {
            return bad(
                "stm_learning_rate",
                format!("must be a positive number, got {eta}"),
            );
        }
        if self.max_replay_sweeps == 0 || self.max_replay_sweeps > crate::limits::MAX_TRIALS {
            return bad(
                "max_replay_sweeps",
                format!(
                    "must be from 1 to {}, got {}",
                    crate::limits::MAX_TRIALS,
                    self.max_replay_sweeps
                ),
            );
        }
        if self.replay_restarts > crate::limits::MAX_RESTARTS {
            return bad(
                "replay_restarts",
                format!("must be at most {}", crate::limits::MAX_RESTARTS),
            );
        }
        if let Some(search) = self.search
            && !(1..=MAX_SEARCH_CAPACITY).contains(&search.capacity)
        {
            return bad(
                "search.capacity",
                format!(
                    "must be from 1 to {MAX_SEARCH_CAPACITY}, got {}",
                    search.capacity
                ),
            );
        }
        if self.search.is_some() && actions > MAX_ACTIONS {
            return bad(
                "search",
                format!("the search handles at most {MAX_ACTIONS} actions, not {actions}"),
            );
        }
        Ok(())
    }
}

/// How often the network whose utilities decide is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NetworkChoice {
    /// At every decision (the paper's Fig. 4 draws inside the decision loop).
    PerDecision,
    /// Once per trial: a trial follows one memory throughout.
    PerTrial,
}

/// When STM applies the paper's rule "the utility of the selected action must not be smaller
/// than the utilities of the other actions" (replay into LTM always applies it: every step of
/// a successful trial went on).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dominance {
    /// Never: plain Q-learning in STM.
    Never,
    /// Only on steps after which the trial went on (or earned reward).
    WhenTrialGoesOn,
    /// On every step, failures included: after a failed action every other action is pulled
    /// down to its target too, so STM forgets the context's preference and explores it evenly.
    Always,
}
