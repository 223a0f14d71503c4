//! The continual learner itself: its two memories, its random stream, the successes LTM
//! keeps and the latest reports of their replays. A success is kept here and replayed by
//! `ltm_replay`; the trial that finds it is `trial`'s.

use super::aside::Aside;
use super::config::ContinualConfig;
use super::ltm_replay::{ReplayEnd, ReplayReport, Shortened, replay_successes};
use super::shortcut::{revisits, shortest_actions};
use super::success::Success;
use crate::env::Environment;
use crate::error::Result;
use crate::record::TrialEnd;
use crate::replay::{Experience, StoredTrial};
use crate::rollout::GreedyChanges;
use crate::search::SearchMemory;
use crate::trial::Trial;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;
use tth_core::{Rng, Tth};

/// The replays a learner keeps: the latest, so that a learner living for millions of trials
/// does not grow with them (its trial records say which trials earned reward).
pub const KEPT_REPLAYS: usize = 1000;

/// The Fig. 4 learner: its two networks, its random stream and its latest replays. Driven
/// one trial at a time through [`Learner`](crate::Learner); a greedy evaluation uses LTM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContinualLearner {
    /// The learner's parameters.
    pub config: ContinualConfig,
    pub(super) ltm: Tth,
    pub(super) stm: Tth,
    pub(super) rng: Rng,
    replays: VecDeque<ReplayReport>,
    /// The successes LTM replays, oldest first.
    successes: Vec<StoredTrial>,
    pub(super) search: Option<SearchMemory>,
    /// Contradicted successes set aside, to follow after a failure.
    pub(super) aside: Aside,
    /// Bumped at every change of LTM's weights or structure: the greedy path (LTM's) is a
    /// function of nothing else of the learner.
    #[serde(skip)]
    ltm_changes: GreedyChanges,
}

impl ContinualLearner {
    /// Starts from a trained network: LTM is it, STM a copy (the paper's step 1); every
    /// random choice comes from `rng`.
    pub fn new(ltm: Tth, config: ContinualConfig, rng: Rng) -> Result<Self> {
        config.validate(ltm.outputs())?;
        let mut learner = ContinualLearner {
            config,
            stm: ltm.clone(),
            search: config
                .search
                .map(|s| SearchMemory::new(ltm.outputs(), s.capacity).by_place(s.by_place)),
            ltm,
            rng,
            replays: VecDeque::new(),
            successes: Vec::new(),
            aside: Aside::default(),
            ltm_changes: GreedyChanges::default(),
        };
        learner.copy_ltm_to_stm()?;
        Ok(learner)
    }

    /// Gives LTM a success to keep and replay with its own (the imitation lesson, Lin's
    /// teaching), as the oldest; kept only when `successes_kept` is more than 1.
    pub fn with_lesson(mut self, lesson: StoredTrial) -> Self {
        if self.config.successes_kept > 1 {
            self.successes.insert(0, lesson);
        }
        self
    }

    /// The successes LTM keeps, oldest first.
    pub fn successes(&self) -> &[StoredTrial] {
        &self.successes
    }

    /// The successes a newer one contradicted, set aside (oldest first, at most
    /// `successes_aside`).
    pub fn set_aside(&self) -> &[StoredTrial] {
        self.aside.successes()
    }

    /// The kept successes, for a change of the observations in mid-life
    /// ([`crate::sensation`]); the ways set aside go (they were perceived otherwise and can
    /// no longer be followed).
    pub(crate) fn successes_mut(&mut self) -> &mut Vec<StoredTrial> {
        self.aside.clear();
        &mut self.successes
    }

    /// STM = a fresh copy of LTM, with STM's learning rate.
    pub(super) fn copy_ltm_to_stm(&mut self) -> Result<()> {
        self.stm = self.ltm.clone();
        if let Some(eta) = self.config.stm_learning_rate {
            self.stm.set_learning_rate(eta)?;
        }
        Ok(())
    }

    /// Applies one structure change to both memories alike (a unit added in mid-life,
    /// [`crate::midlife`]) and starts the search's memory again for the new actions (its
    /// histories are of the old action set).
    pub(crate) fn change_structure(
        &mut self,
        change: impl Fn(&mut Tth) -> Result<()>,
    ) -> Result<()> {
        change(self.ltm_mut())?;
        change(&mut self.stm)?;
        self.search = self
            .config
            .search
            .map(|s| SearchMemory::new(self.ltm.outputs(), s.capacity));
        Ok(())
    }

    /// The long-term memory: the network that has learned from successes only.
    pub fn ltm(&self) -> &Tth {
        &self.ltm
    }

