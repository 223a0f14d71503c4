//! A systematic search for the continual learner: which actions, after exactly this history of
//! the trial (every observation and action since the reset), ended a trial without reward, and
//! which went on. The paper's short-term memory keeps track of unsuccessful actions in a
//! network, where a failure only lowers a utility (and does nothing to a utility already
//! zero, as every utility of a fresh network is); so the only way it has to try an action
//! no memory favours is the minimum probability, and the chance of finding `k` new decisions
//! in one trial falls like that probability to the power `k`. Remembering the failures
//! themselves makes the search systematic:
//!
//! - an action that ended a trial without reward after this history is not tried there again
//!   (while another is left);
//! - an action after which the trial went on is preferred to actions not tried yet, so that
//!   a trial follows the known way to the first decision not yet solved (depth first);
//! - when every action after a history has failed, the action that led to that history
//!   failed too.
//!
//! Where the task reports the robot's odometry, a history is what the robot can know at the
//! decision: the trial's history with its loops erased. Under the paper's trial rule a wrong
//! turn does not end the trial, so two trials almost never share their whole history, and a
//! memory keyed by it never meets a failure again. A decision made where an earlier decision of
//! the kept history was made (the same place by odometry, facing the same way, seeing the same:
//! [`Odometry::same_place`], as [`crate::loops`] erases a success's loops) closes a loop: the
//! action that closed it led back to an ancestor, so no simple way to the goal takes it after
//! that history, and it counts as failed there (with everything that led only to failures
//! since the ancestor); the history is then the ancestor's again. The search becomes a depth
//! first search over the robot's loop-free ways, and a failure after a way is remembered for
//! every trial that comes that way, however it wandered before.
//!
//! What ended a trial by the task's own logic (a `stop` outside the goal, a collision) is a
//! fact of the place, not of the way there: in a maze that stays as it is, the same action at
//! the same place, facing the same way and seeing the same, ends the same. Where the task
//! reports odometry, such an ending is remembered for the place as well (`Spot`), so that
//! every way that comes there knows it; a way that wandered before is no longer a new
//! history for it. A budget running out is not such a fact (the wandering before it made it),
//! so it is remembered for the history only.
//!
//! A success clears the memory (the learner's long-term memory has then learned from it, and
//! the short-term one starts again as its copy). Histories are kept as 64-bit hashes of the
//! observations' bits and the actions, and the memory holds at most `capacity` of them: when
//! it is full it starts again empty, so a long search is bounded in memory, not in length.

use crate::env::Odometry;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The most actions the memory can tell apart (one bit each).
pub const MAX_ACTIONS: usize = 64;

/// What is known about the actions after one history.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
struct Known {
    /// Actions that ended a trial without reward (or led only to such ends).
    failed: u64,
    /// Actions after which the trial went on.
    went_on: u64,
}

/// Where a decision of the running trial was made: the history's hash before its
/// observation, the observation's own hash, and the robot's odometry.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Place {
    before: u64,
    seen: u64,
    pose: Odometry,
}

/// A place of a trial (by odometry, relative to the start the trial was reset to) and the
/// actions that ended a trial there by the task's own logic without reward.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Spot {
    /// The start state of the trials it was met in (odometry is relative to it).
    frame: usize,
    seen: u64,
    pose: Odometry,
    failed: u64,
}

/// The search memory of one learner.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SearchMemory {
    actions: usize,
    capacity: usize,
    known: BTreeMap<u64, Known>,
    /// The running trial: the hash of its history so far, and each decision's history hash
    /// and action.
    history: u64,
    path: Vec<(u64, usize)>,
    /// The places of the decisions in `path` (and of the one being made), while the task
    /// reports odometry. Only within a trial (a trial starts with none), so not saved: a
    /// checkpoint is taken between trials.
    #[serde(skip)]
    places: Vec<Place>,
    /// Places where actions ended a trial without reward, whatever the way there.
    spots: Vec<Spot>,
    /// The running trial's start state, and the spot of the decision being made.
    frame: usize,
    #[serde(skip)]
    spot: Option<usize>,
    /// Key decisions by their place (where the task reports odometry) rather than by the
    /// loop-erased history.
    by_place: bool,
}

/// Mixed with a spot's index to make its key (so that place keys and history hashes differ).
const PLACE_TAG: u64 = 0x504C_4143_4500_0000;

