//! The example adapter through the library: tth-rl's environment suite accepts it, and a TTH
//! Q-learner learns a shortest path from every start state.

use tth_gridworld::{GridWorld, learn};
use tth_rl::env_suite::check_environment;

const ROOM: &str = "
    #######
    #.....#
    #.##..#
    #..#..#
    #.....#
    #....G#
    #######
";

#[test]
fn the_suite_accepts_the_grid_world() {
    check_environment(|| GridWorld::parse(ROOM).unwrap(), &[1, 2]);
    assert_eq!(
        GridWorld::parse(ROOM).unwrap().shortest().iter().max(),
        Some(&8)
    );
}

#[test]
fn a_bad_map_is_refused_by_place() {
    let err = GridWorld::parse("###\n#.G\n###").unwrap_err();
    assert_eq!(err, "row 2, column 3: a wall '#' expected");
    assert!(
        GridWorld::parse("###\n#.#\n###")
            .unwrap_err()
            .contains("no goal")
    );
}

#[test]
fn q_learning_on_a_tth_finds_a_shortest_path_from_every_start() {
    let starts = GridWorld::parse(ROOM).unwrap().shortest().len();
    assert_eq!(starts, 21);
    // Untrained, the greedy path is a shortest one from 1 start of 21.
    assert_eq!(learn(ROOM, 1, 0).unwrap(), 1);
    // 2,400 trials (about 114 from each start) was chosen on seeds 1-10, where 1,200 left 1 to
    // 3 starts short on five seeds; seeds 11-20 are held out.
    for seed in 1..=20 {
        let optimal = learn(ROOM, seed, 2400).unwrap();
        assert_eq!(
            optimal, starts,
            "seed {seed}: {optimal} of {starts} starts optimal"
        );
    }
}

/// The adapter stays small enough to read as an example: under 150 lines, everything an
/// outside task needs to plug in.
#[test]
fn the_adapter_is_under_150_lines() {
    let lines = include_str!("../src/lib.rs").lines().count();
    assert!(
        lines < 150,
        "examples/gridworld/src/lib.rs has {lines} lines"
    );
}
