//! The generated mazes perception is trained and measured on, their event counts read from
//! the mazes themselves (the grid's optimal path), not from the arithmetic that asks for them:
//! a set's family of kind slot `i` asks for `4 + (3 i + seed) mod 9` events, so one training
//! seed's families have three event counts only (every kind one of them, both training
//! families of a kind the same), and the nine counts 4 to 12 appear only over the seeds
//! (docs/simulator.md says so).

use std::collections::BTreeSet;
use tth_khepera::training::{MazeSet, perception_mazes};
use tth_maze::path_events;

/// The event counts of the originals of `set` for `seed`, in order (every original is
/// followed by its changed versions: three in the training and test sets, one in validation).
fn original_counts(set: MazeSet, seed: u64) -> Vec<usize> {
    let versions = if set == MazeSet::Validation { 2 } else { 4 };
    perception_mazes(set, seed)
        .iter()
        .step_by(versions)
        .map(|m| {
            path_events(m)
                .expect("a generated maze has a way to its goal")
                .len()
        })
        .collect()
}

#[test]
fn a_training_seed_sees_three_event_counts_and_the_seeds_together_4_to_12() {
    let mut all = BTreeSet::new();
    for seed in 1..=9 {
        let counts = original_counts(MazeSet::Training, seed);
        assert_eq!(counts.len(), 12, "two families of each of six kinds");
        let distinct: BTreeSet<usize> = counts.iter().copied().collect();
        let (lo, hi) = (*distinct.first().unwrap(), *distinct.last().unwrap());
        assert_eq!(distinct.len(), 3, "seed {seed}: {counts:?}");
        assert_eq!(hi - lo, 6, "seed {seed}: three apart each: {counts:?}");
        // Both families of a kind (slots i and i + 6) have the same count.
        assert_eq!(counts[..6], counts[6..], "seed {seed}");
        all.extend(distinct);
    }
    assert_eq!(all, (4..=12).collect::<BTreeSet<_>>());
    // Seed 1, the built-in senses': 5, 8 and 11 events only.
    let seed1: BTreeSet<usize> = original_counts(MazeSet::Training, 1).into_iter().collect();
    assert_eq!(seed1, BTreeSet::from([5, 8, 11]));
}

#[test]
fn the_test_and_validation_sets_ask_the_same_counts_as_training() {
    for seed in [1, 5] {
        let training: BTreeSet<usize> = original_counts(MazeSet::Training, seed)
            .into_iter()
            .collect();
        for set in [MazeSet::Test, MazeSet::Validation] {
            let counts = original_counts(set, seed);
            assert_eq!(counts.len(), 6, "one family of each kind");
            assert!(counts.iter().all(|c| training.contains(c)), "{counts:?}");
        }
    }
}
