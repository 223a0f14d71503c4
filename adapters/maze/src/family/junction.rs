//! The decision points a route is built from: the shape of a junction (a corner, three kinds of
//! T, a crossing), which way the route leaves it and which side corridors it has.

use crate::Heading;

/// A direction relative to the heading the robot arrives with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rel {
    Ahead,
    Left,
    Right,
}

impl Rel {
    /// The compass heading of this direction for a robot facing `h`.
    pub fn of(self, h: Heading) -> Heading {
        match self {
            Rel::Ahead => h,
            Rel::Left => h.left(),
            Rel::Right => h.right(),
        }
    }
}

/// The shape of a decision point on the route.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// The way ahead is blocked and the route turns; no other way.
    Corner,
    /// The route goes straight past a side opening.
    PassT,
    /// The route turns off into a side opening; the corridor goes on ahead.
    TurnT,
    /// The route arrives at the foot of a T and turns; the other arm is a side corridor.
    StemT,
    /// Four ways: the route goes straight, left or right; the other two are side corridors.
    Crossing,
}

/// One way of building a shape: where the route leaves and where side corridors go.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Junction {
    pub out: Rel,
    pub branches: Vec<Rel>,
}

impl Junction {
    fn new(out: Rel, branches: &[Rel]) -> Junction {
        Junction {
            out,
            branches: branches.to_vec(),
        }
    }

    /// The directions that stay wall (where a lamp can go), arriving from behind.
    pub fn walls(&self) -> Vec<Rel> {
        [Rel::Ahead, Rel::Left, Rel::Right]
            .into_iter()
            .filter(|r| *r != self.out && !self.branches.contains(r))
            .collect()
    }
}

impl Shape {
    /// Every way of building this shape.
    pub fn junctions(self) -> Vec<Junction> {
        use Rel::{Ahead, Left, Right};
        match self {
            Shape::Corner => vec![Junction::new(Left, &[]), Junction::new(Right, &[])],
            Shape::PassT => vec![
                Junction::new(Ahead, &[Left]),
                Junction::new(Ahead, &[Right]),
            ],
            Shape::TurnT => vec![
                Junction::new(Left, &[Ahead]),
                Junction::new(Right, &[Ahead]),
            ],
            Shape::StemT => vec![Junction::new(Left, &[Right]), Junction::new(Right, &[Left])],
            Shape::Crossing => vec![
                Junction::new(Ahead, &[Left, Right]),
                Junction::new(Left, &[Ahead, Right]),
                Junction::new(Right, &[Ahead, Left]),
            ],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_junction_has_three_or_four_ways_counting_the_way_in() {
        for shape in [
            Shape::Corner,
            Shape::PassT,
            Shape::TurnT,
            Shape::StemT,
            Shape::Crossing,
        ] {
            for j in shape.junctions() {
                let ways = 2 + j.branches.len();
                assert_eq!(ways + j.walls().len(), 4, "{shape:?} {j:?}");
                assert!(!j.branches.contains(&j.out));
            }
        }
        assert_eq!(
            Junction::new(Rel::Left, &[]).walls(),
            vec![Rel::Ahead, Rel::Right]
        );
        assert_eq!(Rel::Right.of(Heading::North), Heading::East);
    }
}
