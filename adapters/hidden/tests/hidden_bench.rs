//! The hidden-state benchmarks' figures that run in seconds: the cheese maze's target for the
//! TTH learner, what the T-maze asks of memory (a unit as high as the corridor is long; a
//! window of k reaches k - 1 moves back and no further), and the Tiger problem at depth 2.

use tth_core::Clock;
use tth_hidden::report::Summary;
use tth_hidden::run::run_with;
use tth_hidden::ties::Ties;
use tth_hidden::{LearnerSpec, RunRecord, Task, TthSettings};

fn runs(
    task: &Task,
    spec: &LearnerSpec,
    seeds: std::ops::Range<u64>,
    budget: u64,
) -> Vec<RunRecord> {
    let oracle = task.oracle().unwrap();
    seeds
        .map(|seed| run_with(task, &oracle, spec, seed, budget).unwrap())
        .collect()
}

/// Issue 14's target: seeds 1-10, every run's greedy policy optimal (the exact test from all
/// ten start cells), in a median of at most 3,000 environment steps.
#[test]
#[cfg_attr(debug_assertions, ignore = "ten runs: release only")]
fn cheese_maze_tth_ten_of_ten_within_a_median_of_3000_steps() {
    let task = Task::Cheese;
    let r = runs(&task, &LearnerSpec::tth_for(&task), 1..11, task.budget());
    let s = Summary::of(&r);
    assert_eq!(s.solved_runs, 10, "{r:?}");
    let median = s.median_steps.unwrap();
    assert!(median <= 3000, "median {median} steps");
    assert!(s.median_units >= 1, "the maze needs context: units grow");
}

/// The window of one (the last action and observation) never gets there: the key of a
/// column cell entered from above is shared by the middle column, whose south is the cheese,
/// and the outer ones, and Q-learning settles on going south from the corners.
#[test]
#[cfg_attr(debug_assertions, ignore = "release only")]
fn cheese_maze_a_window_of_one_is_not_enough() {
    let task = Task::Cheese;
    let r = runs(&task, &LearnerSpec::windowed_for(&task, 1), 1..4, 30_000);
    assert!(r.iter().all(|r| !r.solved), "{r:?}");
}

/// With Ring's clock the TTH remembers the signal through a chain of units: every optimal run
/// at length 4 has a unit of height at least 4 (the junction's choice depends on the input 4
/// steps back).
#[test]
#[cfg_attr(debug_assertions, ignore = "ten runs: release only")]
fn t_maze_needs_a_unit_as_high_as_the_corridor_on_rings_clock() {
    let task = Task::TMaze { length: 4 };
    let r = runs(
        &task,
        &TthSettings::ring_tmaze().spec(),
        1..11,
        task.budget(),
    );
    assert_eq!(Summary::of(&r).solved_runs, 10, "{r:?}");
    for run in &r {
        assert!(run.height >= 4, "seed {}: height {}", run.seed, run.height);
    }
}

/// The T-maze counts of docs/hidden-state-benchmarks.md, seeds 1-10, budget 500,000 steps:
/// with the clock on input changes and ties broken per trial (the chosen settings) every run
/// is optimal at N = 40 and at N = 70 (Bakker's longest), with a handful of units of height at
/// most 5, not a chain as long as the corridor. Each change alone falls short: Ring's clock
/// with ties per trial solves none at N = 40 (the chain), the clock alone none at N = 70 (no
/// trial reaches the junction).
#[test]
#[cfg_attr(debug_assertions, ignore = "forty runs: release only")]
fn t_maze_forty_and_seventy_ten_of_ten() {
    for length in [40, 70] {
        let task = Task::TMaze { length };
        let r = runs(&task, &LearnerSpec::tth_for(&task), 1..11, 500_000);
        let s = Summary::of(&r);
        assert_eq!(s.solved_runs, 10, "N = {length}: {r:?}");
        assert!(s.max_units <= 20, "N = {length}: {r:?}");
        assert!(r.iter().all(|r| r.height <= 5), "N = {length}: {r:?}");
    }
    let chosen = TthSettings::chosen(&Task::TMaze { length: 70 });
    let clock_alone = chosen.with_ties(Ties::EachStep);
    let task = Task::TMaze { length: 70 };
    let r = runs(&task, &clock_alone.spec(), 1..4, 500_000);
    assert!(r.iter().all(|r| !r.solved && r.units == 0), "{r:?}");
    let ties_alone = chosen.with_clock(Clock::EveryStep);
    let task = Task::TMaze { length: 40 };
    let r = runs(&task, &ties_alone.spec(), 1..2, 500_000);
    assert!(r.iter().all(|r| !r.solved), "{r:?}");
}

/// A window of 3 sees the start from the junction of a corridor of 2 and learns it; at 3 the
/// signal has left the window and no run can be optimal.
#[test]
fn t_maze_a_window_of_k_reaches_k_minus_1_moves() {
    let spec = LearnerSpec::windowed_for(&Task::TMaze { length: 2 }, 3);
    let short = runs(&Task::TMaze { length: 2 }, &spec, 1..11, 100_000);
    assert_eq!(Summary::of(&short).solved_runs, 10, "{short:?}");
    let long = runs(&Task::TMaze { length: 3 }, &spec, 1..4, 20_000);
    assert!(long.iter().all(|r| !r.solved));
}

/// Tiger to depth 2 (every belief the optimal policy visits): the TTH and the window of 2
/// learn it in every run; the window of 1 cannot (after one listen it must listen again,
/// after two alike it must open, and both look the same to it).
#[test]
#[cfg_attr(debug_assertions, ignore = "ten runs: release only")]
fn tiger_to_depth_two() {
    let task = Task::Tiger { depth: 2 };
    for spec in [
        LearnerSpec::tth_for(&task),
        LearnerSpec::windowed_for(&task, 2),
    ] {
        let r = runs(&task, &spec, 1..11, task.budget());
        assert_eq!(Summary::of(&r).solved_runs, 10, "{}: {r:?}", spec.name());
    }
    let one = runs(&task, &LearnerSpec::windowed_for(&task, 1), 1..4, 20_000);
    assert!(one.iter().all(|r| !r.solved));
}
