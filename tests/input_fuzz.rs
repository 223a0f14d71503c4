//! Randomised inputs for every loader of the user's files (issue 11), a bounded number of
//! cases in CI (`examples/input_campaign.rs` runs the long campaign): mutated valid files
//! (numbers, symbols, lines, special characters, bytes; checkpoints re-framed so the changes
//! pass the checksum) and random bytes. No input may panic, and none may allocate more than a
//! bounded multiple of its size (a counting allocator measures each load).
//!
//! One test, run alone in its process, so the allocator counts this test's loads only.

#[path = "support/fuzz.rs"]
mod fuzz;

use fuzz::{Loader, allocation_bound, corpus, exercise, load, next_input};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

/// Cases per loader: a few seconds in all, in release.
const CASES: u32 = 3_000;

#[test]
fn no_input_panics_or_allocates_out_of_bounds() {
    for loader in Loader::ALL {
        let files = corpus(loader);
        for file in &files {
            let (loaded, _) = load(loader, file);
            assert!(
                loaded.is_some(),
                "{}: a valid file is refused",
                loader.name()
            );
        }
        let mut runner = TestRunner::new(Config {
            cases: CASES,
            failure_persistence: None,
            ..Config::default()
        });
        let result = runner.run(&any::<u64>(), |seed| {
            let mut rng = fuzz::generator(seed);
            let input = next_input(&mut rng, loader, &files);
            let (loaded, peak) = load(loader, &input);
            prop_assert!(
                peak <= allocation_bound(input.len()),
                "{}: {} bytes allocated for an input of {}",
                loader.name(),
                peak,
                input.len()
            );
            if let Some(loaded) = loaded {
                exercise(loaded);
            }
            Ok(())
        });
        if let Err(e) = result {
            panic!("{}: {e}", loader.name());
        }
        let raw = runner.run(&prop::collection::vec(any::<u8>(), 0..1024), |bytes| {
            let (loaded, peak) = load(loader, &bytes);
            prop_assert!(peak <= allocation_bound(bytes.len()));
            if let Some(loaded) = loaded {
                exercise(loaded);
            }
            Ok(())
        });
        if let Err(e) = raw {
            panic!("{} (random bytes): {e}", loader.name());
        }
    }
}
