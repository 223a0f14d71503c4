//! The basic facts of a maze, as `tth maze check` prints them and the generator's checks use
//! them: its size, start and goals, its lamps, whether every sensation is unambiguous, and the
//! optimal path's significant events.

use super::grid::{Cell, Heading, Maze, Pos};
use super::plan::{GridEvent, plan};
use serde::Serialize;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MazeFacts {
    pub name: String,
    pub rows: usize,
    pub cols: usize,
    pub cell_mm: f64,
    /// Row and column from 0 at the grid's top-left.
    pub start: Pos,
    pub heading: Heading,
    /// The cell ahead of the start is free floor.
    pub start_faces_open: bool,
    pub goals: Vec<Pos>,
    pub free_cells: usize,
    pub lamps: usize,
    /// Free cells beside more than one lamp: their sensation would depend on the order the
    /// planner looks in, not on what a robot can tell apart.
    pub ambiguous_cells: Vec<Pos>,
    /// The optimal path's significant events, the final `stop` included; `None` when no goal
    /// can be reached.
    pub events: Option<Vec<GridEvent>>,
    /// Cells travelled along the optimal path.
    pub path_cells: Option<usize>,
}

/// Free cells beside more than one lamp.
pub fn ambiguous_cells(maze: &Maze) -> Vec<Pos> {
    (0..maze.rows)
        .flat_map(|r| (0..maze.cols).map(move |c| (r, c)))
        .filter(|p| maze.cell(*p).is_free())
        .filter(|p| {
            Heading::ALL
                .into_iter()
                .filter(|h| maze.lamp(*p, *h))
                .count()
                > 1
        })
        .collect()
}

/// Everything [`MazeFacts`] holds about `maze`.
pub fn facts(maze: &Maze) -> MazeFacts {
    let events = plan(maze);
    let path_cells = events.as_ref().map(|ev| {
        ev.windows(2)
            .map(|w| w[0].pos.0.abs_diff(w[1].pos.0) + w[0].pos.1.abs_diff(w[1].pos.1))
            .sum()
    });
    let count = |kind: Cell| maze.cells.iter().filter(|c| **c == kind).count();
    MazeFacts {
        name: maze.name.clone(),
        rows: maze.rows,
        cols: maze.cols,
        cell_mm: maze.cell_mm,
        start: maze.start,
        heading: maze.heading,
        start_faces_open: maze.open(maze.start, maze.heading),
        goals: maze.goals.clone(),
        free_cells: count(Cell::Free),
        lamps: count(Cell::Lamp),
        ambiguous_cells: ambiguous_cells(maze),
        events,
        path_cells,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_maze;

    #[test]
    fn fig1_facts() {
        let fig1 = parse_maze(include_str!("../../../mazes/fig1.maze")).unwrap();
        let f = facts(&fig1);
        assert_eq!(
            (f.rows, f.cols, f.start, f.heading),
            (11, 11, (5, 5), Heading::East)
        );
        assert_eq!(
            (f.lamps, f.free_cells, f.goals.clone()),
            (4, 25, vec![(5, 1)])
        );
        assert!(f.start_faces_open && f.ambiguous_cells.is_empty());
        assert_eq!(f.events.map(|e| e.len()), Some(7));
        // 4 east, 3 south, 6 west, 6 north, 2 west, 3 south.
        assert_eq!(f.path_cells, Some(24));
        let two = parse_maze("heading = east\n---\n#L###\n#S.GL\n#L###\n").unwrap();
        assert_eq!(ambiguous_cells(&two), vec![(1, 1)]);
    }
}
