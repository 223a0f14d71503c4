//! The changed versions of a generated maze, as the paper's Fig. 5 and the shipped variants
//! change Fig. 1: the goal moved (into a side corridor, or on past the old goal), a wall moved
//! (the route cut and a detour opened through rooms nobody used) or the start moved (into a
//! side corridor or onto the route). Each proposes candidates in a seeded order and keeps the
//! first that `accept` takes (the caller checks that the optimal path changed and the maze is
//! still sound).

use super::kind::GoalLamp;
use super::lamps::{light_goal, protected_rooms};
use super::route::{Route, inside};
use super::sketch::{At, Sketch, heading_between, step};
use crate::{Cell, Heading};
use rand::RngExt;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;
use std::collections::{BTreeMap, BTreeSet, VecDeque};

/// How far outside the route's square a change may draw, in rooms.
const MARGIN: i32 = 2;

/// The goal moved: to the end of a side corridor, or on from the old goal by a straight run
/// and a corner. The new goal gets its lamp as the recipe's `style` says; the old one keeps its.
pub fn goal_moved(
    route: &Route,
    style: GoalLamp,
    rng: &mut ChaCha8Rng,
    accept: &dyn Fn(&Sketch) -> bool,
) -> Option<Sketch> {
    let protected = protected_rooms(route);
    // Candidates: each side corridor's end (arrival: toward the end), and going on.
    let mut candidates: Vec<Option<(At, Heading)>> = route
        .branch_ends
        .iter()
        .map(|(end, back)| Some((*end, back.left().left())))
        .collect();
    candidates.push(None);
    candidates.shuffle(rng);
    for candidate in candidates {
        let (mut sketch, goal, arrival) = match candidate {
            Some((end, arrival)) => (route.sketch.clone(), end, arrival),
            None => match go_on(route, rng) {
                Some(found) => found,
                None => continue,
            },
        };
        sketch.goal = goal;
        if light_goal(&mut sketch, goal, arrival, style, &protected, rng) && accept(&sketch) {
            return Some(sketch);
        }
    }
    None
}

/// The corridor opened on from the old goal (ahead or to a side), one or two rooms, then a
/// corner and one or two rooms to a new dead end: the sketch, the new goal and its arrival.
fn go_on(route: &Route, rng: &mut ChaCha8Rng) -> Option<(Sketch, At, Heading)> {
    let old = route.sketch.goal;
    let a = route.goal_arrival;
    let mut ways = [a, a.left(), a.right()];
    ways.shuffle(rng);
    for d in ways {
        let mut turns = [d.left(), d.right()];
        turns.shuffle(rng);
        for t in turns {
            let (k1, k2) = (rng.random_range(1..=2), rng.random_range(1..=2));
            let mut sketch = route.sketch.clone();
            // The old goal's lamp in the way goes: the corridor now runs through it.
            sketch.set(step(old, d, 1), Cell::Wall);
            if let Some(end) = draw_run(&mut sketch, old, &[(d, k1), (t, k2)], route.side) {
                return Some((sketch, end, t));
            }
        }
    }
    None
}

/// Opens straight runs from `from` (each a heading and a number of rooms) through rooms not
/// drawn yet; the last room, or `None` if one is taken or too far out.
fn draw_run(sketch: &mut Sketch, from: At, runs: &[(Heading, usize)], side: i32) -> Option<At> {
    let mut room = from;
    for &(h, n) in runs {
        for _ in 0..n {
            let next = step(room, h, 2);
            if sketch.is_free(next) || !inside(next, side, MARGIN) {
                return None;
            }
            sketch.open(room, h);
            room = next;
        }
    }
    Some(room)
}

/// The start moved: to the end of a side corridor facing out, or onto a room of the route
/// facing the way the route goes on.
pub fn start_moved(
    route: &Route,
    rng: &mut ChaCha8Rng,
    accept: &dyn Fn(&Sketch) -> bool,
) -> Option<Sketch> {
    let mut candidates: Vec<(At, Heading)> = route.branch_ends.clone();
    candidates.extend(route.rooms.iter().skip(1).copied());
    candidates.shuffle(rng);
    candidates.into_iter().find_map(|(at, h)| {
        let mut sketch = route.sketch.clone();
        sketch.start = at;
        sketch.heading = h;
        accept(&sketch).then_some(sketch)
    })
}

/// A wall moved: one connector of the route (not the start's) walled up, and the shortest
/// detour through undrawn rooms from the start's side to the goal's side opened instead. The
/// maze stays a tree; start and goal stay dead ends.
pub fn wall_moved(
    route: &Route,
    rng: &mut ChaCha8Rng,
    accept: &dyn Fn(&Sketch) -> bool,
) -> Option<Sketch> {
    let mut cuts: Vec<(At, Heading)> = route.rooms.iter().skip(1).copied().collect();
    cuts.shuffle(rng);
    cuts.into_iter().find_map(|(room, h)| {
        let mut sketch = route.sketch.clone();
        let cut = step(room, h, 1);
        sketch.set(cut, Cell::Wall);
        let detour = detour(&sketch, cut, route.side, rng)?;
        for pair in detour.windows(2) {
            sketch.open(pair[0], heading_between(pair[0], pair[1])?);
        }
        accept(&sketch).then_some(sketch)
    })
}

/// The shortest chain of rooms from a room joined to the start to one joined to the goal
/// (neither of them the start or the goal), all between undrawn, through walls without lamps
/// other than the `cut` just made.
fn detour(sketch: &Sketch, cut: At, side: i32, rng: &mut ChaCha8Rng) -> Option<Vec<At>> {
    let ends = [sketch.start, sketch.goal];
    let from = sketch.reachable(sketch.start);
    let to: BTreeSet<At> = sketch.reachable(sketch.goal);
    let mut parent: BTreeMap<At, At> = BTreeMap::new();
    let mut queue: VecDeque<At> = from.iter().copied().filter(|r| !ends.contains(r)).collect();
    let mut seen: BTreeSet<At> = from.clone();
    while let Some(room) = queue.pop_front() {
        let mut ways = Heading::ALL;
        ways.shuffle(rng);
        for h in ways {
            let wall = step(room, h, 1);
            if wall == cut || sketch.cell(wall) != Cell::Wall {
                continue;
            }
            let next = step(room, h, 2);
            if to.contains(&next) && !ends.contains(&next) {
                let mut chain = vec![next, room];
                while let Some(p) = parent.get(chain.last()?) {
                    chain.push(*p);
                }
                chain.reverse();
                return Some(chain);
            }
            if !sketch.is_free(next) && inside(next, side, MARGIN) && seen.insert(next) {
                parent.insert(next, room);
                queue.push_back(next);
            }
        }
    }
    None
}
