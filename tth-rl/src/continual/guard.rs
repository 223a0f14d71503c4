//! The kept tasks' ways, guarded during a later task's search: while the running trial's
//! loop-erased history is a kept path's beginning and the robot sees what that path saw at
//! its next decision, the trial takes that path's action there.
//!
//! Why: a success that decides a kept path's history otherwise contradicts the path, so
//! [`TaskMemory`](super::TaskMemory) drops it (an old task's decision may not be overruled),
//! and the search, cleared by the success, finds the same kind of way again. On the lifelong
//! sequences of family seeds 1-10 every task not learned within 500 trials had found 7 to 56
//! successes, each contradicting a kept path (most at the same decision of the previous
//! task's path), and none kept. Guarded, the search spends its trials only on ways a network
//! can learn beside the kept ones: it parts from a kept way only where the robot sees
//! something that way did not see.
//!
//! The history is the one a stored success will have: decisions are erased as loops as
//! [`crate::loops::erase_loops`] erases them (the same place by odometry, facing the same way,
//! seeing the same). A loop that the guard made alone (every decision of it the kept ways')
//! shows that the kept actions get nowhere here (a way the changed maze blocks): the guard
//! lets go for the rest of the trial, and what the trial finds is judged as before. A loop
//! the search made (it wandered off and came back) is erased, and the guard goes on.

use crate::env::Odometry;
use crate::replay::StoredTrial;

/// One decision of the running trial's loop-erased history.
#[derive(Debug, Clone, PartialEq)]
struct Decision {
    observation: Vec<f64>,
    action: usize,
    pose: Option<Odometry>,
    /// The guard chose the action.
    guarded: bool,
}

/// The guard of one trial: the kept ways and the trial's loop-erased history so far.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Guard {
    ways: Vec<StoredTrial>,
    history: Vec<Decision>,
    /// A loop of guarded decisions only: no more guarding in this trial.
    released: bool,
}

impl Guard {
    /// A guard of `ways` for a trial that starts now; `None` if there is nothing to guard.
    pub(super) fn new(ways: &[StoredTrial]) -> Option<Self> {
        (!ways.is_empty()).then(|| Guard {
            ways: ways.to_vec(),
            history: Vec::new(),
            released: false,
        })
    }

    /// The action a kept way takes at this decision (`observation`, seen at `pose`), if the
    /// loop-erased history so far is that way's beginning.
    pub(super) fn action(&mut self, observation: &[f64], pose: Option<Odometry>) -> Option<usize> {
        if self.released {
            return None;
        }
        if let Some(pose) = pose {
            let earlier = self.history.iter().position(|d| {
                d.pose.is_some_and(|p| p.same_place(&pose)) && d.observation == observation
            });
            if let Some(at) = earlier {
                if self.history[at..].iter().all(|d| d.guarded) {
                    self.released = true;
                    return None;
                }
                self.history.truncate(at);
            }
        }
        let n = self.history.len();
        self.ways.iter().find_map(|way| {
            let next = way.steps.get(n)?;
            let same = next.observation == observation
                && way
                    .steps
                    .iter()
                    .zip(&self.history)
                    .all(|(s, d)| s.action == d.action && s.observation == d.observation);
            same.then_some(next.action)
        })
    }

    /// The decision made (`guarded`: the action [`Guard::action`] gave).
    pub(super) fn decided(
        &mut self,
        observation: &[f64],
        pose: Option<Odometry>,
        action: usize,
        guarded: bool,
    ) {
        if self.released {
            return;
        }
        self.history.push(Decision {
            observation: observation.to_vec(),
            action,
            pose,
            guarded,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::replay::Experience;

    fn way(steps: &[(f64, usize)]) -> StoredTrial {
        StoredTrial {
            steps: steps
                .iter()
                .map(|&(o, action)| Experience {
                    observation: vec![o],
                    action,
                    reward: 0.0,
                    terminal: false,
                })
                .collect(),
            last_observation: None,
        }
    }

    fn at(x: f64) -> Option<Odometry> {
        Some(Odometry {
            x,
            y: 0.0,
            heading: 0.0,
            resolution: 0.5,
        })
    }

    #[test]
    fn a_kept_way_is_followed_while_the_robot_sees_what_it_saw() {
        let mut g = Guard::new(&[way(&[(0.0, 1), (1.0, 2), (2.0, 3)])]).unwrap();
        assert_eq!(g.action(&[0.0], at(0.0)), Some(1));
        g.decided(&[0.0], at(0.0), 1, true);
        assert_eq!(g.action(&[1.0], at(1.0)), Some(2));
        g.decided(&[1.0], at(1.0), 2, true);
        // Something the way did not see: free, and from then on too.
        assert_eq!(g.action(&[5.0], at(2.0)), None);
        g.decided(&[5.0], at(2.0), 0, false);
        assert_eq!(g.action(&[2.0], at(3.0)), None);
        assert!(Guard::new(&[]).is_none());
    }

    #[test]
    fn a_loop_erased_back_into_the_way_is_guarded_and_a_loop_to_a_guarded_decision_frees() {
        let mut g = Guard::new(&[way(&[(0.0, 1), (1.0, 2), (2.0, 3)])]).unwrap();
        g.decided(&[0.0], at(0.0), 1, true);
        // Off the way at the second decision (the search chose), then back to it.
        assert_eq!(g.action(&[1.0], at(1.0)), Some(2));
        g.decided(&[1.0], at(1.0), 0, false);
        g.decided(&[7.0], at(5.0), 0, false);
        assert_eq!(g.action(&[1.0], at(1.0)), Some(2), "the loop is erased");
        g.decided(&[1.0], at(1.0), 2, true);
        // The guarded action alone led back to the same place: the guard lets go.
        assert_eq!(g.action(&[1.0], at(1.0)), None);
        g.decided(&[1.0], at(1.0), 0, false);
        assert_eq!(g.action(&[2.0], at(2.0)), None);
    }
}
