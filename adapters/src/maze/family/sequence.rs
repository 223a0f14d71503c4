//! Lifelong sequences: a family's original maze, then change after change, the goal, a wall
//! and the start moved in turn, each made to the maze before it (read back from its grid), so
//! that a learner meets task A, then B, then C... Every task's optimal event sequence differs
//! from every earlier task's, and keeps at least one decision.

use super::change::{goal_moved, start_moved, wall_moved};
use super::kind::GoalLamp;
use super::route::retrace;
use super::sketch::{Frame, Sketch, step};
use super::{Change, GenError, GenSpec, Kind, generate_family, judge};
use crate::maze::{Cell, Maze};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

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
pub fn generate_sequence(
    kind: Kind,
    events: usize,
    seed: u64,
    tasks: usize,
) -> Result<Lifelong, GenError> {
    let family = generate_family(kind, events, seed)?;
    let failed = GenError::NoLayout { kind, events, seed };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let kind_index = Kind::ALL.iter().position(|k| *k == kind).unwrap_or(0);
    // Streams apart from the family's own (kind * 256 + events, below 2^11).
    rng.set_stream((1 << 20) + (kind_index * 256 + events) as u64);
    let mut sketches = vec![Sketch::from_maze(&family.original)];
    let mut seen = vec![judge(&sketches[0]).ok_or(failed.clone())?];
    let mut changes = Vec::new();
    for k in 1..tasks {
        let route = retrace(sketches.last().expect("one at least")).ok_or(failed.clone())?;
        let fresh = |s: &Sketch| judge(s).is_some_and(|ev| ev.len() >= 3 && !seen.contains(&ev));
        // The change in turn; if it finds no candidate, the next ones in turn.
        let (change, next) = (0..Change::ALL.len())
            .map(|i| change_of_task(k + i))
            .find_map(|change| {
                let next = match change {
                    Change::Goal => goal_moved(&route, goal_style(&route.sketch), &mut rng, &fresh),
                    Change::Wall => wall_moved(&route, &mut rng, &fresh),
                    Change::Start => start_moved(&route, &mut rng, &fresh),
                };
                next.map(|n| (change, n))
            })
            .ok_or(failed.clone())?;
        seen.push(judge(&next).ok_or(failed.clone())?);
        sketches.push(next);
        changes.push(change);
    }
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
