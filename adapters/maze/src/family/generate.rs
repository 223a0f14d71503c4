//! One family from one seed: what to generate ([`GenSpec`]), the layouts drawn until one
//! passes, and the four mazes of the result ([`Family`]).

use super::judge::judge;
use super::kind::{Kind, Recipe};
use super::sketch::{Frame, Sketch};
use super::streams;
use super::{change, lamps, route};
use crate::grid::Maze;
use serde::{Deserialize, Serialize};

/// The fewest significant events a generated maze can have: the start, two decisions, the
/// goal. With one decision a maze of corners has no side corridor and no room on its route
/// where a moved start would still meet a decision and change the path.
pub const MIN_EVENTS: usize = 4;
/// The most significant events a generated maze can have.
pub const MAX_EVENTS: usize = 24;

/// How a changed version differs from the original.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Change {
    /// The goal moved: to the end of a side corridor, or on past the old goal.
    Goal,
    /// One wall of the route moved: the route is cut and a detour opened.
    Wall,
    /// The start moved: to the end of a side corridor, or onto the route.
    Start,
}

impl Change {
    pub const ALL: [Change; 3] = [Change::Goal, Change::Wall, Change::Start];

    pub fn name(self) -> &'static str {
        match self {
            Change::Goal => "goal",
            Change::Wall => "wall",
            Change::Start => "start",
        }
    }

    pub fn from_name(name: &str) -> Option<Change> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// What to generate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct GenSpec {
    pub kind: Kind,
    /// Significant events on the optimal path, the start's and the final `stop` included.
    pub events: usize,
    pub seed: u64,
    /// The changed version instead of the original.
    pub change: Option<Change>,
}

impl GenSpec {
    /// The maze's name: kind, events, seed and change, e.g. `corners-7e-s3-goal-moved`.
    pub fn name(&self) -> String {
        let base = format!("{}-{}e-s{}", self.kind, self.events, self.seed);
        match self.change {
            Some(c) => format!("{base}-{}-moved", c.name()),
            None => base,
        }
    }
}

/// Why no maze was generated.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum GenError {
    #[error("the number of events must be from {MIN_EVENTS} to {MAX_EVENTS}, not {0}")]
    EventsOutOfRange(usize),
    #[error("no {kind} maze with {events} events found for seed {seed} in {ATTEMPTS} attempts")]
    NoLayout {
        kind: Kind,
        events: usize,
        seed: u64,
    },
}

/// A generated maze and its three changed versions, all in the same frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Family {
    pub original: Maze,
    pub goal_moved: Maze,
    pub wall_moved: Maze,
    pub start_moved: Maze,
}

impl Family {
    /// The original (`None`) or a changed version.
    pub fn get(&self, change: Option<Change>) -> &Maze {
        match change {
            None => &self.original,
            Some(Change::Goal) => &self.goal_moved,
            Some(Change::Wall) => &self.wall_moved,
            Some(Change::Start) => &self.start_moved,
        }
    }
}

/// Layouts tried before giving up (none of the tested kinds and sizes needs more than a few).
const ATTEMPTS: usize = 48;
/// Steps of one layout search.
const SEARCH_BUDGET: usize = 2_000;

/// The maze `spec` asks for.
pub fn generate(spec: &GenSpec) -> Result<Maze, GenError> {
    Ok(generate_family(spec.kind, spec.events, spec.seed)?
        .get(spec.change)
        .clone())
}

/// The family of `kind` with `events` events from `seed`.
pub fn generate_family(kind: Kind, events: usize, seed: u64) -> Result<Family, GenError> {
    if !(MIN_EVENTS..=MAX_EVENTS).contains(&events) {
        return Err(GenError::EventsOutOfRange(events));
    }
    let decisions = events - 2;
    let mut rng = tth_rl::rng::stream(seed, streams::family(kind, events));
    // A square with room for the route, its side corridors and space between.
    let square = (7.0 * decisions as f64 + 6.0).sqrt().ceil() as i32;
    for attempt in 0..ATTEMPTS {
        let recipe = Recipe::draw(kind, decisions, &mut rng);
        let side = square + (attempt / 6) as i32;
        let Some(mut route) = route::lay_route(&recipe.shapes, side, SEARCH_BUDGET, &mut rng)
        else {
            continue;
        };
        if !lamps::light_route(&mut route, &recipe, &mut rng) {
            continue;
        }
        let Some(original) = judge(&route.sketch).filter(|ev| ev.len() == events) else {
            continue;
        };
        // A changed version keeps at least one decision between its start and goal.
        let differs = |s: &Sketch| judge(s).is_some_and(|ev| ev.len() >= 3 && ev != original);
        let goal = change::goal_moved(&route, recipe.goal_lamp, &mut rng, &differs);
        let wall = change::wall_moved(&route, &mut rng, &differs);
        let start = change::start_moved(&route, &mut rng, &differs);
        let (Some(goal), Some(wall), Some(start)) = (goal, wall, start) else {
            continue;
        };
        let frame = Frame::around([&route.sketch, &goal, &wall, &start]);
        let spec = |change| GenSpec {
            kind,
            events,
            seed,
            change,
        };
        let render = |s: &Sketch, change| s.render(&spec(change).name(), frame);
        return Ok(Family {
            original: render(&route.sketch, None),
            goal_moved: render(&goal, Some(Change::Goal)),
            wall_moved: render(&wall, Some(Change::Wall)),
            start_moved: render(&start, Some(Change::Start)),
        });
    }
    Err(GenError::NoLayout { kind, events, seed })
}

// The streams' test lives here, with the family sizes it ranges over: `streams` stays a leaf
// that imports nothing of this module.
#[cfg(test)]
mod tests {
    use super::super::streams::{family, sequence};
    use super::{Kind, MAX_EVENTS, MIN_EVENTS};

    #[test]
    fn every_family_and_sequence_stream_is_its_own() {
        let mut ids = Vec::new();
        for kind in Kind::ALL {
            for events in MIN_EVENTS..=MAX_EVENTS {
                ids.push(family(kind, events));
                ids.extend((0..8).map(|a| sequence(kind, events, a)));
            }
        }
        let n = ids.len();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), n);
    }
}
