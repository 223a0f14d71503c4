//! The exact optimality tests of the hidden-state benchmarks on hand-made policies: a policy
//! known to be optimal passes, one known to be suboptimal fails.

use tth_hidden::cheese::CheeseMaze;
use tth_hidden::tiger::optimal::{self, TigerOptimum};
use tth_hidden::tiger::{HEAR_LEFT, HEAR_RIGHT, LISTEN, OPEN_LEFT, OPEN_RIGHT, START};
use tth_hidden::tmaze::TMaze;
use tth_rl::pomdp::{DeterministicPomdp, evaluate, optimal_return};
use tth_rl::{GreedyPolicy, Result};

const NORTH: usize = 0;
const EAST: usize = 1;
const SOUTH: usize = 2;
const WEST: usize = 3;

/// A policy of the previous and the current observation (indices), `None` before the first.
#[derive(Clone)]
struct TwoObservations<F: Fn(Option<usize>, usize) -> usize + Clone> {
    rule: F,
    previous: Option<usize>,
}

fn index(observation: &[f64]) -> usize {
    observation.iter().position(|&v| v == 1.0).expect("one-hot")
}

impl<F: Fn(Option<usize>, usize) -> usize + Clone> GreedyPolicy for TwoObservations<F> {
    fn reset(&mut self) {
        self.previous = None;
    }
    fn act(&mut self, observation: &[f64]) -> Result<Option<usize>> {
        let o = index(observation);
        let a = (self.rule)(self.previous, o);
        self.previous = Some(o);
        Ok(Some(a))
    }
}

fn two<F: Fn(Option<usize>, usize) -> usize + Clone>(rule: F) -> TwoObservations<F> {
    TwoObservations {
        rule,
        previous: None,
    }
}

/// The cheese maze's observations by cell: A the top-left corner, B cells 1 and 3, C the top
/// middle, D the top-right corner, E the column cells under the corridor, F the bottom
/// corners.
fn cheese_observations(m: &CheeseMaze) -> [usize; 6] {
    [(0, 0), (0, 1), (0, 2), (0, 4), (1, 0), (2, 0)].map(|c| m.observe(c))
}

#[test]
fn cheese_maze_a_hand_made_optimal_policy_meets_the_optimum() {
    let m = CheeseMaze::new();
    let [a, b, c, d, e, f] = cheese_observations(&m);
    // Up the columns to the corridor, along it to the middle, down to the cheese. In a column
    // cell, south only when just come down from the middle; in cells 1 and 3 (alike), east
    // unless just come from the right-hand corner.
    let optimal = move |prev: Option<usize>, o: usize| match o {
        o if o == a => EAST,
        o if o == b => {
            if prev == Some(d) {
                WEST
            } else {
                EAST
            }
        }
        o if o == c => SOUTH,
        o if o == d => WEST,
        o if o == e => {
            if prev == Some(c) {
                SOUTH
            } else {
                NORTH
            }
        }
        o if o == f => NORTH,
        _ => unreachable!(),
    };
    for gamma in [0.9, 0.95] {
        let best = optimal_return(&m, gamma).unwrap();
        let eval = evaluate(&m, &mut two(optimal), gamma, 100).unwrap();
        assert!(
            eval.is_optimal(best),
            "gamma {gamma}: {} vs {best}",
            eval.mean_return()
        );
        let lengths: Vec<usize> = eval.starts.iter().map(|s| s.steps).collect();
        // Starts in reading order: 0 1 2 3 4, then the columns' upper and lower cells.
        assert_eq!(lengths, [4, 3, 2, 5, 4, 5, 3, 5, 6, 6]);
        // Knowing the cell would be better: the observations cost something.
        let mdp: f64 = m
            .starts()
            .iter()
            .map(|&s| gamma.powi(m.distance(s) as i32 - 1))
            .sum::<f64>()
            / 10.0;
        assert!(best < mdp - 1e-3, "{best} vs {mdp}");
    }
    // South first in a column cell reaches the cheese at once from the middle column, but
    // costs the outer ones a detour through the bottom: suboptimal.
    let south_first = move |prev: Option<usize>, o: usize| match (prev, o) {
        (None, o) if o == e => SOUTH,
        (p, o) => optimal(p, o),
    };
    let best = optimal_return(&m, 0.9).unwrap();
    assert!(
        !evaluate(&m, &mut two(south_first), 0.9, 100)
            .unwrap()
            .is_optimal(best)
    );
    // The first corridor step west from cells 1 and 3 is as good as east (the maze is
    // symmetric): also optimal.
    let west_first = move |prev: Option<usize>, o: usize| match (prev, o) {
        (None, o) if o == b => WEST,
        (Some(p), o) if o == b && p == a => EAST,
        (Some(p), o) if o == b && p == c => WEST,
        (p, o) => optimal(p, o),
    };
    assert!(
        evaluate(&m, &mut two(west_first), 0.9, 100)
            .unwrap()
            .is_optimal(best)
    );
}

