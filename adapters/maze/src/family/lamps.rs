//! Lamps: in a wall beside a decision point or the goal, never where a room would then have
//! two lamps beside it (its sensation would be ambiguous) and never shining into another
//! decision point, the start or the goal (whose sensation the recipe decides).

use super::junction::Rel;
use super::kind::{GoalLamp, Recipe};
use super::route::Route;
use super::sketch::{At, Sketch, step};
use crate::{Cell, Heading};
use rand::RngExt;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeSet;

/// Puts a lamp in the wall beside `room` in heading `h`, if the rules allow; rooms in
/// `protected` other than `room` must not see it.
pub fn try_lamp(sketch: &mut Sketch, room: At, h: Heading, protected: &BTreeSet<At>) -> bool {
    let wall = step(room, h, 1);
    let beyond = step(room, h, 2);
    let free_ok = |s: &Sketch, at: At| !s.is_free(at) || s.lamps_beside(at) == 0;
    let ok = sketch.cell(wall) == Cell::Wall
        && sketch.lamps_beside(room) == 0
        && free_ok(sketch, beyond)
        && !(sketch.is_free(beyond) && protected.contains(&beyond));
    if ok {
        sketch.set(wall, Cell::Lamp);
    }
    ok
}

/// The goal's lamp at `goal`, reached with heading `arrival`, as `style` says; false if it
/// cannot go there.
pub fn light_goal(
    sketch: &mut Sketch,
    goal: At,
    arrival: Heading,
    style: GoalLamp,
    protected: &BTreeSet<At>,
    rng: &mut ChaCha8Rng,
) -> bool {
    let mut sides = [Rel::Left, Rel::Right];
    sides.shuffle(rng);
    match style {
        GoalLamp::Dark => true,
        GoalLamp::Ahead => try_lamp(sketch, goal, arrival, protected),
        GoalLamp::Beside => sides
            .iter()
            .any(|r| try_lamp(sketch, goal, r.of(arrival), protected)),
    }
}

/// The rooms whose sensation a lamp must not change by accident: start, goal, decisions.
pub fn protected_rooms(route: &Route) -> BTreeSet<At> {
    let s = &route.sketch;
    let mut p: BTreeSet<At> = route.decisions.iter().map(|d| d.room).collect();
    p.extend([s.start, s.goal]);
    p
}

/// Lights the route as the recipe says; false if a lamp the recipe requires cannot be placed.
pub fn light_route(route: &mut Route, recipe: &Recipe, rng: &mut ChaCha8Rng) -> bool {
    let protected = protected_rooms(route);
    let (goal, arrival) = (route.sketch.goal, route.goal_arrival);
    if !light_goal(
        &mut route.sketch,
        goal,
        arrival,
        recipe.goal_lamp,
        &protected,
        rng,
    ) {
        return false;
    }
    let walls = |j: &super::junction::Junction| -> Vec<Rel> {
        j.walls()
            .into_iter()
            .filter(|r| !recipe.sides_only || *r != Rel::Ahead)
            .collect()
    };
    let mut lit = 0;
    for d in &route.decisions {
        if !rng.random_bool(recipe.lamp_share) {
            continue;
        }
        let mut options = walls(&d.junction);
        options.shuffle(rng);
        if options
            .iter()
            .any(|r| try_lamp(&mut route.sketch, d.room, r.of(d.arrival), &protected))
        {
            lit += 1;
        }
    }
    if recipe.at_least_one && lit == 0 {
        return route.decisions.iter().any(|d| {
            walls(&d.junction)
                .iter()
                .any(|r| try_lamp(&mut route.sketch, d.room, r.of(d.arrival), &protected))
        });
    }
    true
}
