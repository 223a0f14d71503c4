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

use rand::SeedableRng;

/// The random generator every `tth` component draws from: ChaCha8, serialisable (a saved
/// generator continues mid-stream).
pub type Rng = rand_chacha::ChaCha8Rng;

/// Stream number `stream` of the generator seeded with `seed`.
pub fn stream(seed: u64, stream: u64) -> Rng {
    let mut rng = Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    rng
}
