//! A grid world as a task adapter of its own: rooms drawn as text (`#` a wall, `.` a floor,
//! `G` the goal), four moves, reward 1 on reaching the goal. Every floor cell is a start
//! state; the observation is the agent's cell, one-hot. It depends on `tth-rl` alone and
//! implements [`Environment`], so every learner of `tth-rl` runs on it unchanged.

use std::collections::VecDeque;
use tth_rl::prelude::*;

/// What a map's cell may hold, inside and on the border.
const WANT: [&str; 2] = ["'#', '.' or one 'G' expected", "a wall '#' expected"];
/// The learner's random stream (its exploration and ties), under the run's seed.
const LEARNER_STREAM: u64 = 1;
/// North, east, south, west as (row, column) steps.
const MOVES: [(isize, isize); 4] = [(-1, 0), (0, 1), (1, 0), (0, -1)];

/// A grid world: its open cells, which of them is the goal, and where the agent is.
#[derive(Debug, Clone)]
pub struct GridWorld {
    cols: usize,
    /// Index of each grid position among the open cells (`None`: a wall).
    open: Vec<Option<usize>>,
    /// Grid position of each open cell.
    cells: Vec<usize>,
    goal: usize,
    at: Option<usize>,
}

impl GridWorld {
    /// The world drawn by `map`: rows of equal length (blanks around them ignored), one `G`,
    /// walls all round. A mistake is named by its row and column.
    pub fn parse(map: &str) -> Result<GridWorld, String> {
        let rows: Vec<&[u8]> = map.split_whitespace().map(str::as_bytes).collect();
        let cols = rows.first().map_or(0, |r| r.len());
        let at = |r: usize, c: usize, what| Err(format!("row {}, column {}: {what}", r + 1, c + 1));
        let (mut open, mut cells, mut goal) = (Vec::new(), Vec::new(), None);
        for (r, row) in rows.iter().enumerate() {
            if row.len() != cols {
                return at(r, row.len().min(cols), "rows of unequal length");
            }
            for (c, ch) in row.iter().enumerate() {
                let border = r == 0 || c == 0 || r + 1 == rows.len() || c + 1 == cols;
                match ch {
                    b'#' => open.push(None),
                    b'.' | b'G' if !border && (*ch == b'.' || goal.is_none()) => {
                        goal = if *ch == b'G' { Some(cells.len()) } else { goal };
                        open.push(Some(cells.len()));
                        cells.push(r * cols + c);
                    }
                    _ => return at(r, c, WANT[usize::from(border)]),
                }
            }
        }
        let goal = goal.ok_or("the map has no goal G")?;
        Ok(GridWorld {
            cols,
            open,
            cells,
            goal,
            at: None,
        })
    }

    /// The cell one move from `cell` (the same cell against a wall).
    fn next(&self, cell: usize, action: usize) -> usize {
        let (dr, dc) = MOVES[action];
        let pos = self.cells[cell] as isize + dr * self.cols as isize + dc;
        self.open[pos as usize].unwrap_or(cell)
    }

    /// The cell of start state `start`: every open cell but the goal, in reading order.
    fn start_cell(&self, start: usize) -> usize {
        start + usize::from(start >= self.goal)
    }

    /// The fewest moves to the goal from each start state (breadth-first from the goal; a
    /// move and its opposite undo each other).
    pub fn shortest(&self) -> Vec<usize> {
        let mut dist = vec![usize::MAX; self.cells.len()];
        dist[self.goal] = 0;
        let mut queue = VecDeque::from([self.goal]);
        while let Some(cell) = queue.pop_front() {
            for next in (0..4).map(|a| self.next(cell, a)) {
                if dist[next] == usize::MAX {
                    dist[next] = dist[cell] + 1;
                    queue.push_back(next);
                }
            }
        }
        (0..self.start_states())
            .map(|s| dist[self.start_cell(s)])
            .collect()
    }

    fn observe(&self, cell: usize, observation: &mut [f64]) {
        observation.fill(0.0);
        observation[cell] = 1.0;
    }
}

impl Environment for GridWorld {
    fn observation_space(&self) -> Space {
        Space::unit_box(self.cells.len())
    }
    fn action_space(&self) -> Space {
        Space::Discrete { n: 4 }
    }
    fn start_states(&self) -> usize {
        self.cells.len() - 1
    }
    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        tth_rl::env::check_start(episode, self.start_states())?;
        let cell = self.start_cell(episode.start);
        self.at = Some(cell);
        self.observe(cell, observation);
        Ok(())
    }
    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        if action >= 4 {
            return Err(EnvError::InvalidAction { action, actions: 4 });
        }
        let from = self.at.take().ok_or(EnvError::EpisodeOver)?;
        let cell = self.next(from, action);
        self.observe(cell, observation);
        let done = cell == self.goal;
        self.at = (!done).then_some(cell);
        Ok(Outcome::new(if done { 1.0 } else { 0.0 }, done))
    }
}

/// Q-learning on a TTH (the paper's utility network and discount) for `trials` trials, the
/// start states in turn, seeded by `seed`; then the greedy path from every start state. Returns
/// how many it takes to the goal by a shortest path, ties or not (several shortest ways tie).
pub fn learn(map: &str, seed: u64, trials: usize) -> Result<usize, Box<dyn std::error::Error>> {
    let mut env = GridWorld::parse(map)?;
    let net = Preset::PaperUtilities.config(env.cells.len(), 4).build()?;
    let explore = ExplorationConfig::EpsilonGreedy { epsilon: 0.2 };
    let rng = tth_rl::rng::stream(seed, LEARNER_STREAM);
    let mut learner = QLearner::new(net, QConfig::default(), explore, rng)?;
    let starts = env.start_states();
    for t in 0..trials {
        learner.trial(&mut env, Trial::new(t + 1).from_start(t % starts))?;
    }
    let mut optimal = 0;
    for (start, best) in env.shortest().into_iter().enumerate() {
        let path = learner.greedy(&mut env, Episode::default().from_start(start), 100)?;
        optimal += usize::from(path.rewarded && path.rows.len() == best);
    }
    Ok(optimal)
}
