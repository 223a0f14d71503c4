//! Successes set aside: where a new success contradicts a kept one (the same observations and
//! actions up to a decision made otherwise), LTM cannot keep both, and the kept one leaves the
//! replay. On an aliased pair of mazes that is the original's way when the changed maze is
//! learned; dropped, nothing of it is left, and getting the original back is a search as long
//! as the first learning. So it is set aside instead (at most `successes_aside` of them, the
//! oldest dropped first: the memory is that many stored trials), and after a trial without
//! reward the next trial follows one of them, newest first, for as long as the robot sees
//! what it saw on it. If the world is the one it was found in, the trial earns reward there
//! and is an ordinary success: LTM learns it, and the success it contradicts goes aside in
//! turn. If not, it is one failed trial; each is tried once per failure streak (again only
//! after the next success), so a task where none fits pays at most `successes_aside` trials.
//!
//! A way set aside is a hypothesis the world confirms before LTM changes: nothing is replayed
//! from it until a trial has earned reward by it.

use crate::replay::StoredTrial;
use serde::{Deserialize, Serialize};

/// The successes set aside, oldest first, and which have been tried since the last success.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct Aside {
    successes: Vec<StoredTrial>,
    tried: Vec<bool>,
    /// A trial failed since the last success (or the last try): the next may try one.
    failed: bool,
}

/// A way set aside being followed in the running trial.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Follow {
    way: StoredTrial,
    at: usize,
}

impl Follow {
    /// The action the way took at its next decision, if the robot sees what it saw there; once
    /// it does not (or the way is over), `None` from then on.
    pub(super) fn action(&mut self, observation: &[f64]) -> Option<usize> {
        let step = self.way.steps.get(self.at)?;
        if step.observation.as_slice() != observation {
            self.at = self.way.steps.len();
            return None;
        }
        self.at += 1;
        Some(step.action)
    }
}

impl Aside {
    /// The successes set aside, oldest first.
    pub(super) fn successes(&self) -> &[StoredTrial] {
        &self.successes
    }

    /// Sets `contradicted` aside (the newest last), keeping at most `bound`.
    pub(super) fn set_aside(&mut self, contradicted: Vec<StoredTrial>, bound: usize) {
        for way in contradicted {
            self.successes.push(way);
            self.tried.push(false);
        }
        let excess = self.successes.len().saturating_sub(bound);
        self.successes.drain(..excess);
        self.tried.drain(..excess);
    }

    /// A success LTM took: a way set aside that is the same way goes (LTM has it again), and
    /// every other may be tried again after the next failure.
    pub(super) fn succeeded(&mut self, success: &StoredTrial) {
        let same = |way: &StoredTrial| {
            way.steps.len() == success.steps.len()
                && way.shared_decisions(success) == way.steps.len()
        };
        self.successes.retain(|w| !same(w));
        self.tried = vec![false; self.successes.len()];
        self.failed = false;
    }

    /// A trial ended without reward.
    pub(super) fn failed(&mut self) {
        self.failed = true;
    }

    /// After a failure, the newest way not tried since the last success that starts where this
    /// trial starts (the same first observation), to follow in this trial.
    pub(super) fn candidate(&mut self, first: &[f64]) -> Option<Follow> {
        if !self.failed {
            return None;
        }
        let i = (0..self.successes.len()).rev().find(|&i| {
            !self.tried[i]
                && self.successes[i]
                    .steps
                    .first()
                    .is_some_and(|s| s.observation.as_slice() == first)
        })?;
        self.tried[i] = true;
        self.failed = false;
        Some(Follow {
            way: self.successes[i].clone(),
            at: 0,
        })
    }

    /// Forgets every way (the observations changed shape: none can be followed).
    pub(super) fn clear(&mut self) {
        *self = Aside::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::replay::Experience;

    fn way(actions: &[usize]) -> StoredTrial {
        StoredTrial {
            steps: actions
                .iter()
                .enumerate()
                .map(|(k, &action)| Experience {
                    observation: vec![k as f64],
                    action,
                    reward: if k + 1 == actions.len() { 1.0 } else { 0.0 },
                    terminal: k + 1 == actions.len(),
                })
                .collect(),
            last_observation: None,
        }
    }

    #[test]
    fn ways_are_tried_newest_first_once_per_failure_and_again_after_a_success() {
        let mut aside = Aside::default();
        aside.set_aside(vec![way(&[0, 1]), way(&[0, 2]), way(&[1, 1])], 2);
        assert_eq!(aside.successes(), &[way(&[0, 2]), way(&[1, 1])]);
        // Nothing is tried before a failure.
        assert!(aside.candidate(&[0.0]).is_none());
        aside.failed();
        let mut follow = aside.candidate(&[0.0]).unwrap();
        assert_eq!(follow.way, way(&[1, 1]));
        // One try per failure.
        assert!(aside.candidate(&[0.0]).is_none());
        assert_eq!(follow.action(&[0.0]), Some(1));
        assert_eq!(follow.action(&[5.0]), None);
        assert_eq!(follow.action(&[1.0]), None, "left for good");
        aside.failed();
        assert_eq!(aside.candidate(&[0.0]).unwrap().way, way(&[0, 2]));
        aside.failed();
        assert!(aside.candidate(&[0.0]).is_none(), "each once per streak");
        // A success by one of them takes it out; the other may be tried again.
        aside.succeeded(&way(&[1, 1]));
        assert_eq!(aside.successes(), &[way(&[0, 2])]);
        aside.failed();
        assert!(aside.candidate(&[3.0]).is_none(), "starts elsewhere");
        assert_eq!(aside.candidate(&[0.0]).unwrap().way, way(&[0, 2]));
        aside.set_aside(vec![way(&[2])], 0);
        assert!(aside.successes().is_empty());
    }
}