/// Mixes `value` into the running hash `h` (the finaliser of SplitMix64 after an add).
fn mix(h: u64, value: u64) -> u64 {
    let mut z = h.wrapping_add(value).wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl SearchMemory {
    /// An empty memory for `actions` actions (at most [`MAX_ACTIONS`]) holding at most
    /// `capacity` histories.
    pub fn new(actions: usize, capacity: usize) -> Self {
        assert!(
            (1..=MAX_ACTIONS).contains(&actions),
            "the search memory handles 1 to {MAX_ACTIONS} actions, not {actions}"
        );
        SearchMemory {
            actions,
            capacity: capacity.max(1),
            known: BTreeMap::new(),
            history: 0,
            path: Vec::new(),
            places: Vec::new(),
            spots: Vec::new(),
            frame: 0,
            spot: None,
            by_place: false,
        }
    }

    /// The same memory keying decisions by their place where the task reports odometry
    /// ([`SearchConfig::by_place`](crate::continual::SearchConfig::by_place)).
    pub fn by_place(mut self, by_place: bool) -> Self {
        self.by_place = by_place;
        self
    }

    fn all(&self) -> u64 {
        if self.actions == MAX_ACTIONS {
            u64::MAX
        } else {
            (1u64 << self.actions) - 1
        }
    }

    /// Histories and places with something known.
    pub fn len(&self) -> usize {
        self.known.len() + self.spots.len()
    }

    /// Whether nothing is known.
    pub fn is_empty(&self) -> bool {
        self.known.is_empty() && self.spots.is_empty()
    }

    /// Forgets everything (after a success).
    pub fn clear(&mut self) {
        self.known.clear();
        self.spots.clear();
        self.start();
    }

    /// A trial starts: its history is empty.
    pub fn start(&mut self) {
        self.history = 0;
        self.path.clear();
        self.places.clear();
        self.spot = None;
    }

    /// A trial starts from the task's start state `start` (the places a task's odometry
    /// gives are relative to it).
    pub fn start_from(&mut self, start: usize) {
        self.start();
        self.frame = start;
    }

    /// The observation the next decision is made on (in a task without odometry).
    pub fn observe(&mut self, observation: &[f64]) {
        self.observe_at(observation, None);
    }

    /// The observation the next decision is made on, and where the robot is by its own
    /// odometry (`None` where the task has none). A decision at the place of an earlier
    /// decision of the kept history, seeing the same, closes a loop: the action that closed
    /// it has failed after its history, and the history is the earlier decision's again.
    pub fn observe_at(&mut self, observation: &[f64], pose: Option<Odometry>) {
        // +0.0 and -0.0 are one observation.
        let bits = || observation.iter().map(|v| (v + 0.0).to_bits());
        if let Some(pose) = pose.filter(|_| self.places.len() == self.path.len()) {
            let seen = bits().fold(0, mix);
            let earlier = self
                .places
                .iter()
                .position(|p| p.seen == seen && p.pose.same_place(&pose));
            if let Some(at) = earlier {
                self.fail_back_to(at);
                self.history = self.places[at].before;
                self.path.truncate(at);
                self.places.truncate(at);
            }
            self.places.push(Place {
                before: self.history,
                seen,
                pose,
            });
            self.spot = Some(self.spot_of(seen, pose));
            if self.by_place {
                // The decision is known by its place alone: the history is the place's.
                self.history = mix(PLACE_TAG, self.spot.unwrap_or(0) as u64);
                return;
            }
        } else {
            // A decision without a pose: loops and places can no longer be told.
            self.places.clear();
            self.spot = None;
        }
        self.history = bits().fold(self.history, mix);
    }

    /// The spot of the place `pose` seeing `seen` in this trial's frame (a new one if it is
    /// not known yet; all are forgotten when `capacity` are known).
    fn spot_of(&mut self, seen: u64, pose: Odometry) -> usize {
        let frame = self.frame;
        let found = self
            .spots
            .iter()
            .position(|s| s.frame == frame && s.seen == seen && s.pose.same_place(&pose));
        found.unwrap_or_else(|| {
            if self.spots.len() >= self.capacity {
                // Place keys name spots by index: both go together.
                self.spots.clear();
                self.known.clear();
            }
            self.spots.push(Spot {
                frame,
                seen,
                pose,
                failed: 0,
            });
            self.spots.len() - 1
        })
    }

    /// The last decision led back to the place of decision `at`: its action failed, and so
    /// does every action since `at` that led only to failures.
    fn fail_back_to(&mut self, at: usize) {
        let all = self.all();
        for k in (at..self.path.len()).rev() {
            let (history, action) = self.path[k];
            let known = self.entry(history);
            known.failed |= 1 << action;
            if known.failed & all != all {
                break;
            }
        }
    }

    /// Restricts a choice's `weights` (one per action, not all zero) after the current
    /// history: failed actions get weight 0; if an action went on (and has not failed) only
    /// such actions keep their weight; an action left with no weight that may still be tried
    /// gets the smallest positive weight there is, so that restricting never leaves nothing
    /// to choose. If every action has failed, the weights are left as they are.
    pub fn restrict(&self, weights: &mut [f64]) {
        let known = self.known.get(&self.history).copied().unwrap_or_default();
        let at_spot = self.spot.map_or(0, |i| self.spots[i].failed);
        let open = self.all() & !(known.failed | at_spot);
        if open == 0 {
            return;
        }
        let preferred = known.went_on & open;
        let allowed = if preferred != 0 { preferred } else { open };
        let mut any = false;
        for (a, w) in weights.iter_mut().enumerate() {
            if allowed & (1 << a) == 0 {
                *w = 0.0;
            } else {
                any |= *w > 0.0;
            }
        }
        if !any {
            for (a, w) in weights.iter_mut().enumerate() {
                if allowed & (1 << a) != 0 {
                    *w = f64::MIN_POSITIVE;
                }
            }
        }
    }

    /// The action taken at the current history, and whether the trial went on after it.
    pub fn acted(&mut self, action: usize, went_on: bool) {
        debug_assert!(action < self.actions);
        if went_on {
            self.entry(self.history).went_on |= 1 << action;
        }
        self.path.push((self.history, action));
        self.history = mix(self.history, u64::MAX - action as u64);
        if self.places.len() != self.path.len() {
            self.places.clear();
        }
    }

    /// The trial ended without reward: its last action failed, and so does every action that
    /// led only to failures.
    pub fn failed(&mut self) {
        self.failed_by(false);
    }

    /// [`SearchMemory::failed`], and if the task's own logic ended the trial (`terminated`:
    /// a `stop` outside the goal, a collision, not a budget), the last action failed at its
    /// place as well, for every way that comes there.
    pub fn failed_by(&mut self, terminated: bool) {
        if terminated
            && !self.by_place
            && let (Some(&(_, action)), Some(&spot)) = (self.path.last(), self.spot.as_ref())
        {
            self.spots[spot].failed |= 1 << action;
        }
        if self.by_place && !terminated && self.spot.is_some() {
            // A budget ran out: no action of the way is to blame (the loops on it are
            // failed already), and the places it reached stay open.
            self.path.clear();
            self.places.clear();
            return;
        }
        let all = self.all();
        while let Some((history, action)) = self.path.pop() {
            let known = self.entry(history);
            known.failed |= 1 << action;
            if known.failed & all != all {
                break;
            }
        }
        self.places.truncate(self.path.len());
    }

    fn entry(&mut self, history: u64) -> &mut Known {
        if self.known.len() >= self.capacity && !self.known.contains_key(&history) {
            self.known.clear();
        }
        self.known.entry(history).or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn weights_after(memory: &mut SearchMemory, steps: &[(f64, usize)], obs: f64) -> Vec<f64> {
        memory.start();
        for &(o, a) in steps {
            memory.observe(&[o]);
            memory.acted(a, true);
        }
        memory.observe(&[obs]);
        let mut w = vec![0.5, 0.2, 0.0, 0.3];
        memory.restrict(&mut w);
        w
    }

    #[test]
    fn failures_are_not_repeated_and_the_way_on_is_preferred() {
        let mut m = SearchMemory::new(4, 100);
        // Trial 1: after observation 1, action 0 went on; after (1, 0) and observation 2,
        // action 0 failed.
        m.start();
        m.observe(&[1.0]);
        m.acted(0, true);
        m.observe(&[2.0]);
        m.acted(0, false);
        m.failed();
        // At the first decision only the action that went on is left.
        assert_eq!(weights_after(&mut m, &[], 1.0), vec![0.5, 0.0, 0.0, 0.0]);
        // At the second, action 0 is out, the rest keep their weights.
        assert_eq!(
            weights_after(&mut m, &[(1.0, 0)], 2.0),
            vec![0.0, 0.2, 0.0, 0.3]
        );
        // Another history (another observation first) knows nothing.
        assert_eq!(
            weights_after(&mut m, &[(3.0, 0)], 2.0),
            vec![0.5, 0.2, 0.0, 0.3]
        );
        // A weight-less action that may be tried keeps a sliver.
        let mut m2 = m.clone();
        for a in [1, 3] {
            m2.start();
            m2.observe(&[1.0]);
            m2.acted(0, true);
            m2.observe(&[2.0]);
            m2.acted(a, false);
            m2.failed();
        }
        let w = weights_after(&mut m2, &[(1.0, 0)], 2.0);
        assert_eq!(w, vec![0.0, 0.0, f64::MIN_POSITIVE, 0.0]);
    }

    #[test]
    fn an_exhausted_history_fails_the_action_that_led_there() {
        let mut m = SearchMemory::new(2, 100);
        for a in 0..2 {
            m.start();
            m.observe(&[1.0]);
            m.acted(1, true);
            m.observe(&[2.0]);
            m.acted(a, false);
            m.failed();
        }
        // Both actions after (1, 1) failed: action 1 at the start failed with them.
        m.start();
        m.observe(&[1.0]);
        let mut w = vec![0.4, 0.6];
        m.restrict(&mut w);
        assert_eq!(w, vec![0.4, 0.0]);
        // And when everything failed, the choice is left alone.
        m.acted(0, false);
        m.failed();
        m.start();
        m.observe(&[1.0]);
        let mut w = vec![0.4, 0.6];
        m.restrict(&mut w);
        assert_eq!(w, vec![0.4, 0.6]);
    }

    fn at(x: f64, quarter_turns: i32) -> Option<Odometry> {
        Some(Odometry {
            x,
            y: 0.0,
            heading: f64::from(quarter_turns) * std::f64::consts::FRAC_PI_2,
            resolution: 0.5,
        })
    }

    fn weights_at(m: &SearchMemory) -> Vec<f64> {
        let mut w = vec![0.25; 4];
        m.restrict(&mut w);
        w
    }

    #[test]
    fn by_place_a_failure_is_known_on_every_way_there_and_loops_fail_what_closed_them() {
        let mut m = SearchMemory::new(4, 100).by_place(true);
        // Trial 1: at A (x 0) action 0 goes on to B (x 1), where action 3 (`stop`) ends the
        // trial without reward.
        m.start_from(0);
        m.observe_at(&[1.0], at(0.0, 0));
        m.acted(0, true);
        m.observe_at(&[2.0], at(1.0, 0));
        m.acted(3, false);
        m.failed_by(true);
        // Trial 2 comes to B another way: at A action 1 turns (a new heading), action 2
        // turns back (A again: a loop, so action 2 after the turn fails), then action 0 to B.
        m.start_from(0);
        m.observe_at(&[1.0], at(0.0, 0));
        assert_eq!(
            weights_at(&m),
            [0.25, 0.0, 0.0, 0.0],
            "the way on is preferred"
        );
        m.acted(1, true);
        m.observe_at(&[3.0], at(0.0, 1));
        m.acted(2, true);
        m.observe_at(&[1.0], at(0.0, 0));
        m.acted(0, true);
        m.observe_at(&[2.0], at(1.0, 0));
        // `stop` failed at B, whatever the way there was.
        assert_eq!(weights_at(&m), [0.25, 0.25, 0.25, 0.0]);
        // The budget runs out: no action is to blame.
        m.acted(0, true);
        m.failed_by(false);
        m.start_from(0);
        m.observe_at(&[3.0], at(0.0, 1));
        // After the turn at A, turning back (which closed a loop) is out.
        assert_eq!(weights_at(&m), [0.25, 0.25, 0.0, 0.25]);
        // Another start state is another frame: nothing is known there yet.
        m.start_from(1);
        m.observe_at(&[2.0], at(1.0, 0));
        assert_eq!(weights_at(&m), [0.25; 4]);
        // Without odometry, histories are the whole trial's, as before.
        m.start_from(0);
        m.observe(&[2.0]);
        assert_eq!(weights_at(&m), [0.25; 4]);
    }

    #[test]
    fn by_history_loops_are_erased_and_task_endings_are_known_by_place() {
        let mut m = SearchMemory::new(4, 100);
        m.start_from(0);
        m.observe_at(&[1.0], at(0.0, 0));
        m.acted(1, true);
        m.observe_at(&[3.0], at(0.0, 1));
        m.acted(2, true);
        // Back at the first place: the history is the first decision's again, and the turn
        // back after the turn failed.
        m.observe_at(&[1.0], at(0.0, 0));
        assert_eq!(weights_at(&m), [0.0, 0.25, 0.0, 0.0]);
        m.acted(1, true);
        m.observe_at(&[3.0], at(0.0, 1));
        assert_eq!(weights_at(&m), [0.25, 0.25, 0.0, 0.25]);
        m.acted(3, false);
        m.failed_by(true);
        // `stop` after the turn is out at that place, reached by another history too.
        m.start_from(0);
        m.observe_at(&[5.0], at(2.0, 0));
        m.acted(0, true);
        m.observe_at(&[3.0], at(0.0, 1));
        assert_eq!(weights_at(&m), [0.25, 0.25, 0.25, 0.0]);
    }

    #[test]
    fn the_memory_is_bounded_and_cleared() {
        let mut m = SearchMemory::new(4, 3);
        for o in 0..10 {
            m.start();
            m.observe(&[o as f64]);
            m.acted(0, false);
            m.failed();
            assert!(m.len() <= 3);
        }
        m.clear();
        assert!(m.is_empty());
    }
}
