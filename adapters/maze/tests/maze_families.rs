//! The maze generator's promises, over every kind, every event count from 4 to 16 and ten
//! seeds (and the whole supported range, to 24, for three more): the planner finds exactly the events asked
//! for; the files read back as written; the changed versions have another optimal event
//! sequence and are still solvable; every cell has at most one lamp beside it; the start
//! faces an open way; the same request gives the same maze; and each kind's decision points
//! are what the kind says. Lifelong sequences: every task sound, each one's events different
//! from every earlier task's, the changes made in turn (goal, wall, start) wherever one is
//! possible.

use tth_maze::family::{
    Change, Family, GenError, GenSpec, Kind, MAX_EVENTS, MIN_EVENTS, change_of_task, generate,
    generate_family, generate_sequence,
};
use tth_maze::{Action, Sensation};
use tth_maze::{Heading, Maze, facts, parse_maze, plan};

fn events(maze: &Maze) -> Vec<(Sensation, Action)> {
    plan(maze)
        .unwrap_or_else(|| panic!("{}: no way to the goal", maze.name))
        .iter()
        .map(|e| (e.sensation, e.action))
        .collect()
}

/// Ways out of each decision point between the start and the goal, in route order.
fn ways(maze: &Maze) -> Vec<usize> {
    let ev = plan(maze).unwrap();
    ev[1..ev.len() - 1]
        .iter()
        .map(|e| {
            Heading::ALL
                .into_iter()
                .filter(|h| maze.open(e.pos, *h))
                .count()
        })
        .collect()
}

fn check_sound(maze: &Maze) {
    let f = facts(maze);
    assert!(
        f.ambiguous_cells.is_empty(),
        "{}: {:?}",
        maze.name,
        f.ambiguous_cells
    );
    assert!(f.start_faces_open, "{}: the start faces a wall", maze.name);
    assert_eq!(f.goals.len(), 1);
    assert_eq!(
        parse_maze(&maze.to_text()).as_ref(),
        Ok(maze),
        "{}",
        maze.name
    );
}

fn check_family(fam: &Family, kind: Kind, n: usize) {
    let original = events(&fam.original);
    assert_eq!(original.len(), n, "{}", fam.original.name);
    for change in [
        None,
        Some(Change::Goal),
        Some(Change::Wall),
        Some(Change::Start),
    ] {
        let maze = fam.get(change);
        check_sound(maze);
        assert_eq!(
            (maze.rows, maze.cols),
            (fam.original.rows, fam.original.cols)
        );
        if change.is_some() {
            let changed = events(maze);
            assert_ne!(changed, original, "{}", maze.name);
            assert!(changed.len() >= 3, "{}", maze.name);
        }
    }
    let ev = plan(&fam.original).unwrap();
    let first = ev[0];
    assert_eq!(
        (first.sensation, first.action),
        (Sensation::NoLight, Action::MoveForward)
    );
    let goal = ev[n - 1].sensation;
    let inner: Vec<Sensation> = ev[1..n - 1].iter().map(|e| e.sensation).collect();
    let w = ways(&fam.original);
    let name = &fam.original.name;
    match kind {
        Kind::Corners => assert!(w.iter().all(|&k| k == 2), "{name}: {w:?}"),
        Kind::Tjunction => assert!(w.iter().all(|&k| k == 3), "{name}: {w:?}"),
        Kind::Crossing => {
            let crossings = w.iter().filter(|&&k| k == 4).count();
            assert!(w.iter().all(|&k| k == 2 || k == 4), "{name}: {w:?}");
            assert_eq!(crossings, (2 * (n - 2)).div_ceil(3), "{name}: {w:?}");
        }
        Kind::SideLamps => {
            assert!(w.iter().all(|&k| k == 2 || k == 3), "{name}: {w:?}");
            assert!(!inner.contains(&Sensation::LightAhead), "{name}");
            assert!(inner.iter().any(|s| *s != Sensation::NoLight), "{name}");
        }
        Kind::GoalLamp => {
            assert!(w.iter().all(|&k| k == 2 || k == 3), "{name}: {w:?}");
            assert!(
                matches!(goal, Sensation::LightLeft | Sensation::LightRight),
                "{name}"
            );
        }
        Kind::Mixed => assert!(w.iter().all(|&k| (2..=4).contains(&k)), "{name}"),
    }
    if kind != Kind::GoalLamp && kind != Kind::Mixed {
        assert_eq!(goal, Sensation::LightAhead, "{name}");
    }
}

#[test]
fn every_kind_and_event_count_from_4_to_16_over_ten_seeds() {
    for kind in Kind::ALL {
        for n in 4..=16 {
            for seed in 1..=10 {
                let fam = generate_family(kind, n, seed).unwrap_or_else(|e| panic!("{e}"));
                check_family(&fam, kind, n);
            }
        }
    }
}

#[test]
fn the_whole_supported_range_over_three_seeds() {
    for kind in Kind::ALL {
        for n in MIN_EVENTS..=MAX_EVENTS {
            for seed in 11..=13 {
                let fam = generate_family(kind, n, seed).unwrap_or_else(|e| panic!("{e}"));
                check_family(&fam, kind, n);
            }
        }
    }
    assert_eq!(
        generate_family(Kind::Mixed, 3, 1),
        Err(GenError::EventsOutOfRange(3))
    );
    assert_eq!(
        generate_family(Kind::Mixed, MAX_EVENTS + 1, 1),
        Err(GenError::EventsOutOfRange(MAX_EVENTS + 1))
    );
}

#[test]
fn same_request_same_maze_other_seed_other_maze() {
    for kind in Kind::ALL {
        let spec = GenSpec {
            kind,
            events: 9,
            seed: 5,
            change: Some(Change::Wall),
        };
        let a = generate(&spec).unwrap();
        assert_eq!(generate(&spec).unwrap(), a);
        assert_eq!(a.name, format!("{kind}-9e-s5-wall-moved"));
        let other = generate(&GenSpec { seed: 6, ..spec }).unwrap();
        assert_ne!(other.cells, a.cells);
        // The original is the same whichever version was asked for.
        let original = generate(&GenSpec {
            change: None,
            ..spec
        })
        .unwrap();
        assert_eq!(original, generate_family(kind, 9, 5).unwrap().original);
    }
}

#[test]
fn sequences_of_six_tasks_change_in_turn_and_never_repeat_a_task() {
    let (mut changes, mut in_turn) = (0, 0);
    for kind in Kind::ALL {
        for n in [4, 8, 12, 16] {
            for seed in 1..=3 {
                let seq = generate_sequence(kind, n, seed, 6, false).unwrap();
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
                assert_eq!(generate_sequence(kind, n, seed, 6, false).unwrap(), seq);
            }
        }
    }
    // Out of turn only where the change in turn had no candidate left.
    assert!(
        in_turn * 100 >= changes * 95,
        "{in_turn} of {changes} in turn"
    );
}
