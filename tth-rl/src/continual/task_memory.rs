//! One kept way per task, for a learner told where its tasks end (a lifelong sequence): at
//! the end of each task its way is kept (the driver gives its solved greedy path with the
//! detours cut, [`shortest_way`](super::shortest_way)), and LTM replays every kept way
//! together, so that an earlier task the task's own successes made LTM forget comes back.
//!
//! Why: the successes the learner keeps while it learns ([`ContinualConfig::successes_kept`])
//! are the trials that found the reward, detours and all. On the lifelong sequences of
//! generated mazes (family seeds 1-10, 8 tasks, every pair solvable by one network) such a
//! trial often shares an earlier task's way and then turns otherwise where that way goes on
//! (a wrong turn it came back from), so it contradicts the earlier success, which is
//! dropped: LTM keeps nothing of the old task. A greedy path can live through detours too,
//! and a later task's successes then depart from it inside one, at a decision the old task
//! never needed; the way cut from it has none, and on a solvable sequence the tasks' ways
//! rarely contradict one another.
//!
//! Memory: one stored path per task (its decisions' observations, actions and rewards), at
//! most `capacity` tasks (the oldest goes beyond). A path contradicted by a newer task's
//! (an aliased pair: no network on the events can follow both) goes, as a contradicted
//! success does.
//!
//! [`ContinualConfig::successes_kept`]: super::ContinualConfig::successes_kept

use super::learner::ContinualLearner;
use super::ltm_replay::{ReplayReport, Shortened, replay_successes};
use crate::error::Result;
use crate::replay::StoredTrial;
use serde::{Deserialize, Serialize};

/// The most tasks a [`TaskMemory`] may keep.
pub const MAX_TASKS_KEPT: usize = 1024;

/// The solved greedy path of each task learned so far, oldest first, at most `capacity`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskMemory {
    capacity: usize,
    paths: Vec<StoredTrial>,
}

impl TaskMemory {
    /// An empty memory of at most `capacity` tasks (1 to [`MAX_TASKS_KEPT`], clamped).
    pub fn new(capacity: usize) -> Self {
        TaskMemory {
            capacity: capacity.clamp(1, MAX_TASKS_KEPT),
            paths: Vec::new(),
        }
    }

    /// The kept paths, oldest first.
    pub fn paths(&self) -> &[StoredTrial] {
        &self.paths
    }

    /// The decisions stored, all tasks together.
    pub fn decisions(&self) -> usize {
        self.paths.iter().map(|p| p.steps.len()).sum()
    }

    /// The kept paths as perceived with input columns added in mid-life (zeros: the new
    /// sensation was not there when they were taken), `width` inputs in all.
    pub fn widen(&mut self, width: usize) {
        for e in self.paths.iter_mut().flat_map(|p| &mut p.steps) {
            e.observation.resize(width, 0.0);
        }
    }

    /// Keeps `path`, the way that solves the task just learned: earlier paths it
    /// contradicts go, and the oldest beyond the capacity. For a task learned before any
    /// trial (imitation and bootstrapping): nothing to replay into yet.
    pub fn keep(&mut self, path: StoredTrial) {
        self.paths.retain(|old| !old.contradicts(&path));
        self.paths.push(path);
        let excess = self.paths.len().saturating_sub(self.capacity);
        self.paths.drain(..excess);
    }

    /// After a success within a task: the successes the learner keeps that contradict a kept
    /// task's path go (on a solvable sequence they took a wrong turn on an old way and came
    /// back), and LTM replays every kept path with the successes left, so that what the
    /// success taught LTM at an old task's decisions is undone there; STM becomes a copy of
    /// the new LTM. Nothing to do before the first task is kept.
    pub fn protect(
        &self,
        learner: &mut ContinualLearner,
        trial: usize,
    ) -> Result<Option<ReplayReport>> {
        if self.paths.is_empty() {
            return Ok(None);
        }
        let paths = &self.paths;
        let successes = learner.successes_mut();
        successes.retain(|s| !paths.iter().any(|p| p.contradicts(s)));
        let mut all = paths.clone();
        all.extend(successes.iter().cloned());
        let config = learner.config;
        let report =
            replay_successes(learner.ltm_mut(), &all, config, trial, Shortened::default())?;
        learner.copy_ltm_to_stm()?;
        Ok(Some(report))
    }

    /// Keeps `path` ([`TaskMemory::keep`]) and replays every kept path into `learner`'s LTM;
    /// STM becomes a copy of the new LTM. If the replay is abandoned, LTM stays as it was and
    /// the memory too.
    pub fn end_task(
        &mut self,
        learner: &mut ContinualLearner,
        path: StoredTrial,
        trial: usize,
    ) -> Result<ReplayReport> {
        let kept = self.paths.clone();
        self.keep(path);
        let config = learner.config;
        let report = replay_successes(
            learner.ltm_mut(),
            &self.paths,
            config,
            trial,
            Shortened::default(),
        )?;
        if report.end == super::ReplayEnd::Abandoned {
            self.paths = kept;
        }
        learner.copy_ltm_to_stm()?;
        Ok(report)
    }
}
