//! The embedded Reber grammar (Hochreiter and Schmidhuber 1997) with a TTH. Nothing is
//! published for it; what is measured (`tth sequences embedded-reber`) is that the TTH does
//! not solve it, and this file pins down why: a TTH whose highest unit has height `h` predicts
//! from the last `h + 1` symbols only, so it cannot carry the second symbol across an inner
//! string longer than that.

use std::collections::HashMap;
use tth_sequences::benchmark::{TthSetup, embedded_reber_sets};
use tth_sequences::epochs::{EpochProtocol, accuracy};
use tth_sequences::reber::{self, P, T};
use tth_sequences::{SequenceLearner, TthLearner};

/// The random draws here: stream 0 of each seed (`tth_core::rng::stream`), the draws of the
/// seed alone.
const DRAWS: u64 = 0;

#[test]
fn a_tth_sees_a_window_as_deep_as_its_height() {
    let setup = TthSetup::embedded_reber();
    let mut learner = TthLearner::new(setup.config.build().unwrap(), setup.update);
    let (train, test) = embedded_reber_sets(1);
    let outcome = EpochProtocol::embedded_reber(4)
        .run(
            &mut learner,
            &train,
            &test,
            &mut tth_core::rng::stream(1, DRAWS),
            &mut |_| {},
        )
        .unwrap();
    assert!(!outcome.solved);
    let h = learner.height();
    assert!(h >= 1, "units were grown");

    // The prediction after the inner string's E, grouped by the last h + 1 symbols seen.
    let mut rng = tth_core::rng::stream(7, DRAWS);
    let mut by_window: HashMap<Vec<usize>, Vec<(usize, Vec<f64>)>> = HashMap::new();
    for _ in 0..2_000 {
        let s = reber::embedded_string(&mut rng);
        let at = s.len() - 3; // the inner E: next comes the second symbol again
        if at < h + 2 {
            continue; // the window reaches back to the second symbol
        }
        learner.reset();
        let mut out = Vec::new();
        for &sym in &s.symbols[..=at] {
            out = learner.observe(sym).unwrap().to_vec();
        }
        let window = s.symbols[at - h..=at].to_vec();
        by_window
            .entry(window)
            .or_default()
            .push((s.symbols[1], out));
    }
    let mut conflicts = 0;
    for group in by_window.values() {
        let has = |x| group.iter().any(|(second, _)| *second == x);
        if has(T) && has(P) {
            conflicts += 1;
            // Same window, different answer wanted: the outputs are the same, so one is wrong.
            let first = &group[0].1;
            for (_, out) in group {
                for (a, b) in first.iter().zip(out) {
                    assert!((a - b).abs() < 1e-9, "outputs differ: {a} vs {b}");
                }
            }
        }
    }
    assert!(conflicts > 0, "some windows serve both T and P strings");
    assert!(accuracy(&mut learner, &test).unwrap() < 1.0);
}
