//! Laying out a route: from a start in a dead end, straight runs of one to three rooms between
//! the decision points a recipe asks for, ending in a dead-end goal. Side corridors of one or
//! two rooms hang off the junctions. Nothing else is drawn, so the maze is a tree: the route
//! is the one way to the goal and its decision points are exactly the recipe's. A depth-first
//! search with a budget backs out of dead ends inside a square of rooms.

use super::junction::{Junction, Rel, Shape};
use super::sketch::{At, Sketch, step};
use crate::Heading;
use rand::RngExt;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

/// A decision point as laid out.
#[derive(Debug, Clone, PartialEq)]
pub struct Placed {
    pub room: At,
    /// The heading the route arrives with.
    pub arrival: Heading,
    pub junction: Junction,
}

/// A laid-out route and everything the changes and lamps need to know about it.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    pub sketch: Sketch,
    /// The rooms along the route from the start (the goal not included), each with the heading
    /// the route leaves it by.
    pub rooms: Vec<(At, Heading)>,
    pub decisions: Vec<Placed>,
    /// The end room of each side corridor, with the heading back toward its junction.
    pub branch_ends: Vec<(At, Heading)>,
    /// The heading the route arrives at the goal with.
    pub goal_arrival: Heading,
    /// Rooms are drawn at coordinates 0 to `2 * (side - 1)` in both directions.
    pub side: i32,
}

/// Whether room `at` lies in the square of `side` rooms grown by `margin` rooms all round.
pub fn inside(at: At, side: i32, margin: i32) -> bool {
    let (lo, hi) = (-2 * margin, 2 * (side - 1 + margin));
    (lo..=hi).contains(&at.0) && (lo..=hi).contains(&at.1)
}

/// Room `at` is in the square and not drawn yet.
fn vacant(sketch: &Sketch, at: At, side: i32) -> bool {
    inside(at, side, 0) && !sketch.is_free(at)
}

struct Search<'a> {
    shapes: &'a [Shape],
    rng: &'a mut ChaCha8Rng,
    side: i32,
    budget: usize,
}

impl Search<'_> {
    /// Goes on from room `at` in heading `h` to decision point `i` (the goal after the last).
    fn extend(&mut self, route: &Route, at: At, h: Heading, i: usize) -> Option<Route> {
        if self.budget == 0 {
            return None;
        }
        self.budget -= 1;
        let mut lengths = [1, 2, 3];
        lengths.shuffle(self.rng);
        for run in lengths {
            let Some((walked, arrived)) = self.walk(route, at, h, run) else {
                continue;
            };
            if i == self.shapes.len() {
                let mut done = walked;
                done.sketch.goal = arrived;
                done.goal_arrival = h;
                return Some(done);
            }
            let mut junctions = self.shapes[i].junctions();
            junctions.shuffle(self.rng);
            for junction in junctions {
                let Some(mut next) = self.branch(&walked, arrived, h, &junction) else {
                    continue;
                };
                next.decisions.push(Placed {
                    room: arrived,
                    arrival: h,
                    junction: junction.clone(),
                });
                if let Some(done) = self.extend(&next, arrived, junction.out.of(h), i + 1) {
                    return Some(done);
                }
            }
        }
        None
    }

    /// `route` with `run` more rooms straight on from `at`; `None` if one is taken.
    fn walk(&self, route: &Route, at: At, h: Heading, run: usize) -> Option<(Route, At)> {
        let mut r = route.clone();
        let mut room = at;
        for _ in 0..run {
            let next = step(room, h, 2);
            if !vacant(&r.sketch, next, self.side) {
                return None;
            }
            r.sketch.open(room, h);
            r.rooms.push((room, h));
            room = next;
        }
        Some((r, room))
    }

    /// `route` with the side corridors of `junction` at `room` (one or two rooms each).
    fn branch(
        &mut self,
        route: &Route,
        room: At,
        h: Heading,
        junction: &Junction,
    ) -> Option<Route> {
        let mut r = route.clone();
        for rel in &junction.branches {
            let d = rel.of(h);
            let first = step(room, d, 2);
            if !vacant(&r.sketch, first, self.side) {
                return None;
            }
            r.sketch.open(room, d);
            let mut end = first;
            let second = step(first, d, 2);
            if self.rng.random_bool(0.5) && vacant(&r.sketch, second, self.side) {
                r.sketch.open(first, d);
                end = second;
            }
            r.branch_ends.push((end, d.left().left()));
        }
        Some(r)
    }
}