    /// Changes of LTM so far ([`GreedyChanges`]): while it reads the same, the greedy path
    /// (LTM's) is the same, utilities and all.
    pub fn greedy_changes(&self) -> u64 {
        self.ltm_changes.count()
    }

    /// LTM to change (counted as a change of the greedy path).
    pub(super) fn ltm_mut(&mut self) -> &mut Tth {
        self.ltm_changes.bump();
        &mut self.ltm
    }

    /// The short-term memory: the copy of LTM that takes the search's updates.
    pub fn stm(&self) -> &Tth {
        &self.stm
    }

    /// LTM, giving up the learner.
    pub fn into_ltm(self) -> Tth {
        self.ltm
    }

    /// The latest replays, oldest first: every one, up to [`KEPT_REPLAYS`].
    pub fn replays(&self) -> &VecDeque<ReplayReport> {
        &self.replays
    }

    /// The random stream, at its current position.
    pub fn rng(&self) -> &Rng {
        &self.rng
    }

    /// A trial without reward tells the search that its last action failed (at its place
    /// too, when the task ended the trial rather than a budget), and lets the next trial
    /// follow a way set aside.
    pub(super) fn search_failed(&mut self, rewarded: bool, end: TrialEnd) {
        if rewarded {
            return;
        }
        self.aside.failed();
        if let Some(search) = self.search.as_mut() {
            search.failed_by(end == TrialEnd::Terminated);
        }
    }

    /// Keeps a success (the paper's steps 6 and 7): its loops erased and its detours cut
    /// where the task reports odometry (the cuts tried in `env` from the trial's episode),
    /// replayed into LTM, then STM a copy of LTM and the search started again.
    pub(super) fn keep_success(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        success: Success,
    ) -> Result<()> {
        let Success {
            mut memory,
            mut poses,
        } = success;
        let mut shortened = Shortened::default();
        let posed = !memory.is_empty() && poses.len() == memory.len();
        if posed && self.config.erase_loops {
            shortened.erased = crate::loops::erase_loops_with_poses(&mut memory, &mut poses);
        }
        // Episodes are spent only on a success that was at one place twice.
        if posed && self.config.cut_detours && revisits(&poses) {
            let actions: Vec<usize> = memory.iter().map(|e| e.action).collect();
            let way = shortest_actions(env, trial.episode, &actions)?;
            shortened.trials = way.trials;
            shortened.decisions = way.decisions;
            // Kept as the trial lived it unless a cut earned the reward (a success whose
            // replay does not earn it, a task not the same from one episode to the next,
            // is not cut).
            if let Some(path) = way.path.filter(|p| p.steps.len() < memory.len()) {
                shortened.cut = memory.len() - path.steps.len();
                memory = path.steps;
            }
        }
        self.learn_success(memory, trial.number, shortened)?;
        self.copy_ltm_to_stm()?;
        if let Some(search) = &mut self.search {
            search.clear();
        }
        Ok(())
    }

    /// Keeps the successful trial in `memory` (a contradicted older success is set aside, and
    /// the oldest beyond `successes_kept` goes) and replays the successes into LTM; if the
    /// replay is abandoned, the successes and the ways aside are as they were.
    pub(super) fn learn_success(
        &mut self,
        memory: Vec<Experience>,
        trial: usize,
        shortened: Shortened,
    ) -> Result<()> {
        let success = StoredTrial {
            steps: memory,
            last_observation: None,
        };
        let kept = self.successes.clone();
        let (contradicted, compatible) = std::mem::take(&mut self.successes)
            .into_iter()
            .partition(|old| old.contradicts(&success));
        self.successes = compatible;
        self.successes.push(success);
        let excess = self
            .successes
            .len()
            .saturating_sub(self.config.successes_kept);
        self.successes.drain(..excess);
        if self.replay(trial, shortened)? == ReplayEnd::Abandoned {
            self.successes = kept;
        } else if let Some(new) = self.successes.last() {
            self.aside.succeeded(new);
            self.aside
                .set_aside(contradicted, self.config.successes_aside);
        }
        Ok(())
    }

    /// Replays the kept successes into LTM (the latest reports kept, up to [`KEPT_REPLAYS`]).
    fn replay(&mut self, trial: usize, shortened: Shortened) -> Result<ReplayEnd> {
        let successes = &self.successes;
        self.ltm_changes.bump();
        let report = replay_successes(&mut self.ltm, successes, self.config, trial, shortened)?;
        let end = report.end;
        if self.replays.len() == KEPT_REPLAYS {
            self.replays.pop_front();
        }
        self.replays.push_back(report);
        Ok(end)
    }
}
