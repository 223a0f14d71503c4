//! The teacher's plan on the grid: the shortest path to a goal as a list of significant
//! events (decision points with their sensation and the action taken there).

use super::grid::{Heading, Maze, Pos};
use crate::vocab::{Action, Sensation};
use serde::{Deserialize, Serialize};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

/// One significant event on the grid: where the robot is, which way it faces, what lamp it
/// should perceive and what the teacher does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct GridEvent {
    pub pos: Pos,
    pub heading: Heading,
    pub sensation: Sensation,
    pub action: Action,
}

/// The sensation at `p` facing `h`: a lamp ahead, else left, else right, else none.
pub fn sensation_at(maze: &Maze, p: Pos, h: Heading) -> Sensation {
    if maze.lamp(p, h) {
        Sensation::LightAhead
    } else if maze.lamp(p, h.left()) {
        Sensation::LightLeft
    } else if maze.lamp(p, h.right()) {
        Sensation::LightRight
    } else {
        Sensation::NoLight
    }
}

/// The heading after `action` taken facing `h`.
pub fn turned(h: Heading, action: Action) -> Heading {
    match action {
        Action::TurnLeft => h.left(),
        Action::TurnRight => h.right(),
        _ => h,
    }
}

/// Where a behaviour started at decision point `p` facing `h` ends: the next decision point,
/// or `p` itself (turned) when the way is blocked at once. `None` for `stop`, and for
/// `move_forward` into a wall (it does not move).
pub fn grid_step(maze: &Maze, p: Pos, h: Heading, action: Action) -> Option<(Pos, Heading)> {
    if action == Action::Stop {
        return None;
    }
    let h2 = turned(h, action);
    if !maze.open(p, h2) {
        return (action != Action::MoveForward).then_some((p, h2));
    }
    let mut q = p;
    loop {
        q = maze.neighbour(q, h2)?;
        if maze.is_decision(q, h2) {
            return Some((q, h2));
        }
    }
}

type State = (Pos, Heading);

/// The optimal decision sequence from the start: fewest cells travelled, then fewest
/// decisions, ending with `stop` on a goal cell. `None` if no goal can be reached.
pub fn plan(maze: &Maze) -> Option<Vec<GridEvent>> {
    let start: State = (maze.start, maze.heading);
    let mut best: HashMap<State, (usize, usize)> = HashMap::new();
    let mut came: HashMap<State, (State, Action)> = HashMap::new();
    let mut heap = BinaryHeap::new();
    best.insert(start, (0, 0));
    heap.push(Reverse(((0usize, 0usize), start)));
    let mut end = None;
    while let Some(Reverse((cost, s))) = heap.pop() {
        if best.get(&s).is_some_and(|b| *b < cost) {
            continue;
        }
        if maze.is_goal(s.0) {
            end = Some(s);
            break;
        }
        for action in [Action::MoveForward, Action::TurnLeft, Action::TurnRight] {
            let Some(next) = grid_step(maze, s.0, s.1, action) else {
                continue;
            };
            let cells = s.0.0.abs_diff(next.0.0) + s.0.1.abs_diff(next.0.1);
            let c2 = (cost.0 + cells, cost.1 + 1);
            if best.get(&next).is_none_or(|b| c2 < *b) {
                best.insert(next, c2);
                came.insert(next, (s, action));
                heap.push(Reverse((c2, next)));
            }
        }
    }
    let end = end?;
    let mut events = vec![GridEvent {
        pos: end.0,
        heading: end.1,
        sensation: sensation_at(maze, end.0, end.1),
        action: Action::Stop,
    }];
    let mut s = end;
    while let Some(&(prev, action)) = came.get(&s) {
        events.push(GridEvent {
            pos: prev.0,
            heading: prev.1,
            sensation: sensation_at(maze, prev.0, prev.1),
            action,
        });
        s = prev;
    }
    events.reverse();
    Some(events)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_maze;

    fn names(events: &[GridEvent]) -> Vec<(&'static str, &'static str)> {
        events
            .iter()
            .map(|e| (e.sensation.name(), e.action.name()))
            .collect()
    }

    #[test]
    fn a_u_turn_at_the_start_is_two_turns() {
        // Maze files refuse a start facing a wall (the simulated robot has no first
        // decision there); the planner itself handles it.
        let mut m = parse_maze("heading = west\n---\n#####\n#G.S#\n##L##\n").unwrap();
        m.heading = crate::Heading::East;
        let ev = plan(&m).unwrap();
        assert_eq!(
            names(&ev),
            vec![
                ("no_light", "turn_left"),
                ("no_light", "turn_left"),
                ("no_light", "stop")
            ]
        );
    }
}
