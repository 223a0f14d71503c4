//! Sensations added during the robot's life, after the lamp the paper's robot sees: each is
//! observation columns after the four one-hot sensations ([`Sensation::ALL`]), so a network
//! that learned on the four keeps its input columns and gains more
//! ([`GridEnv::add_sense`](crate::env::GridEnv::add_sense)).
//!
//! [`AddedSense::CorridorLength`]: how far the robot drove since its last decision, short or
//! long (one column: 1 after a long corridor, 0 after a short one). On the grid it is the cells of the move that ended
//! at the decision (the grid's odometry is exact); a robot reads it from its own odometry,
//! and a threshold half a cell away from any corridor's length is far from the wheels'
//! drift over a few cells. It tells apart mazes whose lamps are the same along the way but
//! whose corridors are not (a moved wall or start lengthens a corridor or adds one); it
//! cannot tell apart a moved goal, whose maze is the same as the original's up to the place
//! where the paths part.
//!
//! One column rather than one each for short and long: a "short" column is on at most
//! decisions, like a second bias, and its weights, pulled every way by every decision, drew
//! high-level unit after unit in the robust learner's replays (measured 2026-12-24 on
//! `plans/switch_back_sense.toml` with two columns: 170 units after one pair, runs that
//! did not end); a column that is on after long corridors only is as sparse as the lamps.
//!
//! [`Sensation::ALL`]: crate::vocab::Sensation::ALL

use crate::grid::Maze;
use crate::plan::plan;
use crate::vocab::Sensation;
use serde::{Deserialize, Serialize};
use tth_rl::imitation::first_conflict;

/// A sensation the robot may gain in mid-life.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AddedSense {
    /// The corridor driven since the last decision: short (fewer than
    /// [`LONG_CORRIDOR_CELLS`] cells) or long.
    CorridorLength,
}

/// The cells from which a corridor is long. Chosen on generated families (family seeds 1-5,
/// six kinds, 6 and 10 events, goal, wall and start changes) as the threshold that makes the
/// most aliased pairs solvable (`cargo run --release --example sense_aliasing -- --select`);
/// reported on seeds 21-25, which the switching-back plan uses.
pub const LONG_CORRIDOR_CELLS: usize = 3;

impl AddedSense {
    /// Every sensation that can be added.
    pub const ALL: [AddedSense; 1] = [AddedSense::CorridorLength];

    /// The name in tables, reports and plans.
    pub fn name(self) -> &'static str {
        match self {
            AddedSense::CorridorLength => "corridor_length",
        }
    }

    /// The name on the command line (`--add-sense corridor-length`).
    pub fn flag_name(self) -> &'static str {
        match self {
            AddedSense::CorridorLength => "corridor-length",
        }
    }

    /// The sensation called `name`, by either its table or its flag name.
    pub fn from_name(name: &str) -> Option<AddedSense> {
        Self::ALL
            .into_iter()
            .find(|a| a.name() == name || a.flag_name() == name)
    }

    /// Observation columns it takes.
    pub fn columns(self) -> usize {
        1
    }

    /// Writes its columns for a move of `cells` cells into `out` (`columns()` long).
    pub fn encode(self, cells: usize, out: &mut [f64]) {
        self.encode_with(cells, LONG_CORRIDOR_CELLS, out);
    }

    /// [`encode`](Self::encode) with another threshold (for its selection).
    pub fn encode_with(self, cells: usize, long_from: usize, out: &mut [f64]) {
        out[0] = if cells >= long_from { 1.0 } else { 0.0 };
    }
}

/// The senses a world has gained, in the order they joined: where each one's columns sit in
/// the observation (after the four sensations, each sense after the ones before it) and how
/// wide the observation is. One place for it, so that the grid ([`GridEnv`]) and the
/// simulator (`tth_khepera::env::KheperaEnv`) give a network the same columns.
///
/// [`GridEnv`]: crate::env::GridEnv
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct SenseColumns {
    senses: Vec<AddedSense>,
}

impl SenseColumns {
    /// Adds `sense` (once: a sense already there keeps its columns) and returns its first
    /// observation column.
    pub fn add(&mut self, sense: AddedSense) -> usize {
        if !self.senses.contains(&sense) {
            self.senses.push(sense);
        }
        let before = self.senses.iter().take_while(|&&s| s != sense);
        Sensation::ALL.len() + before.map(|s| s.columns()).sum::<usize>()
    }

    /// The senses, in column order.
    pub fn senses(&self) -> &[AddedSense] {
        &self.senses
    }

    /// The observation's width: the four sensations and every sense's columns.
    pub fn observation_width(&self) -> usize {
        Sensation::ALL.len() + self.senses.iter().map(|s| s.columns()).sum::<usize>()
    }

    /// Writes every sense's columns, in order, for a move of `cells` cells into `out` (the
    /// observation after its four sensations).
    pub fn write(&self, cells: usize, out: &mut [f64]) {
        self.write_with(cells, LONG_CORRIDOR_CELLS, out);
    }

