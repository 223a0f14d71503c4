//! Seeded random streams. Every random choice in `tth` comes from a ChaCha8 generator, so the
//! same seed gives the same run on every machine; [`stream`] derives independent streams of one
//! seed, one per component that draws (exploration, environment seeds, tie-breaking), so adding
//! draws to one component never shifts another's.
//!
//! ```
//! use tth_core::rng::{Rng, stream};
//! use tth_core::rand::RngExt;
//!
//! let mut a: Rng = stream(7, 1);
//! let mut b = stream(7, 1);
//! assert_eq!(a.random::<u64>(), b.random::<u64>()); // same seed and stream, same draws
//! let mut c = stream(7, 2);
//! assert_ne!(stream(7, 1).random::<u64>(), c.random::<u64>()); // another stream
//! ```
//!
//! # The seed tree
//!
//! A seed is never made from another by arithmetic (`seed + 1`, `2 * seed + 1`): two such rules
//! meet (seed 1 plus 10 is seed 11 plus 0), and two components that should differ then draw
//! alike. Instead every component draws from its own *named* stream of the seed it is given,
//! and a component that needs seeds for parts of its own (one per trial, per robot, per
//! candidate network) draws them from a named stream ([`seeds`]). Each crate keeps its stream
//! ids as named constants in one place:
//!
//! | seed | stream ids | where |
//! |------|------------|-------|
//! | a network's `initial_weights` seed | [`INITIAL_WEIGHTS_STREAM`] | here |
//! | a run's seed | `tth_rl::phases::streams` (1-4), `tth_rl::midlife` (5) | `tth-rl` |
//! | an episode's seed | `tth_rl::rollout::TIE_STREAM`, the environments' own | `tth-rl`, adapters |
//! | a maze family's seed | `tth_maze::family::streams` | `tth-maze` |
//! | a simulated robot's seed, a perception training seed | `tth_khepera::streams` (`0x4b0000` up) | `tth-khepera` |
//! | a small network's seed | `tth_nets::streams` | `tth-nets` |
//! | a sequence run's seed | `tth_sequences::benchmark::streams` | `tth-sequences` |
//!
//! One seed may feed several of these (a paper run's seed trains its perception, runs its
//! imitation and its phases; an episode's seed drives a robot and breaks the rollout's ties):
//! the ids of such streams are apart (`tth-khepera`'s test
//! `no_id_is_another_crates_for_the_same_seed` checks its own against the others).
//!
//! Stream 0 of a seed draws exactly what a generator seeded with that seed alone draws, so a
//! stream the user's seed feeds directly keeps its draws when it is named stream 0.

use rand::{RngExt, SeedableRng};

/// The random generator every `tth` component draws from: ChaCha8, serialisable (a saved
/// generator continues mid-stream).
pub type Rng = rand_chacha::ChaCha8Rng;

/// Stream number `stream` of the generator seeded with `seed`.
pub fn stream(seed: u64, stream: u64) -> Rng {
    let mut rng = Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    rng
}

/// The stream a network's uniform initial weights are drawn from (stream 0 of its seed: the
/// draws of a generator seeded with that seed alone).
pub const INITIAL_WEIGHTS_STREAM: u64 = 0;

/// Seeds for the parts of a component, drawn in order from stream `stream` of `seed`: the
/// `k`-th part gets the `k`-th draw, so parts never share a seed by an arithmetic accident and
/// adding parts at the end changes none of the earlier ones.
///
/// ```
/// use tth_core::rng::seeds;
///
/// let a: Vec<u64> = seeds(1, 7).take(3).collect();
/// assert_eq!(a, seeds(1, 7).take(3).collect::<Vec<_>>()); // same seed, same parts
/// assert_ne!(a[1], seeds(11, 7).next().unwrap()); // seed 1's part 1 is not seed 11's part 0
/// ```
pub fn seeds(seed: u64, stream_id: u64) -> impl Iterator<Item = u64> {
    let mut rng = stream(seed, stream_id);
    std::iter::repeat_with(move || rng.random::<u64>())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stream_zero_is_the_seed_alone() {
        let mut a = stream(42, 0);
        let mut b = Rng::seed_from_u64(42);
        for _ in 0..8 {
            assert_eq!(a.random::<u64>(), b.random::<u64>());
        }
    }

    #[test]
    fn parts_of_nearby_seeds_do_not_meet() {
        // The arithmetic this replaces gave seed s part c the seed s + 10c: seed 1 part 1 and
        // seed 11 part 0 drew alike. Drawn parts of seeds 1-20, 50 parts each, are all apart.
        let mut all: Vec<u64> = (1..=20).flat_map(|s| seeds(s, 3).take(50)).collect();
        let n = all.len();
        all.sort_unstable();
        all.dedup();
        assert_eq!(all.len(), n);
        assert_ne!(seeds(1, 3).nth(1), seeds(11, 3).next());
    }
}
