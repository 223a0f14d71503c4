//! Keepable lifelong sequences: with `observable` on (the default of `tth maze generate
//! --lifelong` and of plans), every pair of tasks of every generated sequence can be solved by
//! one network on the events, as the aliasing check (the rule of
//! `Demonstration::conflict_with`) finds on the planner's paths; every task is sound and new,
//! and the changes still come in turn almost always. Every kind, 4 to 16 events, seeds 1-10,
//! 8 tasks. Drawn as they come (`observable` off) most sequences alias, which is why the
//! option exists.

use tth_maze::family::{Kind, change_of_task, generate_sequence};
use tth_maze::{Aliasing, facts, path_events};

#[test]
fn every_pair_of_every_observable_sequence_is_solvable() {
    let (mut sequences, mut changes, mut in_turn, mut aliased_as_drawn) = (0, 0, 0, 0);
    for kind in Kind::ALL {
        for n in [4, 6, 8, 10, 12, 16] {
            for seed in 1..=10 {
                let name = format!("{kind} {n} events seed {seed}");
                let seq = generate_sequence(kind, n, seed, 8, true)
                    .unwrap_or_else(|e| panic!("{name}: {e}"));
                assert_eq!(seq.mazes.len(), 8, "{name}");
                let mut paths = Vec::new();
                for maze in &seq.mazes {
                    let f = facts(maze);
                    assert!(f.ambiguous_cells.is_empty(), "{}", maze.name);
                    assert!(f.start_faces_open, "{}", maze.name);
                    let path = path_events(maze).unwrap();
                    assert!(path.len() >= 3, "{}", maze.name);
                    assert!(!paths.contains(&path), "{} repeats a task", maze.name);
                    paths.push(path);
                }
                let verdict = Aliasing::of_mazes(&seq.mazes).unwrap();
                assert_eq!((verdict.pairs, verdict.aliased_pairs), (28, 0), "{name}");
                assert!(verdict.solvable && verdict.conflict.is_none(), "{name}");
                for (k, c) in seq.changes.iter().enumerate() {
                    changes += 1;
                    in_turn += usize::from(*c == change_of_task(k + 1));
                }
                assert_eq!(generate_sequence(kind, n, seed, 8, true).unwrap(), seq);
                let drawn = generate_sequence(kind, n, seed, 8, false).unwrap();
                aliased_as_drawn +=
                    usize::from(!Aliasing::of_mazes(&drawn.mazes).unwrap().solvable);
                sequences += 1;
            }
        }
    }
    assert_eq!(sequences, 360);
    eprintln!(
        "{in_turn} of {changes} changes in turn; {aliased_as_drawn} of {sequences} aliased as drawn"
    );
    assert!(
        in_turn * 100 >= changes * 90,
        "{in_turn} of {changes} in turn"
    );
    assert!(
        aliased_as_drawn * 10 >= sequences * 9,
        "{aliased_as_drawn} of {sequences}"
    );
}
