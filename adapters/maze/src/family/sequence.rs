//! Lifelong sequences: a family's original maze, then change after change, the goal, a wall
//! and the start moved in turn, each made to the maze before it (read back from its grid), so
//! that a learner meets task A, then B, then C... Every task's optimal event sequence differs
//! from every earlier task's, and keeps at least one decision; on request (`observable`), no
//! two tasks alias, so one network on the events can keep them all.

use super::change::{goal_moved, start_moved, wall_moved};
use super::generate::{Change, GenError, GenSpec, generate_family};
use super::judge::judge;
use super::kind::GoalLamp;
use super::kind::Kind;
use super::observable::tell_apart;
use super::route::retrace;
use super::sketch::{Frame, Sketch, step};
use super::streams;
use crate::{Cell, Maze};
use rand_chacha::ChaCha8Rng;
use std::cell::RefCell;

/// The change made to reach task `k` (1-based: task 0 is the original): goal, wall, start,
/// goal, ...
pub fn change_of_task(k: usize) -> Change {
    Change::ALL[(k - 1) % Change::ALL.len()]
}

/// The goal's lamp as it is in `sketch` (ahead of, beside or away from a robot arriving at
/// the goal), so that a moved goal is lit like the one before.
fn goal_style(sketch: &Sketch) -> GoalLamp {
    let Some(arrival) = sketch.exits(sketch.goal).first().map(|h| h.left().left()) else {
        return GoalLamp::Dark;
    };
    let lamp = |h| sketch.cell(step(sketch.goal, h, 1)) == Cell::Lamp;
    if lamp(arrival) {
        GoalLamp::Ahead
    } else if lamp(arrival.left()) || lamp(arrival.right()) {
        GoalLamp::Beside
    } else {
        GoalLamp::Dark
    }
}

/// Draws of a whole sequence's changes tried before giving up on an observable sequence (one
/// sequence in 360 of every kind, 4-16 events, seeds 1-10 and 8 tasks needs a second).
const SEQUENCE_ATTEMPTS: u64 = 8;

/// The sketches of a sequence from `original` (task 0 first) and the change that made each
/// later one, drawn from `rng`; `None` if some task finds no change.
fn changes_from(
    original: &Maze,
    tasks: usize,
    observable: bool,
    rng: &mut ChaCha8Rng,
) -> Option<(Vec<Sketch>, Vec<Change>)> {
    let mut sketches = vec![Sketch::from_maze(original)];
    let mut seen = vec![judge(&sketches[0])?];
    let mut changes = Vec::new();
    for k in 1..tasks {
        let route = retrace(sketches.last().expect("one at least"))?;
        // The candidate the change keeps: as drawn, or with its lamps changed until it aliases
        // no earlier task (kept here, as `accept` only answers yes or no).
        let kept: RefCell<Option<Sketch>> = RefCell::new(None);
        let fresh = |s: &Sketch| {
            let taken = if observable {
                tell_apart(s, &seen)
            } else {
                judge(s)
                    .is_some_and(|ev| ev.len() >= 3 && !seen.contains(&ev))
                    .then(|| s.clone())
            };
            let ok = taken.is_some();
            *kept.borrow_mut() = taken;
            ok
        };
        // The change in turn; if it finds no candidate, the next ones in turn.
        let change = (0..Change::ALL.len())
            .map(|i| change_of_task(k + i))
            .find(|&change| {
                match change {
                    Change::Goal => goal_moved(&route, goal_style(&route.sketch), rng, &fresh),
                    Change::Wall => wall_moved(&route, rng, &fresh),
                    Change::Start => start_moved(&route, rng, &fresh),
                }
                .is_some()
            })?;
        let next = kept.into_inner()?;
        seen.push(judge(&next)?);
        sketches.push(next);
        changes.push(change);
    }
    Some((sketches, changes))
}

/// A lifelong sequence of mazes and the change that made each from the one before.
#[derive(Debug, Clone, PartialEq)]
pub struct Lifelong {
    pub mazes: Vec<Maze>,
    /// `changes[k - 1]` made task `k`.
    pub changes: Vec<Change>,
}

/// `tasks` mazes (at least 2): the original of the family `kind`, `events`, `seed` (the same
/// maze `generate_family` gives, in another frame), then the changes of [`change_of_task`],
/// all rendered in one frame and named `<family>-task<k>-<change>-moved`. Where the change in
/// turn finds no candidate that differs from every earlier task (a wall with no detour left,
/// in 57 of 2,940 changes over every kind, 4 to 24 events, seeds 1-10 and 8 tasks), the next
/// change in turn is made instead. Deterministic per seed; `NoLayout` if no change can be
/// made.
///
/// `observable` (the default of `tth maze generate --lifelong` and of plans): every pair of
/// the sequence can be solved by one network on the events. A candidate whose path aliases an
/// earlier task's gets a lamp changed where the paths part (`tell_apart`); candidates where
/// that fails are passed over like those that repeat a task. Off, the changes are drawn as
/// they come, aliased or not.
pub fn generate_sequence(
    kind: Kind,
    events: usize,
    seed: u64,
    tasks: usize,
    observable: bool,
) -> Result<Lifelong, GenError> {
    let family = generate_family(kind, events, seed)?;
    let failed = GenError::NoLayout { kind, events, seed };
    // Streams apart from the family's own; a sequence that finds no keepable change draws its
    // changes again from the next stream (observable only: as drawn, the first stream gives the
    // sequence or nothing).
    let attempts = if observable { SEQUENCE_ATTEMPTS } else { 1 };
    let (sketches, changes) = (0..attempts)
        .find_map(|attempt| {
            let mut rng = tth_rl::rng::stream(seed, streams::sequence(kind, events, attempt));
            changes_from(&family.original, tasks, observable, &mut rng)
        })
        .ok_or(failed)?;
    let frame = Frame::around(sketches.iter());
    let base = GenSpec {
        kind,
        events,
        seed,
        change: None,
    }
    .name();
    let mazes = sketches
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let name = match k {
                0 => format!("{base}-task0"),
                _ => format!("{base}-task{k}-{}-moved", changes[k - 1].name()),
            };
            s.render(&name, frame)
        })
        .collect();
    Ok(Lifelong { mazes, changes })
}
