//! Keepable changes: a changed maze whose optimal path shows the same sensations as an
//! earlier task's up to a decision that needs another action cannot be solved by one network
//! with the earlier task ([`crate::aliasing`]). Such a change is made observable by
//! changing a lamp where the paths part: a lamp added to (or taken from) a wall of the room of
//! that decision, or failing that of a decision before it, so that the new task's history
//! differs from the earlier one's before the decision that changes. Lamps are walls, so the
//! path itself stays as the change made it; only what the robot perceives on it changes.

use super::judge::{judge, judge_at};
use super::sketch::{Sketch, step};
use crate::aliasing::{PathEvent, path_conflict};
use crate::{Cell, Heading};

/// The earliest decision at which `path` aliases any of `earlier`.
fn first_alias(path: &[PathEvent], earlier: &[Vec<PathEvent>]) -> Option<usize> {
    earlier.iter().filter_map(|e| path_conflict(e, path)).min()
}

/// The sketch with one lamp changed in a wall of the cell `at`: each wall gets a lamp, each
/// lamp becomes plain wall, in the headings' fixed order (the caller's candidates already come
/// in a seeded order).
fn lamp_edits(sketch: &Sketch, at: (i32, i32)) -> impl Iterator<Item = Sketch> + '_ {
    Heading::ALL.into_iter().filter_map(move |h| {
        let wall = step(at, h, 1);
        let other = match sketch.cell(wall) {
            Cell::Wall => Cell::Lamp,
            Cell::Lamp => Cell::Wall,
            _ => return None,
        };
        let mut s = sketch.clone();
        s.set(wall, other);
        Some(s)
    })
}

/// A task the generator may keep: sound, at least one decision between start and goal, and
/// events unlike every earlier task's.
fn fresh(path: &[PathEvent], earlier: &[Vec<PathEvent>]) -> bool {
    path.len() >= 3 && !earlier.iter().any(|e| e == path)
}

/// `sketch` with lamps changed until its optimal path aliases none of `earlier` (and is still
/// [`fresh`]); `None` if no such change of lamps is found. Each round removes the earliest
/// alias without making another at or before it, so the rounds are at most the path's length.
pub fn tell_apart(sketch: &Sketch, earlier: &[Vec<PathEvent>]) -> Option<Sketch> {
    let mut s = sketch.clone();
    loop {
        let at = judge_at(&s)?;
        let path: Vec<PathEvent> = at.iter().map(|&(_, e, a)| (e, a)).collect();
        if !fresh(&path, earlier) {
            return None;
        }
        let Some(k) = first_alias(&path, earlier) else {
            return Some(s);
        };
        // Where the paths part first, then at the decisions before it.
        s = (0..=k).rev().find_map(|j| {
            lamp_edits(&s, at[j].0).find(|edited| {
                judge(edited).is_some_and(|p| {
                    fresh(&p, earlier) && first_alias(&p, earlier).is_none_or(|k2| k2 > k)
                })
            })
        })?;
    }
}
