//! Solvable or aliased: whether one network that sees the events (the observation history up
//! to each decision) can follow the optimal paths of several mazes at once. Two tasks alias
//! when their paths show the same sensations up to a decision that needs different actions:
//! no greedy policy on the history, whatever it remembers, can take both. A set of tasks is
//! solvable exactly when no pair of them aliases (a policy on histories is then the union of
//! the paths' prefixes, which agree wherever two of them meet).
//!
//! The rule is `tth_rl::imitation::first_conflict`, the one `Demonstration::conflict_with`
//! uses, applied to the grid planner's events, so the check, the sweeps and the learners agree.

use super::grid::Maze;
use super::plan::plan;
use crate::vocab::{Action, Sensation};
use serde::{Deserialize, Serialize};
use tth_rl::imitation::first_conflict;

/// One significant event of an optimal path: what is perceived and what the teacher does.
pub type PathEvent = (Sensation, Action);

/// The first decision two tasks take differently after the same history.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Conflict {
    /// The tasks' places in the list checked (`first < second`).
    pub first: usize,
    pub second: usize,
    /// The decision's place on both paths (0: the start's event).
    pub decision: usize,
    /// The events both paths share before it.
    pub history: Vec<PathEvent>,
    /// What both perceive at the decision.
    pub sensation: Sensation,
    /// The first task's action there, and the second's.
    pub actions: [Action; 2],
}

/// Where two paths of events decide the same history differently ([`first_conflict`] on the
/// one-hot sensations the learners see); `None` if they part on a sensation first, or agree.
pub fn path_conflict(a: &[PathEvent], b: &[PathEvent]) -> Option<usize> {
    let hot = |p: &[PathEvent]| -> Vec<([f64; 4], usize)> {
        p.iter().map(|(s, a)| (s.one_hot(), a.index())).collect()
    };
    let (ha, hb) = (hot(a), hot(b));
    first_conflict(
        ha.iter().map(|(o, a)| (o.as_slice(), *a)),
        hb.iter().map(|(o, a)| (o.as_slice(), *a)),
    )
}

/// Every aliased pair of `paths`, in pair order (`(0, 1)`, `(0, 2)`, ..., `(1, 2)`, ...): empty
/// if one network on the events can solve them all.
pub fn conflicts(paths: &[Vec<PathEvent>]) -> Vec<Conflict> {
    let mut found = Vec::new();
    for (i, a) in paths.iter().enumerate() {
        for (j, b) in paths.iter().enumerate().skip(i + 1) {
            if let Some(k) = path_conflict(a, b) {
                found.push(Conflict {
                    first: i,
                    second: j,
                    decision: k,
                    history: a[..k].to_vec(),
                    sensation: a[k].0,
                    actions: [a[k].1, b[k].1],
                });
            }
        }
    }
    found
}

/// The events of a maze's optimal path; `None` when no goal can be reached.
pub fn path_events(maze: &Maze) -> Option<Vec<PathEvent>> {
    Some(
        plan(maze)?
            .iter()
            .map(|e| (e.sensation, e.action))
            .collect(),
    )
}

/// The verdict on a list of mazes.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Aliasing {
    /// One network on the events can solve every task.
    pub solvable: bool,
    /// Pairs checked, and how many alias.
    pub pairs: usize,
    pub aliased_pairs: usize,
    /// The first aliased pair's conflict, if any.
    pub conflict: Option<Conflict>,
}

impl Aliasing {
    /// The verdict on these paths.
    pub fn of_paths(paths: &[Vec<PathEvent>]) -> Aliasing {
        let found = conflicts(paths);
        let n = paths.len();
        Aliasing {
            solvable: found.is_empty(),
            pairs: n * n.saturating_sub(1) / 2,
            aliased_pairs: found.len(),
            conflict: found.into_iter().next(),
        }
    }

    /// The verdict on these mazes' optimal paths; `Err(i)` if maze `i` has no way to a goal.
    pub fn of_mazes(mazes: &[Maze]) -> Result<Aliasing, usize> {
        let paths = mazes
            .iter()
            .enumerate()
            .map(|(i, m)| path_events(m).ok_or(i))
            .collect::<Result<Vec<_>, usize>>()?;
        Ok(Aliasing::of_paths(&paths))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Action::{MoveForward as F, Stop, TurnLeft as L, TurnRight as R};
    use Sensation::{LightAhead as A, LightLeft as Ll, NoLight as N};

    #[test]
    fn paths_that_part_on_a_sensation_never_alias() {
        let a = vec![(N, F), (Ll, L), (A, Stop)];
        let b = vec![(N, F), (N, R), (A, Stop)];
        assert_eq!(path_conflict(&a, &b), None);
        assert!(Aliasing::of_paths(&[a.clone(), b]).solvable);
        // The same path twice is one task.
        assert!(Aliasing::of_paths(&[a.clone(), a]).solvable);
    }

    #[test]
    fn the_first_decision_taken_otherwise_after_the_same_history_is_reported() {
        let a = vec![(N, F), (Ll, L), (N, R), (A, Stop)];
        let b = vec![(N, F), (Ll, L), (N, L), (A, Stop)];
        let c = vec![(A, F), (A, Stop)];
        let v = Aliasing::of_paths(&[c, a, b]);
        assert!(!v.solvable);
        assert_eq!((v.pairs, v.aliased_pairs), (3, 1));
        let k = v.conflict.unwrap();
        assert_eq!((k.first, k.second, k.decision), (1, 2, 2));
        assert_eq!(k.history, vec![(N, F), (Ll, L)]);
        assert_eq!((k.sensation, k.actions), (N, [R, L]));
    }

    #[test]
    fn a_path_that_stops_where_another_goes_on_aliases() {
        let a = vec![(N, F), (A, Stop)];
        let b = vec![(N, F), (A, L), (N, Stop)];
        assert_eq!(path_conflict(&a, &b), Some(1));
    }
}
