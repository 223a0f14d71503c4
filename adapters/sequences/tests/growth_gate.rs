//! The growth gate of the TTH learner: open, it is Ring's rule to the bit; shut, nothing grows;
//! at rank 2 it holds growth back where the symbol that came was predicted. (Here rather than
//! beside the learner so that the learner's module does not reach the benchmark's setups.)

use tth_sequences::benchmark::TthSetup;
use tth_sequences::learner::{GrowthGate, SequenceLearner, TthLearner};
use tth_sequences::reber::{self, SYMBOLS};

/// The random draws here: stream 0 of each seed (`tth_core::rng::stream`), the draws of the
/// seed alone.
const DRAWS: u64 = 0;

/// Presents `strings` Reber strings of seed 5 to `learner`, online; returns every output
/// it gave, in order.
fn feed(learner: &mut TthLearner, strings: usize) -> Vec<f64> {
    let mut rng = tth_core::rng::stream(5, DRAWS);
    let mut seen = Vec::new();
    for _ in 0..strings {
        let s = reber::stream_string(&mut rng);
        for (k, &sym) in s.symbols.iter().enumerate() {
            seen.extend_from_slice(learner.observe(sym).unwrap());
            learner.learn(s.next[k].unwrap()).unwrap();
        }
    }
    seen
}

fn learner(gate: GrowthGate) -> TthLearner {
    let setup = TthSetup::reber_softmax();
    TthLearner::new(setup.config.build().unwrap(), setup.update).with_gate(gate)
}

/// Rank 0 counts every step as a surprise, so the gated learner is Ring's to the bit
/// (the same errors through the same rule), units included.
#[test]
fn a_gate_that_always_opens_changes_nothing() {
    let mut always = learner(GrowthGate::Always);
    let mut open = learner(GrowthGate::Surprised { rank: 0 });
    assert_eq!(feed(&mut always, 60), feed(&mut open, 60));
    assert!(always.units() > 0, "the ungated learner grows");
    assert_eq!(always.units(), open.units());
    assert_eq!(always.net.growth_log(), open.net.growth_log());
}

/// With the rank at the alphabet's size the symbol that came is always predicted, so
/// nothing grows; at rank 2 growth is rarer than ungated.
#[test]
fn the_gate_holds_growth_back_where_the_symbol_that_came_was_predicted() {
    let mut shut = learner(GrowthGate::Surprised {
        rank: SYMBOLS.len(),
    });
    feed(&mut shut, 60);
    assert_eq!(shut.units(), 0);
    let mut always = learner(GrowthGate::Always);
    let mut gated = learner(GrowthGate::Surprised { rank: 2 });
    feed(&mut always, 20);
    feed(&mut gated, 20);
    assert!(
        0 < gated.units() && gated.units() < always.units(),
        "gated {} against {}",
        gated.units(),
        always.units()
    );
}

/// A tie with the symbol that came counts against it, as in the criterion.
#[test]
fn surprise_counts_ties_against_the_symbol_that_came() {
    let l = learner(GrowthGate::Surprised { rank: 2 });
    // Zero weights: every output ties, so every symbol is a surprise at rank 2.
    assert!(l.surprised(0, 2));
    assert!(!l.surprised(0, SYMBOLS.len()));
}
