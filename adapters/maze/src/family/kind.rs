//! The kinds of generated maze and what each means for the decision points of its route and
//! its lamps: a [`Recipe`] drawn per maze.

use super::junction::Shape;
use rand::RngExt;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// What a generated maze's decision points are like.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    /// Only corners; half of them lit (a lamp ahead or on the outer side), and one maze in
    /// four dark but for the goal's lamp.
    Corners,
    /// Only T-junctions: the route goes straight past a side opening, turns off into one, or
    /// turns at the foot of a T; a third of them lit.
    Tjunction,
    /// Two decision points in three are crossings (the route goes straight, left or right;
    /// no wall beside them, so no lamp), the others corners, half of those lit.
    Crossing,
    /// Corners and T-junctions with a wall beside them, two in three with a lamp at the side.
    SideLamps,
    /// Corners and T-junctions, a third lit, and the goal's lamp beside it instead of ahead.
    GoalLamp,
    /// Every shape, half of them lit, the goal's lamp ahead, beside or none.
    Mixed,
}

impl Kind {
    pub const ALL: [Kind; 6] = [
        Kind::Corners,
        Kind::Tjunction,
        Kind::Crossing,
        Kind::SideLamps,
        Kind::GoalLamp,
        Kind::Mixed,
    ];

    /// The name used on the command line and in file names.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Corners => "corners",
            Kind::Tjunction => "tjunction",
            Kind::Crossing => "crossing",
            Kind::SideLamps => "side-lamps",
            Kind::GoalLamp => "goal-lamp",
            Kind::Mixed => "mixed",
        }
    }

    pub fn from_name(name: &str) -> Option<Kind> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }
}

impl std::fmt::Display for Kind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Where the goal's lamp goes, relative to the robot arriving there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GoalLamp {
    Ahead,
    Beside,
    Dark,
}

/// One maze's plan: the shapes of its decision points in route order, and its lamps.
#[derive(Debug, Clone, PartialEq)]
pub struct Recipe {
    pub shapes: Vec<Shape>,
    /// The chance that a decision point with a wall beside it gets a lamp.
    pub lamp_share: f64,
    /// Lamps only at the sides of a decision point, never ahead.
    pub sides_only: bool,
    /// At least one decision point must be lit.
    pub at_least_one: bool,
    pub goal_lamp: GoalLamp,
}

impl Recipe {
    /// The recipe of a maze of `kind` with `decisions` decision points between start and goal.
    pub fn draw(kind: Kind, decisions: usize, rng: &mut ChaCha8Rng) -> Recipe {
        use Shape::{Corner, Crossing, PassT, StemT, TurnT};
        let pick = |rng: &mut ChaCha8Rng, from: &[Shape]| -> Vec<Shape> {
            (0..decisions)
                .map(|_| from[rng.random_range(0..from.len())])
                .collect()
        };
        let recipe = |shapes, lamp_share, goal_lamp| Recipe {
            shapes,
            lamp_share,
            sides_only: false,
            at_least_one: false,
            goal_lamp,
        };
        match kind {
            Kind::Corners => {
                let share = if rng.random_bool(0.25) { 0.0 } else { 0.5 };
                recipe(vec![Corner; decisions], share, GoalLamp::Ahead)
            }
            Kind::Tjunction => recipe(
                pick(rng, &[PassT, PassT, TurnT, StemT]),
                1.0 / 3.0,
                GoalLamp::Ahead,
            ),
            Kind::Crossing => {
                let crossings = (2 * decisions).div_ceil(3);
                let mut shapes = vec![Crossing; crossings];
                shapes.resize(decisions, Corner);
                shapes.shuffle(rng);
                recipe(shapes, 0.5, GoalLamp::Ahead)
            }
            Kind::SideLamps => Recipe {
                sides_only: true,
                at_least_one: true,
                ..recipe(
                    pick(rng, &[Corner, PassT, TurnT]),
                    2.0 / 3.0,
                    GoalLamp::Ahead,
                )
            },
            Kind::GoalLamp => recipe(
                pick(rng, &[Corner, PassT, TurnT, StemT]),
                1.0 / 3.0,
                GoalLamp::Beside,
            ),
            Kind::Mixed => {
                let goal = [
                    GoalLamp::Ahead,
                    GoalLamp::Ahead,
                    GoalLamp::Beside,
                    GoalLamp::Dark,
                ][rng.random_range(0..4)];
                recipe(
                    pick(rng, &[Corner, PassT, TurnT, StemT, Crossing]),
                    0.5,
                    goal,
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_crossing_mazes_are_mostly_crossings() {
        for k in Kind::ALL {
            assert_eq!(Kind::from_name(k.name()), Some(k));
        }
        let mut rng = tth_rl::rng::stream(1, 0);
        let r = Recipe::draw(Kind::Crossing, 7, &mut rng);
        let crossings = r.shapes.iter().filter(|s| **s == Shape::Crossing).count();
        assert_eq!((r.shapes.len(), crossings), (7, 5));
    }
}
