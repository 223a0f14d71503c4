//! McCallum's cheese maze (McCallum 1993, "Overcoming incomplete perception with utile
//! distinction memory"): eleven cells, a top corridor of five and three dead-end columns of
//! two below it, the cheese at the bottom of the middle column.
//!
//! ```text
//!  0  1  2  3  4
//!  5     6     7
//!  8     G    10
//! ```
//!
//! The agent sees only which of its four sides are walls, so cells 1 and 3 look alike, as do
//! 5, 6 and 7, and 8 and 10: six wall configurations for the ten cells, and a seventh
//! observation, the cheese's own, seen only on arriving there (the episode ends at the cheese,
//! so a learner never acts on it: for learning this is the six-observation variant). Actions
//! move north, east, south or west; into a wall the agent stays where it is. Reward 1 on
//! reaching the cheese, nothing else (no step or bump penalty: the discount alone favours short
//! paths). Every episode starts in one of the ten other cells, each equally likely.

use tth_rl::{DeterministicPomdp, PomdpEnv, PomdpStep};

/// The maze, row by row: `.` free, `#` wall, `G` the cheese.
const LAYOUT: [&str; 3] = [".....", ".#.#.", ".#G#."];

/// The actions, in the order of the network's outputs.
pub const ACTIONS: [&str; 4] = ["north", "east", "south", "west"];
const MOVES: [(i32, i32); 4] = [(-1, 0), (0, 1), (1, 0), (0, -1)];

/// A cell of the maze, by row and column.
pub type Cell = (i32, i32);

/// McCallum's cheese maze as a [`DeterministicPomdp`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CheeseMaze {
    /// The free cells in reading order (the cheese among them).
    cells: Vec<Cell>,
    goal: Cell,
    /// The observation of each cell, in the order of `cells`.
    observation: Vec<usize>,
    observations: usize,
}

impl Default for CheeseMaze {
    fn default() -> Self {
        CheeseMaze::new()
    }
}

impl CheeseMaze {
    pub fn new() -> Self {
        let mut cells = Vec::new();
        let mut goal = (0, 0);
        for (r, row) in LAYOUT.iter().enumerate() {
            for (c, ch) in row.chars().enumerate() {
                let cell = (r as i32, c as i32);
                if ch != '#' {
                    cells.push(cell);
                }
                if ch == 'G' {
                    goal = cell;
                }
            }
        }
        let mut maze = CheeseMaze {
            cells,
            goal,
            observation: Vec::new(),
            observations: 0,
        };
        // Number the wall configurations in the order they first appear; the cheese last.
        let mut seen: Vec<[bool; 4]> = Vec::new();
        let mut observation = Vec::new();
        for &cell in &maze.cells {
            if cell == goal {
                observation.push(usize::MAX);
                continue;
            }
            let walls = maze.walls(cell);
            let o = seen.iter().position(|w| *w == walls).unwrap_or_else(|| {
                seen.push(walls);
                seen.len() - 1
            });
            observation.push(o);
        }
        for o in &mut observation {
            if *o == usize::MAX {
                *o = seen.len();
            }
        }
        maze.observations = seen.len() + 1;
        maze.observation = observation;
        maze
    }

    /// The environment: episodes cut short after `max_steps` decisions.
    pub fn env(max_steps: usize) -> PomdpEnv<CheeseMaze> {
        PomdpEnv::new(CheeseMaze::new(), max_steps)
    }

    fn free(&self, cell: Cell) -> bool {
        self.cells.contains(&cell)
    }

    /// Which sides (north, east, south, west) of `cell` are walls.
    pub fn walls(&self, (r, c): Cell) -> [bool; 4] {
        MOVES.map(|(dr, dc)| !self.free((r + dr, c + dc)))
    }

    /// The cheese's cell.
    pub fn goal(&self) -> Cell {
        self.goal
    }

    /// The fewest moves from `cell` to the cheese for an agent that knows where it is.
    pub fn distance(&self, cell: Cell) -> usize {
        let mut frontier = vec![cell];
        let mut seen = vec![cell];
        for d in 0..=self.cells.len() {
            if frontier.contains(&self.goal) {
                return d;
            }
            let mut next = Vec::new();
            for &(r, c) in &frontier {
                for (dr, dc) in MOVES {
                    let n = (r + dr, c + dc);
                    if self.free(n) && !seen.contains(&n) {
                        seen.push(n);
                        next.push(n);
                    }
                }
            }
            frontier = next;
        }
        unreachable!("every free cell of the fixed layout reaches the cheese")
    }
}

impl DeterministicPomdp for CheeseMaze {
    type State = Cell;

    fn starts(&self) -> Vec<Cell> {
        self.cells
            .iter()
            .copied()
            .filter(|&c| c != self.goal)
            .collect()
    }

    fn action_names(&self) -> Vec<String> {
        ACTIONS.iter().map(|a| a.to_string()).collect()
    }

    fn observations(&self) -> usize {
        self.observations
    }

    fn observe(&self, cell: Cell) -> usize {
        let i = self
            .cells
            .iter()
            .position(|&c| c == cell)
            .expect("a free cell");
        self.observation[i]
    }

    fn transition(&self, (r, c): Cell, action: usize) -> PomdpStep<Cell> {
        let (dr, dc) = MOVES[action];
        let to = (r + dr, c + dc);
        let next = if self.free(to) { to } else { (r, c) };
        let terminal = next == self.goal;
        PomdpStep {
            next,
            reward: if terminal { 1.0 } else { 0.0 },
            terminal,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eleven_cells_six_wall_configurations_and_the_cheese() {
        let m = CheeseMaze::new();
        assert_eq!(m.cells.len(), 11);
        assert_eq!(m.starts().len(), 10);
        assert_eq!(m.observations(), 7);
        assert_eq!(m.goal(), (2, 2));
        // Cells 1 and 3 alike; 5, 6, 7 alike; 8 and 10 alike; 0, 2, 4 each their own.
        assert_eq!(m.observe((0, 1)), m.observe((0, 3)));
        assert_eq!(m.observe((1, 0)), m.observe((1, 2)));
        assert_eq!(m.observe((1, 2)), m.observe((1, 4)));
        assert_eq!(m.observe((2, 0)), m.observe((2, 4)));
        let distinct: std::collections::BTreeSet<usize> =
            m.starts().into_iter().map(|c| m.observe(c)).collect();
        assert_eq!(distinct.len(), 6);
        assert_eq!(m.observe((2, 2)), 6, "the cheese has its own");
        assert_eq!(m.walls((0, 0)), [true, false, false, true]);
        assert_eq!(m.distance((0, 0)), 4);
        assert_eq!(m.distance((1, 2)), 1);
        // Into a wall: no move.
        assert_eq!(m.transition((0, 0), 0).next, (0, 0));
        let last = m.transition((1, 2), 2);
        assert!(last.terminal && last.reward == 1.0);
    }
}
