//! A seeded maze generator: a perfect maze carved by depth-first search, the start in a dead
//! end facing its only way out, the goal in the farthest dead end with a lamp ahead, and lamps
//! beside some other decision cells. Corridors are one cell wide, so every junction is a
//! single cell; no cell gets two lamps beside it, which keeps the four sensations unambiguous.

use super::grid::{Cell, Heading, Maze, Pos};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::VecDeque;

/// A `width` x `height` maze of corridors (the grid is `2 * height + 1` rows by
/// `2 * width + 1` columns), lamps beside about `lamp_share` of the junction cells.
pub fn generate_maze(width: usize, height: usize, lamp_share: f64, seed: u64) -> Maze {
    let (width, height) = (width.max(2), height.max(2));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (rows, cols) = (2 * height + 1, 2 * width + 1);
    let mut cells = vec![Cell::Wall; rows * cols];
    let idx = |(r, c): Pos| r * cols + c;
    // Depth-first carving from a random room.
    let mut stack = vec![(
        2 * rng.random_range(0..height) + 1,
        2 * rng.random_range(0..width) + 1,
    )];
    cells[idx(stack[0])] = Cell::Free;
    while let Some(&(r, c)) = stack.last() {
        let mut options = Vec::with_capacity(4);
        for h in Heading::ALL {
            let (dr, dc) = h.delta();
            let (r2, c2) = (r as isize + 2 * dr, c as isize + 2 * dc);
            if r2 > 0 && c2 > 0 && (r2 as usize) < rows && (c2 as usize) < cols {
                let q = (r2 as usize, c2 as usize);
                if cells[idx(q)] == Cell::Wall {
                    options.push((h, q));
                }
            }
        }
        if options.is_empty() {
            stack.pop();
            continue;
        }
        let (h, q) = options[rng.random_range(0..options.len())];
        let (dr, dc) = h.delta();
        cells[idx(((r as isize + dr) as usize, (c as isize + dc) as usize))] = Cell::Free;
        cells[idx(q)] = Cell::Free;
        stack.push(q);
    }
    let mut maze = Maze {
        name: format!("generated-{seed}"),
        cell_mm: 150.0,
        heading: Heading::North,
        rows,
        cols,
        cells,
        start: (1, 1),
        goals: vec![],
    };
    let rooms: Vec<Pos> = (0..height)
        .flat_map(|r| (0..width).map(move |c| (2 * r + 1, 2 * c + 1)))
        .collect();
    let exits = |m: &Maze, p: Pos| Heading::ALL.into_iter().filter(|h| m.open(p, *h)).count();
    let dead_ends: Vec<Pos> = rooms
        .iter()
        .copied()
        .filter(|p| exits(&maze, *p) == 1)
        .collect();
    let start = dead_ends[rng.random_range(0..dead_ends.len())];
    maze.start = start;
    maze.heading = Heading::ALL
        .into_iter()
        .find(|h| maze.open(start, *h))
        .unwrap_or(Heading::North);
    // The goal: the dead end farthest from the start.
    let dist = distances(&maze, start);
    let goal = dead_ends
        .iter()
        .copied()
        .filter(|p| *p != start)
        .max_by_key(|p| (dist[idx(*p)], std::cmp::Reverse(*p)))
        .unwrap_or(start);
    maze.goals = vec![goal];
    let exit = Heading::ALL
        .into_iter()
        .find(|h| maze.open(goal, *h))
        .unwrap_or(Heading::North);
    let ahead = exit.left().left();
    if let Some(q) = maze.neighbour(goal, ahead) {
        maze.cells[idx(q)] = Cell::Lamp;
    }
    // Other lamps: a wall beside a room, only if no room would then see two lamps.
    for &p in &rooms {
        if p == goal || !rng.random_bool(lamp_share.clamp(0.0, 1.0)) {
            continue;
        }
        let walls: Vec<Pos> = Heading::ALL
            .into_iter()
            .filter_map(|h| maze.neighbour(p, h))
            .filter(|q| maze.cell(*q) == Cell::Wall)
            .collect();
        if walls.is_empty() {
            continue;
        }
        let w = walls[rng.random_range(0..walls.len())];
        let lit_rooms: Vec<Pos> = Heading::ALL
            .into_iter()
            .filter_map(|h| maze.neighbour(w, h))
            .filter(|q| maze.cell(*q).is_free())
            .collect();
        let crowded = lit_rooms
            .iter()
            .any(|&q| Heading::ALL.into_iter().any(|h| maze.lamp(q, h)));
        if !crowded {
            maze.cells[idx(w)] = Cell::Lamp;
        }
    }
    maze
}

/// Breadth-first cell distances from `from` (usize::MAX where unreachable).
fn distances(maze: &Maze, from: Pos) -> Vec<usize> {
    let mut d = vec![usize::MAX; maze.rows * maze.cols];
    let mut queue = VecDeque::from([from]);
    d[from.0 * maze.cols + from.1] = 0;
    while let Some(p) = queue.pop_front() {
        for h in Heading::ALL {
            if let Some(q) = maze.neighbour(p, h).filter(|q| maze.cell(*q).is_free()) {
                let i = q.0 * maze.cols + q.1;
                if d[i] == usize::MAX {
                    d[i] = d[p.0 * maze.cols + p.1] + 1;
                    queue.push_back(q);
                }
            }
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::maze::{parse_maze, plan};
    use crate::vocab::{Action, Sensation};

    #[test]
    fn generated_mazes_are_valid_solvable_and_seeded() {
        for seed in 0..20 {
            let m = generate_maze(5, 4, 0.4, seed);
            assert_eq!(parse_maze(&m.to_text()).unwrap(), m);
            let ev = plan(&m).expect("solvable");
            let last = ev.last().unwrap();
            assert_eq!(last.action, Action::Stop);
            assert_eq!(last.sensation, Sensation::LightAhead);
            assert_eq!(generate_maze(5, 4, 0.4, seed), m);
        }
        assert_ne!(generate_maze(5, 4, 0.4, 1), generate_maze(5, 4, 0.4, 2));
    }
}