    /// [`write`](Self::write) with another corridor threshold (for its selection).
    pub fn write_with(&self, cells: usize, long_from: usize, out: &mut [f64]) {
        write_columns(&self.senses, cells, long_from, out);
    }
}

/// Writes `senses`' columns, in order, for a move of `cells` cells into `out`, `long_from`
/// the corridor threshold.
pub fn write_columns(senses: &[AddedSense], cells: usize, long_from: usize, out: &mut [f64]) {
    let mut at = 0;
    for s in senses {
        s.encode_with(cells, long_from, &mut out[at..at + s.columns()]);
        at += s.columns();
    }
}

impl std::fmt::Display for AddedSense {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The observations and actions of a maze's optimal path as a learner with `senses` (in
/// order) perceives them: the one-hot sensation, then each sense's columns for the cells
/// driven to the decision (none before the first), `long_from` the corridor threshold.
/// `None` when no goal can be reached.
pub fn sensed_path(
    maze: &Maze,
    senses: &[AddedSense],
    long_from: usize,
) -> Option<Vec<(Vec<f64>, usize)>> {
    let events = plan(maze)?;
    let mut last = events.first()?.pos;
    let width: usize = senses.iter().map(|s| s.columns()).sum();
    Some(
        events
            .iter()
            .map(|e| {
                let cells = last.0.abs_diff(e.pos.0) + last.1.abs_diff(e.pos.1);
                last = e.pos;
                let mut o = e.sensation.one_hot().to_vec();
                o.resize(o.len() + width, 0.0);
                write_columns(senses, cells, long_from, &mut o[Sensation::ALL.len()..]);
                (o, e.action.index())
            })
            .collect(),
    )
}

/// The first decision at which `a` and `b`'s optimal paths, perceived with `senses`, decide
/// the same history differently ([`first_conflict`]); `Err(i)` if maze `i` (0 or 1) has no way
/// to a goal. With no senses it is the grid checker's conflict
/// ([`path_conflict`](crate::aliasing::path_conflict)).
pub fn sensed_conflict(
    a: &Maze,
    b: &Maze,
    senses: &[AddedSense],
    long_from: usize,
) -> Result<Option<usize>, usize> {
    let pa = sensed_path(a, senses, long_from).ok_or(0usize)?;
    let pb = sensed_path(b, senses, long_from).ok_or(1usize)?;
    Ok(first_conflict(
        pa.iter().map(|(o, k)| (o.as_slice(), *k)),
        pb.iter().map(|(o, k)| (o.as_slice(), *k)),
    ))
}

/// Whether one network that perceives with `senses` can solve every maze of `mazes` (no pair
/// conflicts); `Err(i)` if maze `i` has no way to a goal.
pub fn solvable_with(mazes: &[Maze], senses: &[AddedSense]) -> Result<bool, usize> {
    for (i, a) in mazes.iter().enumerate() {
        for (j, b) in mazes.iter().enumerate().skip(i + 1) {
            let found = sensed_conflict(a, b, senses, LONG_CORRIDOR_CELLS)
                .map_err(|k| if k == 0 { i } else { j })?;
            if found.is_some() {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aliasing::{path_conflict, path_events};
    use crate::family::{Change, Kind, generate_family};

    #[test]
    fn names_read_back_and_the_column_says_long() {
        for s in AddedSense::ALL {
            assert_eq!(AddedSense::from_name(s.name()), Some(s));
            assert_eq!(AddedSense::from_name(s.flag_name()), Some(s));
        }
        assert_eq!(AddedSense::from_name("odometry"), None);
        let mut o = [9.0; 1];
        AddedSense::CorridorLength.encode(LONG_CORRIDOR_CELLS - 1, &mut o);
        assert_eq!(o, [0.0]);
        AddedSense::CorridorLength.encode(LONG_CORRIDOR_CELLS, &mut o);
        assert_eq!(o, [1.0]);
    }

    #[test]
    fn without_senses_the_conflict_is_the_grid_checkers_and_a_sense_only_removes_conflicts() {
        let mut parted = 0;
        for kind in Kind::ALL {
            let family = generate_family(kind, 8, 1).unwrap();
            for c in Change::ALL {
                let b = family.get(Some(c));
                let (pa, pb) = (
                    path_events(&family.original).unwrap(),
                    path_events(b).unwrap(),
                );
                let plain = sensed_conflict(&family.original, b, &[], 3).unwrap();
                assert_eq!(plain, path_conflict(&pa, &pb), "{kind:?} {c:?}");
                let sensed =
                    sensed_conflict(&family.original, b, &[AddedSense::CorridorLength], 3).unwrap();
                // More columns can only part two histories sooner.
                if let Some(k) = sensed {
                    assert_eq!(plain, Some(k), "{kind:?} {c:?}");
                }
                parted += usize::from(plain.is_some() && sensed.is_none());
            }
        }
        assert!(parted > 0, "the sense tells some aliased pair apart");
    }
}
