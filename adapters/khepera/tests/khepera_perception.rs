//! The learner's senses: the shipped ones are exactly what their named command trains, and
//! every network meets its figure on held-out data.

use tth_khepera::SimConfig;
use tth_khepera::senses::SavedSenses;
use tth_khepera::training::{senses_for, train_saved};

const SHIPPED: &str = include_str!("../../../data/perception/ksim-seed1.json");

/// `tth perception --seed 1 --out data/perception/ksim-seed1.json` writes this file; training
/// again with seed 1 must give it to the byte (same machine and build; the networks use `tanh`
/// and `exp`, whose last bit may differ between platforms' maths libraries).
#[test]
fn retraining_with_seed_1_gives_the_shipped_senses_to_the_byte() {
    let saved = train_saved(1, &SimConfig::with_noise(true));
    let text = saved.to_json();
    assert!(
        text == SHIPPED,
        "the shipped senses are stale: run `cargo run --release -- perception --seed 1 --out \
         data/perception/ksim-seed1.json`"
    );
    assert_eq!(SavedSenses::from_json(&text).unwrap(), saved);
}

/// The built-in senses' figures on held-out data (the test families), as docs/simulator.md's row for
/// training seed 1 states them.
#[test]
fn the_shipped_senses_meet_their_held_out_figures() {
    let r = SavedSenses::from_json(SHIPPED).unwrap().report;
    assert!(r.light_accuracy >= 0.99, "{r:?}");
    assert!((100.0 * r.light_accuracy - 100.0).abs() < 0.05, "{r:?}");
    assert!((r.distance_mean_error_mm - 1.3).abs() < 0.05, "{r:?}");
    assert!((r.distance_max_error_mm - 28.4).abs() < 0.05, "{r:?}");
    assert_eq!((r.departures, r.false_detections), (137, 0), "{r:?}");
    assert!(
        r.turn_recall >= 0.98 && (r.turn_recall - 1.0).abs() < 1e-12,
        "{r:?}"
    );
}

/// Runs with perception seed 1 on the default simulator (the sweep's) take the built-in senses
/// rather than training them again: that simulator is the one they were trained on.
#[test]
fn seed_1_on_the_default_simulator_takes_the_built_in_senses() {
    assert_eq!(SimConfig::default(), SimConfig::with_noise(true));
    let saved = SavedSenses::from_json(SHIPPED).unwrap();
    let (senses, report) = senses_for(1, &SimConfig::default());
    assert_eq!((senses, report), (saved.senses, saved.report));
}
