//! Lifelong sequences of changed mazes: every task sound and solvable, each one's optimal
//! events different from every earlier task's, the first task the family's original, the
//! changes made in turn (goal, wall, start) wherever one is possible, and the same seed giving
//! the same sequence.

use tth_adapters::maze::family::{Kind, change_of_task, generate_family, generate_sequence};
use tth_adapters::maze::{Maze, facts, parse_maze, plan};
use tth_adapters::{Action, Sensation};

fn events(maze: &Maze) -> Vec<(Sensation, Action)> {
    plan(maze)
        .unwrap_or_else(|| panic!("{}: no way to the goal", maze.name))
        .iter()
        .map(|e| (e.sensation, e.action))
        .collect()
}

#[test]
fn sequences_of_six_tasks_change_in_turn_and_never_repeat_a_task() {
    let (mut changes, mut in_turn) = (0, 0);
    for kind in Kind::ALL {
        for n in [4, 8, 12, 16] {
            for seed in 1..=3 {
                let seq = generate_sequence(kind, n, seed, 6).unwrap();
                assert_eq!(seq.mazes.len(), 6);
                assert_eq!(seq.changes.len(), 5);
                let family = generate_family(kind, n, seed).unwrap();
                assert_eq!(events(&seq.mazes[0]), events(&family.original));
                let mut seen: Vec<Vec<(Sensation, Action)>> = Vec::new();
                for maze in &seq.mazes {
                    let f = facts(maze);
                    assert!(f.ambiguous_cells.is_empty(), "{}", maze.name);
                    assert!(f.start_faces_open, "{}", maze.name);
                    assert_eq!(parse_maze(&maze.to_text()).as_ref(), Ok(maze));
                    let ev = events(maze);
                    assert!(ev.len() >= 3, "{}: {} events", maze.name, ev.len());
                    assert!(!seen.contains(&ev), "{} repeats an earlier task", maze.name);
                    seen.push(ev);
                }
                for (k, c) in seq.changes.iter().enumerate() {
                    changes += 1;
                    in_turn += usize::from(*c == change_of_task(k + 1));
                    assert!(
                        seq.mazes[k + 1]
                            .name
                            .ends_with(&format!("{}-moved", c.name()))
                    );
                }
                assert_eq!(generate_sequence(kind, n, seed, 6).unwrap(), seq);
            }
        }
    }
    // Out of turn only where the change in turn had no candidate left.
    assert!(
        in_turn * 100 >= changes * 95,
        "{in_turn} of {changes} in turn"
    );
}
