//! The hidden-state benchmarks as environments: each passes the shared environment suite
//! (determinism for an episode, observations in the space, invalid actions and starts refused,
//! no step after the end), from every start state.

use tth_hidden::cheese::CheeseMaze;
use tth_hidden::tiger::Tiger;
use tth_hidden::tmaze::TMaze;
use tth_rl::env_suite::check_environment;
use tth_rl::{Environment, Episode};

#[test]
fn cheese_maze_passes_the_suite_from_all_ten_cells() {
    assert_eq!(CheeseMaze::env(100).start_states(), 10);
    check_environment(|| CheeseMaze::env(100), &[1, 2, 3]);
}

#[test]
fn t_mazes_pass_the_suite_from_both_signals() {
    for length in [1, 2, 5, 40] {
        let maze = TMaze::new(length).unwrap();
        assert_eq!(maze.env(200).start_states(), 2);
        check_environment(|| maze.env(200), &[1, 2]);
    }
}

#[test]
fn tiger_passes_the_suite_from_either_door() {
    check_environment(|| Tiger::new(50), &[1, 2, 3, 4]);
    // The tiger's side is the start state, the seed only draws what is heard.
    let mut env = Tiger::new(50);
    let mut o = [0.0; 3];
    let mut heard_left = [0, 0];
    for seed in 0..400 {
        for (start, heard) in heard_left.iter_mut().enumerate() {
            env.reset(Episode { seed, start }, &mut o).unwrap();
            env.step(tth_hidden::tiger::LISTEN, &mut o).unwrap();
            *heard += usize::from(o[tth_hidden::tiger::HEAR_LEFT] == 1.0);
        }
    }
    assert!(heard_left[0] > 300 && heard_left[1] < 100, "{heard_left:?}");
}
