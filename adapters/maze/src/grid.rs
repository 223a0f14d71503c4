//! The maze grid: cells, headings and the geometry shared by the planner and the simulator.

use serde::{Deserialize, Serialize};

/// What a grid cell holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Cell {
    Wall,
    /// A wall cell with a lamp shining into the free cells beside it.
    Lamp,
    Free,
}

impl Cell {
    pub fn is_free(self) -> bool {
        self == Cell::Free
    }
}

/// A compass heading on the grid; north is up (row index decreasing).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Heading {
    North,
    East,
    South,
    West,
}

impl Heading {
    pub const ALL: [Heading; 4] = [Heading::North, Heading::East, Heading::South, Heading::West];

    /// The row and column step of one cell in this heading.
    pub fn delta(self) -> (isize, isize) {
        match self {
            Heading::North => (-1, 0),
            Heading::East => (0, 1),
            Heading::South => (1, 0),
            Heading::West => (0, -1),
        }
    }

    pub fn left(self) -> Heading {
        match self {
            Heading::North => Heading::West,
            Heading::West => Heading::South,
            Heading::South => Heading::East,
            Heading::East => Heading::North,
        }
    }

    pub fn right(self) -> Heading {
        self.left().left().left()
    }

    /// The world angle in radians (x east, y north, counter-clockwise).
    pub fn angle(self) -> f64 {
        use std::f64::consts::FRAC_PI_2;
        match self {
            Heading::East => 0.0,
            Heading::North => FRAC_PI_2,
            Heading::West => 2.0 * FRAC_PI_2,
            Heading::South => -FRAC_PI_2,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Heading::North => "north",
            Heading::East => "east",
            Heading::South => "south",
            Heading::West => "west",
        }
    }

    pub fn from_name(name: &str) -> Option<Heading> {
        Self::ALL.into_iter().find(|h| h.name() == name)
    }
}

/// A row and column on the grid.
pub type Pos = (usize, usize);

/// A parsed maze: cells row by row, the start and its heading, the goal cells.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Maze {
    pub name: String,
    pub cell_mm: f64,
    pub heading: Heading,
    pub rows: usize,
    pub cols: usize,
    /// `rows * cols` cells, row-major; cells missing from short lines are walls.
    pub cells: Vec<Cell>,
    pub start: Pos,
    pub goals: Vec<Pos>,
}

impl Maze {
    pub fn cell(&self, (r, c): Pos) -> Cell {
        self.cells[r * self.cols + c]
    }

    /// The cell one step from `p` in heading `h`, if it is on the grid.
    pub fn neighbour(&self, (r, c): Pos, h: Heading) -> Option<Pos> {
        let (dr, dc) = h.delta();
        let r2 = r.checked_add_signed(dr)?;
        let c2 = c.checked_add_signed(dc)?;
        (r2 < self.rows && c2 < self.cols).then_some((r2, c2))
    }

    /// Whether the cell beside `p` in heading `h` is free floor.
    pub fn open(&self, p: Pos, h: Heading) -> bool {
        self.neighbour(p, h).is_some_and(|q| self.cell(q).is_free())
    }

    /// Whether the cell beside `p` in heading `h` holds a lamp.
    pub fn lamp(&self, p: Pos, h: Heading) -> bool {
        self.neighbour(p, h)
            .is_some_and(|q| self.cell(q) == Cell::Lamp)
    }

    pub fn is_goal(&self, p: Pos) -> bool {
        self.goals.contains(&p)
    }

    /// A decision point for a robot arriving in `p` with heading `h`: the way ahead is blocked
    /// or a side opens (docs/reference/formats.md, "Significant events on a grid").
    pub fn is_decision(&self, p: Pos, h: Heading) -> bool {
        !self.open(p, h) || self.open(p, h.left()) || self.open(p, h.right())
    }

    /// The centre of cell `p` in world millimetres: x east, y north, origin at the grid's
    /// bottom-left corner.
    pub fn centre(&self, (r, c): Pos) -> (f64, f64) {
        (
            (c as f64 + 0.5) * self.cell_mm,
            ((self.rows - r) as f64 - 0.5) * self.cell_mm,
        )
    }

    /// The cell holding world point `(x, y)`, if it is on the grid.
    pub fn cell_at(&self, x: f64, y: f64) -> Option<Pos> {
        let c = (x / self.cell_mm).floor();
        let rr = (y / self.cell_mm).floor();
        if c < 0.0 || rr < 0.0 || c >= self.cols as f64 || rr >= self.rows as f64 {
            return None;
        }
        Some((self.rows - 1 - rr as usize, c as usize))
    }

    /// Back to the file format, so generated mazes can be saved and read again.
    pub fn to_text(&self) -> String {
        let mut s = format!(
            "name = {}\ncell_mm = {}\nheading = {}\n---\n",
            self.name,
            self.cell_mm,
            self.heading.name()
        );
        for r in 0..self.rows {
            for c in 0..self.cols {
                let ch = if (r, c) == self.start {
                    'S'
                } else if self.is_goal((r, c)) {
                    'G'
                } else {
                    match self.cell((r, c)) {
                        Cell::Wall => '#',
                        Cell::Lamp => 'L',
                        Cell::Free => '.',
                    }
                };
                s.push(ch);
            }
            s.push('\n');
        }
        s
    }
}