#[test]
fn t_maze_the_straight_path_and_the_right_turn_is_optimal_and_nothing_else() {
    for length in [1, 2, 5, 40] {
        let m = TMaze::new(length).unwrap();
        let gamma = 0.98;
        let best = optimal_return(&m, gamma).unwrap();
        assert!(
            (best - 4.0 * gamma.powi(length as i32)).abs() < 1e-9,
            "{best}"
        );
        // East until the junction, then the turn the start's signal said.
        let (up, down, junction) = (
            m.observe((0, true)),
            m.observe((0, false)),
            m.observe((length, true)),
        );
        let remembering = move |signal: Option<usize>, o: usize| {
            if o == junction {
                if signal == Some(up) { NORTH } else { SOUTH }
            } else {
                EAST
            }
        };
        let eval = evaluate(&m, &mut Remember::new(remembering, [up, down]), gamma, 100).unwrap();
        assert!(eval.is_optimal(best), "length {length}");
        assert!(eval.starts.iter().all(|s| s.steps == length + 1));
        // Forgetting the signal: always north at the junction, right for one start only.
        let forgetful = move |_: Option<usize>, o: usize| if o == junction { NORTH } else { EAST };
        let eval = evaluate(&m, &mut Remember::new(forgetful, [up, down]), gamma, 100).unwrap();
        assert!(!eval.is_optimal(best));
        // The right turn after bumping once into the wall at the start: later, and a
        // penalty, so not optimal.
        let mut bump = Remember::new(remembering, [up, down]);
        bump.bump_first = true;
        let eval = evaluate(&m, &mut bump, gamma, 100).unwrap();
        assert!(eval.starts.iter().all(|s| s.ended && s.steps == length + 2));
        assert!(!eval.is_optimal(best));
    }
}

/// A policy of the first observation (the signal, if it is one of `signals`) and the current.
#[derive(Clone)]
struct Remember<F: Fn(Option<usize>, usize) -> usize + Clone> {
    rule: F,
    signals: [usize; 2],
    signal: Option<usize>,
    /// Move north (into the wall) at the first decision.
    bump_first: bool,
}

impl<F: Fn(Option<usize>, usize) -> usize + Clone> Remember<F> {
    fn new(rule: F, signals: [usize; 2]) -> Self {
        Remember {
            rule,
            signals,
            signal: None,
            bump_first: false,
        }
    }
}

impl<F: Fn(Option<usize>, usize) -> usize + Clone> GreedyPolicy for Remember<F> {
    fn reset(&mut self) {
        self.signal = None;
    }
    fn act(&mut self, observation: &[f64]) -> Result<Option<usize>> {
        let o = index(observation);
        let first = self.signal.is_none();
        if self.signals.contains(&o) {
            self.signal = Some(o);
        }
        if first && self.bump_first {
            return Ok(Some(NORTH));
        }
        Ok(Some((self.rule)(self.signal, o)))
    }
}

/// The Tiger problem's optimal policy written by hand: count what was heard, open the door
/// away from the side heard twice more than the other.
#[derive(Clone, Default)]
struct CountTwo {
    difference: i32,
}

impl GreedyPolicy for CountTwo {
    fn reset(&mut self) {
        self.difference = 0;
    }
    fn act(&mut self, observation: &[f64]) -> Result<Option<usize>> {
        match index(observation) {
            HEAR_LEFT => self.difference += 1,
            HEAR_RIGHT => self.difference -= 1,
            START => {}
            _ => unreachable!(),
        }
        Ok(Some(match self.difference {
            d if d >= 2 => OPEN_RIGHT,
            d if d <= -2 => OPEN_LEFT,
            _ => LISTEN,
        }))
    }
}

/// The last `k` observations only: listen unless the last two were the same side.
#[derive(Clone)]
struct LastTwoAlike {
    last: Vec<usize>,
}

impl GreedyPolicy for LastTwoAlike {
    fn reset(&mut self) {
        self.last.clear();
    }
    fn act(&mut self, observation: &[f64]) -> Result<Option<usize>> {
        self.last.push(index(observation));
        let n = self.last.len();
        Ok(Some(
            match (n >= 2).then(|| (self.last[n - 2], self.last[n - 1])) {
                Some((HEAR_LEFT, HEAR_LEFT)) => OPEN_RIGHT,
                Some((HEAR_RIGHT, HEAR_RIGHT)) => OPEN_LEFT,
                _ => LISTEN,
            },
        ))
    }
}

#[test]
fn tiger_the_counting_policy_passes_at_every_depth_a_window_of_two_does_not() {
    let optimum = TigerOptimum::new(0.9).unwrap();
    for depth in [0, 1, 2, 4, 10] {
        let c = optimal::check(&CountTwo::default(), &optimum, depth).unwrap();
        assert!(c.is_optimal(), "depth {depth}: {:?}", c.mismatch);
    }
    // All 2^k histories of k listens are met while no door opens: 1 + 2 + 2 decisions to
    // depth 2 (the two alike pairs open).
    assert_eq!(
        optimal::check(&CountTwo::default(), &optimum, 2)
            .unwrap()
            .decisions,
        1 + 2 + 4
    );
    // The last two alike: optimal up to 2 listens; after hear-left hear-right hear-right the
    // difference is -1 and it opens too early.
    let window = LastTwoAlike { last: Vec::new() };
    assert!(optimal::check(&window, &optimum, 2).unwrap().is_optimal());
    let m = optimal::check(&window, &optimum, 3)
        .unwrap()
        .mismatch
        .expect("a window of two is not optimal at depth 3");
    assert_eq!(m.history, [START, HEAR_LEFT, HEAR_RIGHT, HEAR_RIGHT]);
    assert_eq!((m.greedy, m.optimal), (Some(OPEN_LEFT), vec![LISTEN]));
}