/// A route through `shapes` in a square of `side` rooms, or `None` when the search's budget of
/// `budget` steps runs out first.
pub fn lay_route(
    shapes: &[Shape],
    side: i32,
    budget: usize,
    rng: &mut ChaCha8Rng,
) -> Option<Route> {
    let start = (2 * rng.random_range(0..side), 2 * rng.random_range(0..side));
    let heading = Heading::ALL[rng.random_range(0..4)];
    let empty = Route {
        sketch: Sketch::new(start, heading),
        rooms: vec![],
        decisions: vec![],
        branch_ends: vec![],
        goal_arrival: heading,
        side,
    };
    let mut search = Search {
        shapes,
        rng,
        side,
        budget,
    };
    search.extend(&empty, start, heading, 0)
}

/// The route of a drawn maze, read back from its sketch: the way from the start to the goal
/// (a tree has one), its decision points, the dead ends off it and the square around its rooms.
/// `None` if the goal cannot be reached. This is what lets a change be made to a maze that
/// was already changed.
pub fn retrace(sketch: &Sketch) -> Option<Route> {
    let mut parent = std::collections::BTreeMap::new();
    let mut queue = std::collections::VecDeque::from([sketch.start]);
    while let Some(room) = queue.pop_front() {
        if room == sketch.goal {
            break;
        }
        for h in sketch.exits(room) {
            let next = step(room, h, 2);
            if next != sketch.start && !parent.contains_key(&next) {
                parent.insert(next, room);
                queue.push_back(next);
            }
        }
    }
    let mut path = vec![sketch.goal];
    while let Some(&p) = parent.get(path.last()?) {
        path.push(p);
        if p == sketch.start {
            break;
        }
    }
    if *path.last()? != sketch.start {
        return None;
    }
    path.reverse();
    let heading = |a: At, b: At| super::sketch::heading_between(a, b);
    let rooms: Vec<(At, Heading)> = path
        .windows(2)
        .map(|w| Some((w[0], heading(w[0], w[1])?)))
        .collect::<Option<_>>()?;
    let relative = |h: Heading, arrival: Heading| {
        if h == arrival {
            Rel::Ahead
        } else if h == arrival.left() {
            Rel::Left
        } else {
            Rel::Right
        }
    };
    let mut decisions = Vec::new();
    for pair in rooms.windows(2) {
        let ((_, arrival), (room, out)) = (pair[0], pair[1]);
        let back = arrival.left().left();
        let branches: Vec<Rel> = sketch
            .exits(room)
            .into_iter()
            .filter(|h| *h != out && *h != back)
            .map(|h| relative(h, arrival))
            .collect();
        if out != arrival || !branches.is_empty() {
            decisions.push(Placed {
                room,
                arrival,
                junction: Junction {
                    out: relative(out, arrival),
                    branches,
                },
            });
        }
    }
    let reachable = sketch.reachable(sketch.start);
    let branch_ends = reachable
        .iter()
        .filter(|r| **r != sketch.start && **r != sketch.goal)
        .filter_map(|r| match sketch.exits(*r)[..] {
            [back] => Some((*r, back)),
            _ => None,
        })
        .collect();
    let top = reachable.iter().map(|r| r.0.max(r.1)).max()?;
    Some(Route {
        sketch: sketch.clone(),
        goal_arrival: rooms.last()?.1,
        rooms,
        decisions,
        branch_ends,
        side: top / 2 + 1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_route_has_the_decisions_asked_for_and_a_dead_end_at_each_end() {
        let shapes = [Shape::Corner, Shape::PassT, Shape::Crossing, Shape::StemT];
        let mut rng = tth_rl::rng::stream(3, 0);
        let route = lay_route(&shapes, 6, 10_000, &mut rng).expect("room enough");
        let s = &route.sketch;
        assert_eq!(route.decisions.len(), 4);
        assert_eq!(s.exits(s.start), vec![s.heading]);
        assert_eq!(s.exits(s.goal).len(), 1);
        let ways: Vec<usize> = route
            .decisions
            .iter()
            .map(|p| s.exits(p.room).len())
            .collect();
        assert_eq!(ways, vec![2, 3, 4, 3]);
        // Every branch end is a dead end facing its junction.
        for (end, h) in &route.branch_ends {
            assert_eq!(s.exits(*end), vec![*h]);
        }
    }
}
