//! Randomised plans and run folders (issue 22), a bounded number of cases in CI
//! (`examples/hostile_campaign.rs` runs 10^5 per surface): mutated valid files and random
//! bytes. No input may panic, and none may allocate more than a bounded multiple of its size
//! (a counting allocator measures each; the test runs alone in its process).

#[path = "support/hostile.rs"]
mod hostile;

use hostile::{Corpus, Surface, feed, generator, next_input};

/// Inputs per surface: a few seconds in all, in release.
const CASES: u64 = 400;

/// The test's seed (each surface draws from its own stream of it).
const SEED: u64 = 22;

/// The most a surface may allocate for an input of `len` bytes (a plan's mazes are read from
/// disk, a few kilobytes each, beside the input).
fn bound(len: usize) -> usize {
    64 * len + (8 << 20)
}

#[test]
fn no_plan_or_folder_input_panics_or_allocates_out_of_bounds() {
    let corpus = Corpus::new();
    for surface in Surface::ALL {
        for file in corpus.of(surface) {
            assert!(
                feed(surface, file, &corpus).0,
                "{}: a valid file is refused",
                surface.name()
            );
        }
        let mut rng = generator(SEED, surface);
        for _ in 0..CASES {
            let input = next_input(&mut rng, corpus.of(surface));
            let (_, peak) = feed(surface, &input, &corpus);
            assert!(
                peak <= bound(input.len()),
                "{}: {peak} bytes allocated for an input of {}: {:?}",
                surface.name(),
                input.len(),
                String::from_utf8_lossy(&input)
            );
        }
    }
}
