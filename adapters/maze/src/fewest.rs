//! The fewest units a network needs for mazes on the grid: each maze's optimal path from its
//! start (the planner's events, the decisions the teacher shows) fitted with its exact
//! utilities by `tth_rl::fewest`, all the mazes of a set together. What the sweeps and
//! `tth paper` report units against.

use super::aliasing::{PathEvent, path_events};
use super::grid::Maze;
use tth_rl::fewest::{FewestConfig, FewestUnits, fewest_units};
use tth_rl::imitation::{DemoStep, Demonstration};

/// The events of a path as the learners see them: one-hot sensations, action indices.
pub fn demonstration(path: &[PathEvent]) -> Demonstration {
    Demonstration {
        steps: path
            .iter()
            .map(|(s, a)| DemoStep {
                observation: s.one_hot().to_vec(),
                action: a.index(),
            })
            .collect(),
    }
}

/// The fewest units one network needs for these mazes, learned in this order (the search's
/// defaults, [`FewestConfig::default`]); `Err(i)` if maze `i` has no way to a goal.
pub fn fewest_for_mazes(mazes: &[Maze]) -> Result<FewestUnits, usize> {
    let demos = mazes
        .iter()
        .enumerate()
        .map(|(i, m)| path_events(m).map(|p| demonstration(&p)).ok_or(i))
        .collect::<Result<Vec<_>, usize>>()?;
    Ok(fewest_units(&demos, &FewestConfig::default()))
}
