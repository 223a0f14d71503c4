//! Mozer's variable-gap tasks under Ring's protocol: epochs and units against Ring's table
//! (gaps 2, 4, 6, 8, 10, 24: 4, 6, 8, 10, 12, 26 epochs; 10, 15, 19, 23, 27, 49 units).

use tth_sequences::benchmark::{self, TthSetup};
use tth_sequences::epochs::EpochProtocol;
use tth_sequences::gap::GapTask;
use tth_sequences::report::ring_gap;

/// The epochs of docs/ring.md for the TTH (gaps 2 to 24), which the changes made for Ring's Reber
/// figure (issue 14) must keep: the task and the zero initial weights are deterministic, so a
/// change of the learning rule shows here as a change of epochs.
const OUR_EPOCHS: [(usize, u64); 6] = [(2, 7), (4, 8), (6, 10), (8, 13), (10, 15), (24, 34)];

/// Runs three seeds of a gap and checks each against Ring: solved, epochs within 2x, units
/// within 1.5x (either way); and the epochs against docs/ring.md's.
fn check_gap(gap: usize) {
    let task = GapTask::new(gap).unwrap();
    let setup = TthSetup::gap(task);
    let (epochs, units) = ring_gap(gap).unwrap();
    let ours = OUR_EPOCHS.iter().find(|(g, _)| *g == gap).unwrap().1;
    for seed in 1..=3 {
        let r = benchmark::gap_tth(&setup, task, seed, &EpochProtocol::gap(1_000), &mut |_| {})
            .unwrap();
        assert!(r.solved, "gap {gap}, seed {seed}");
        assert_eq!(
            r.presentations, ours,
            "gap {gap}, seed {seed}: the epochs of docs/ring.md"
        );
        assert_eq!(r.test_accuracy, 1.0);
        let ratio = r.presentations as f64 / epochs as f64;
        assert!(
            (0.5..=2.0).contains(&ratio),
            "gap {gap}: {} epochs, Ring {epochs}",
            r.presentations
        );
        let ratio = r.high_level_units as f64 / units as f64;
        assert!(
            (1.0 / 1.5..=1.5).contains(&ratio),
            "gap {gap}: {} units, Ring {units}",
            r.high_level_units
        );
        // Remembering the trigger across the gap takes a chain of units as deep as the gap.
        assert!(r.max_height >= gap, "gap {gap}: height {}", r.max_height);
    }
}

#[test]
fn gaps_2_to_10_match_ring() {
    for gap in [2, 4, 6, 8, 10] {
        check_gap(gap);
    }
}

#[test]
#[cfg_attr(debug_assertions, ignore = "a 24-deep chain: release only")]
fn gap_24_matches_ring() {
    check_gap(24);
}

/// Ring's eta 1.5 with online updates diverges on the deep chains (spec/tth.md), and the
/// error says so instead of carrying on with non-finite weights.
#[test]
fn online_updates_at_ring_eta_diverge_and_say_so() {
    let task = GapTask::new(4).unwrap();
    let mut setup = TthSetup::gap(task);
    setup.update = tth_core::UpdateMode::Online;
    let err =
        benchmark::gap_tth(&setup, task, 1, &EpochProtocol::gap(1_000), &mut |_| {}).unwrap_err();
    assert!(err.to_string().contains("diverged"), "{err}");
}

/// The random variant is out of the TTH's reach, as measured: its context is a window of the
/// last `h + 1` inputs reached through units on particular input weights, so every random
/// filling of the gap needs units of its own. It keeps growing units, far beyond the fixed
/// task's 12 for gap 4, without predicting fresh sequences. (Ring published no figure for it.)
#[test]
fn random_intervening_symbols_defeat_the_tth() {
    let task = GapTask::new(4).unwrap();
    let setup = TthSetup::gap(task);
    let r = benchmark::random_gap_tth(&setup, task, 10, 1, &EpochProtocol::gap(60), &mut |_| {})
        .unwrap();
    assert!(!r.solved, "{r:?}");
    assert!(r.test_accuracy < 0.5, "{r:?}");
    assert!(r.high_level_units > 3 * 12, "{r:?}");
}
