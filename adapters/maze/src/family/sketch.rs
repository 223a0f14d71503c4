//! A maze while it is being drawn: an unbounded sparse grid on which rooms sit at even
//! coordinates and the cells between two rooms are their connectors. Everything not drawn is
//! wall, so two corridors are always a wall apart and every corridor is one cell wide; a
//! connector touches exactly two rooms, so a lamp in a closed connector shines into at most
//! those two. Rendered into a [`Maze`] inside a frame shared by a family's mazes.

use crate::{Cell, Heading, Maze};
use std::collections::{BTreeMap, BTreeSet};

/// A cell of the sketch: row and column, any sign. Rooms have both even.
pub type At = (i32, i32);

/// The cell `n` cells from `at` in heading `h`.
pub fn step(at: At, h: Heading, n: i32) -> At {
    let (dr, dc) = h.delta();
    (at.0 + n * dr as i32, at.1 + n * dc as i32)
}

/// The heading that goes from room `from` to the neighbouring room `to`.
pub fn heading_between(from: At, to: At) -> Option<Heading> {
    Heading::ALL.into_iter().find(|h| step(from, *h, 2) == to)
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Sketch {
    /// Free floor and lamps; every other cell is wall.
    cells: BTreeMap<At, Cell>,
    pub start: At,
    pub heading: Heading,
    pub goal: At,
}

/// The rectangle a family of sketches is rendered in (inclusive; the border walls included).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Frame {
    pub top: i32,
    pub left: i32,
    pub bottom: i32,
    pub right: i32,
}

impl Frame {
    /// The smallest frame holding every drawn cell of `sketches` with a wall all round.
    pub fn around<'a>(sketches: impl IntoIterator<Item = &'a Sketch>) -> Frame {
        let mut f = Frame {
            top: i32::MAX,
            left: i32::MAX,
            bottom: i32::MIN,
            right: i32::MIN,
        };
        for s in sketches {
            for (&(r, c), &cell) in &s.cells {
                // Free floor needs a wall beyond it; a lamp is a wall itself.
                let margin = i32::from(cell.is_free());
                f.top = f.top.min(r - margin);
                f.left = f.left.min(c - margin);
                f.bottom = f.bottom.max(r + margin);
                f.right = f.right.max(c + margin);
            }
        }
        f
    }
}

impl Sketch {
    /// A sketch holding only the start room, facing `heading`.
    pub fn new(start: At, heading: Heading) -> Sketch {
        Sketch {
            cells: BTreeMap::from([(start, Cell::Free)]),
            start,
            heading,
            goal: start,
        }
    }

    /// A maze's grid as a sketch, shifted so that its start (and so every room) sits at even
    /// coordinates: how a change is made to a maze that was itself already changed.
    pub fn from_maze(maze: &Maze) -> Sketch {
        let shift = |(r, c): (usize, usize)| -> At {
            (
                r as i32 - (maze.start.0 % 2) as i32,
                c as i32 - (maze.start.1 % 2) as i32,
            )
        };
        let mut cells = BTreeMap::new();
        for r in 0..maze.rows {
            for c in 0..maze.cols {
                let cell = maze.cell((r, c));
                if cell != Cell::Wall {
                    cells.insert(shift((r, c)), cell);
                }
            }
        }
        Sketch {
            cells,
            start: shift(maze.start),
            heading: maze.heading,
            goal: shift(maze.goals[0]),
        }
    }

    pub fn cell(&self, at: At) -> Cell {
        self.cells.get(&at).copied().unwrap_or(Cell::Wall)
    }

    pub fn set(&mut self, at: At, cell: Cell) {
        if cell == Cell::Wall {
            self.cells.remove(&at);
        } else {
            self.cells.insert(at, cell);
        }
    }

    pub fn is_free(&self, at: At) -> bool {
        self.cell(at).is_free()
    }

    /// Opens the way from room `room` to the neighbouring room in heading `h`.
    pub fn open(&mut self, room: At, h: Heading) {
        self.set(step(room, h, 1), Cell::Free);
        self.set(step(room, h, 2), Cell::Free);
    }

    /// Whether the connector from `room` in heading `h` is open.
    pub fn opens(&self, room: At, h: Heading) -> bool {
        self.is_free(step(room, h, 1))
    }

    /// The headings in which `room` has a way out.
    pub fn exits(&self, room: At) -> Vec<Heading> {
        Heading::ALL
            .into_iter()
            .filter(|h| self.opens(room, *h))
            .collect()
    }

    /// How many lamps shine into cell `at`.
    pub fn lamps_beside(&self, at: At) -> usize {
        Heading::ALL
            .into_iter()
            .filter(|h| self.cell(step(at, *h, 1)) == Cell::Lamp)
            .count()
    }

    /// The rooms reachable from `from` through open connectors.
    pub fn reachable(&self, from: At) -> BTreeSet<At> {
        let mut seen = BTreeSet::from([from]);
        let mut todo = vec![from];
        while let Some(room) = todo.pop() {
            for h in self.exits(room) {
                let next = step(room, h, 2);
                if seen.insert(next) {
                    todo.push(next);
                }
            }
        }
        seen
    }

    /// The sketch as a maze file's grid, inside `frame`.
    pub fn render(&self, name: &str, frame: Frame) -> Maze {
        let rows = (frame.bottom - frame.top + 1) as usize;
        let cols = (frame.right - frame.left + 1) as usize;
        let at = |(r, c): At| ((r - frame.top) as usize, (c - frame.left) as usize);
        let mut cells = vec![Cell::Wall; rows * cols];
        for (&p, &cell) in &self.cells {
            let (r, c) = at(p);
            cells[r * cols + c] = cell;
        }
        Maze {
            name: name.to_string(),
            cell_mm: 150.0,
            heading: self.heading,
            rows,
            cols,
            cells,
            start: at(self.start),
            goals: vec![at(self.goal)],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_corridor_renders_inside_its_walls() {
        let mut s = Sketch::new((0, 0), Heading::East);
        s.open((0, 0), Heading::East);
        s.goal = (0, 2);
        s.set((0, 3), Cell::Lamp);
        let maze = s.render("t", Frame::around([&s]));
        assert_eq!(
            maze.to_text(),
            "name = t\ncell_mm = 150\nheading = east\n---\n#####\n#S.GL\n#####\n"
        );
        assert_eq!(s.exits((0, 0)), vec![Heading::East]);
        assert_eq!(s.lamps_beside((0, 2)), 1);
        assert_eq!(s.reachable((0, 0)), BTreeSet::from([(0, 0), (0, 2)]));
        assert_eq!(heading_between((0, 2), (0, 0)), Some(Heading::West));
    }
}
