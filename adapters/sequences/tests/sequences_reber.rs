//! Ring's Reber experiment (NIPS 5, 1993): the TTH against his table, and the Elman baseline
//! under the same protocol.

use tth_sequences::benchmark::{self, TthSetup};
use tth_sequences::elman::{ElmanConfig, ElmanNet};
use tth_sequences::reading::ReberReading;
use tth_sequences::reber::{self, SYMBOLS};
use tth_sequences::report::Summary;
use tth_sequences::stream::{self, StreamProtocol};

/// The random draws here: stream 0 of each seed (`tth_core::rng::stream`), the draws of the
/// seed alone.
const DRAWS: u64 = 0;

fn runs(
    setup_of: impl Fn(u64) -> TthSetup,
    reading: &ReberReading,
    seeds: std::ops::RangeInclusive<u64>,
) -> Vec<benchmark::RunRecord> {
    seeds
        .map(|seed| {
            benchmark::reber_tth(
                &setup_of(seed),
                seed,
                &reading.protocol(20_000),
                &mut |_| {},
            )
            .unwrap()
        })
        .collect()
}

fn ten_runs(reading: &ReberReading) -> Vec<benchmark::RunRecord> {
    runs(|seed| reading.setup(seed), reading, 1..=10)
}

fn assert_all_solved_and_generalise(runs: &[benchmark::RunRecord]) {
    for r in runs {
        assert!(r.solved, "seed {} did not reach the criterion", r.seed);
        assert_eq!(
            r.test_accuracy, 1.0,
            "seed {}: 128 of 128 fresh strings",
            r.seed
        );
        assert!(r.high_level_units <= 40, "the cap holds");
        assert!(r.presentations >= 100, "the streak itself is 100 strings");
    }
}

/// The mean strings to the criterion over the solved runs, to the tenth docs/sequences.md
/// states it.
fn mean_to_a_tenth(runs: &[benchmark::RunRecord]) -> f64 {
    (Summary::of(runs).mean_presentations.unwrap() * 10.0).round() / 10.0
}

/// The legal-set reading (targets 1 on every legal successor: a different, easier task, whose
/// targets carry the grammar's hidden state), seeds 1-10: every run reaches 100 correct
/// strings in a row and predicts all 128 fresh strings, in a mean of 174.7 strings, well
/// inside the 40-unit cap.
#[test]
#[cfg_attr(debug_assertions, ignore = "ten full runs: release only")]
fn the_legal_set_task_takes_fewer_strings() {
    let runs = ten_runs(&ReberReading::legal_set());
    assert_all_solved_and_generalise(&runs);
    assert_eq!(mean_to_a_tenth(&runs), 174.7);
    assert!(Summary::of(&runs).mean_units <= 25.0);
}

/// Ring's stated reading (targets on the symbol that came), the default, with his linear
/// outputs (`--output linear`): every run solves and generalises, in 347.6 strings on seeds 1-10 and 331.6 on
/// seeds 11-20, against Ring's 206.3; the net wants units up to the cap, as his did.
#[test]
#[cfg_attr(debug_assertions, ignore = "twenty full runs: release only")]
fn ring_stated_reading_with_linear_outputs() {
    let reading = ReberReading::ring_stated();
    assert_eq!(TthSetup::reber(), reading.setup(0));
    let first = ten_runs(&reading);
    assert_all_solved_and_generalise(&first);
    assert_eq!(mean_to_a_tenth(&first), 347.6);
    assert!(Summary::of(&first).mean_units >= 30.0);
    let second = runs(|seed| reading.setup(seed), &reading, 11..=20);
    assert_all_solved_and_generalise(&second);
    assert_eq!(mean_to_a_tenth(&second), 331.6);
}

/// The softmax variant on Ring's stated reading (eta 0.4, chosen on seeds 101-130): seeds 1-10
/// all solve and predict 128 of 128 fresh strings in 311.4 strings; on seeds 11-20 nine of ten
/// solve, in 275.8 strings. Better than the linear outputs, not yet Ring's 206.3.
#[test]
#[cfg_attr(debug_assertions, ignore = "twenty full runs: release only")]
fn ring_stated_reading_with_softmax_outputs() {
    let reading = ReberReading::ring_stated();
    let first = runs(|seed| reading.with_softmax(seed), &reading, 1..=10);
    assert_all_solved_and_generalise(&first);
    assert_eq!(mean_to_a_tenth(&first), 311.4);
    let second = runs(|seed| reading.with_softmax(seed), &reading, 11..=20);
    assert_eq!(Summary::of(&second).solved_runs, 9);
    assert_eq!(mean_to_a_tenth(&second), 275.8);
}

/// Softmax outputs whose growth waits for a surprise (the symbol that came outside the two most
/// active outputs), at eta 0.4, sigma 0.16, Theta 0.6 (chosen with the rank on seeds 101-140 by
/// `examples/reber_surprise.rs`): on the held-out seeds 1-10 and 11-20 every run solves and
/// predicts 128 of 128 fresh strings, in 177.4 and 182.0 strings, under Ring's 206.3, within
/// his 40-unit cap. The default output of `tth sequences reber` on the stated reading; the same
/// task as Ring's: no legal set reaches the learner.
#[test]
#[cfg_attr(debug_assertions, ignore = "twenty full runs: release only")]
fn ring_stated_reading_with_surprise_gated_softmax() {
    let reading = ReberReading::ring_stated();
    let setup = reading.with_surprise(0);
    assert_eq!(setup, TthSetup::reber_surprise());
    assert_eq!(setup.targets, tth_sequences::Targets::Observed);
    let first = runs(|seed| reading.with_surprise(seed), &reading, 1..=10);
    assert_all_solved_and_generalise(&first);
    assert_eq!(mean_to_a_tenth(&first), 177.4);
    let second = runs(|seed| reading.with_surprise(seed), &reading, 11..=20);
    assert_all_solved_and_generalise(&second);
    assert_eq!(mean_to_a_tenth(&second), 182.0);
    assert!(mean_to_a_tenth(&first) <= 206.3 && mean_to_a_tenth(&second) <= 206.3);
}

/// The choice of the default output of `tth sequences reber` on Ring's stated reading, made on
/// the selection seeds 101-140 (`examples/reber_surprise.rs` prints the same table): every
/// output solves all 40 runs with 128 of 128 fresh strings, and the surprise-gated softmax
/// takes the fewest strings (182.45, printed 182.4, against the softmax's 286.1 and Ring's
/// linear outputs' 360.1).
#[test]
#[cfg_attr(debug_assertions, ignore = "120 full runs: release only")]
fn the_surprise_gated_softmax_wins_on_the_selection_seeds() {
    let reading = ReberReading::ring_stated();
    let linear = runs(|seed| reading.setup(seed), &reading, 101..=140);
    let softmax = runs(|seed| reading.with_softmax(seed), &reading, 101..=140);
    let surprise = runs(|seed| reading.with_surprise(seed), &reading, 101..=140);
    for outputs in [&linear, &softmax, &surprise] {
        assert_all_solved_and_generalise(outputs);
    }
    assert_eq!(mean_to_a_tenth(&linear), 360.1);
    assert_eq!(mean_to_a_tenth(&softmax), 286.1);
    // 7,298 strings over 40 runs: 182.45, which the example prints as 182.4 (the nearest
    // double lies below the half) and rounding here would make 182.5; asserted exactly.
    assert_eq!(Summary::of(&surprise).mean_presentations, Some(182.45));
}

/// The same seed gives the same run, string for string and unit for unit.
#[test]
fn a_seed_decides_the_run() {
    let setup = TthSetup::reber();
    let protocol = StreamProtocol::ring1993(20_000);
    let a = benchmark::reber_tth(&setup, 4, &protocol, &mut |_| {}).unwrap();
    let b = benchmark::reber_tth(&setup, 4, &protocol, &mut |_| {}).unwrap();
    assert_eq!(
        (a.presentations, a.high_level_units, a.max_height),
        (b.presentations, b.high_level_units, b.max_height)
    );
    assert!(a.solved);
}

/// A TTH without high-level units cannot predict the grammar: the successors of `T`, `S`, `X`,
/// `V` and `P` depend on the state, not on the symbol. The criterion must not be reachable.
#[test]
fn without_growth_the_criterion_is_out_of_reach() {
    let mut setup = TthSetup::reber();
    setup.config.growth.rule = tth_core::GrowthRule::Never;
    let r = benchmark::reber_tth(&setup, 1, &StreamProtocol::ring1993(2_000), &mut |_| {}).unwrap();
    assert!(!r.solved);
    assert_eq!(r.high_level_units, 0);
    assert!(r.test_accuracy < 0.5, "test accuracy {}", r.test_accuracy);
}

/// The Elman baseline with a small budget learns something measurable: the share of right
/// predictions on fresh strings rises from near chance to most of them.
#[test]
fn elman_learns_the_grammar_measurably() {
    let config = ElmanConfig::reber(SYMBOLS.len());
    let mut net = ElmanNet::new(&config, &mut tth_core::rng::stream(1, DRAWS)).unwrap();
    let mut rng = tth_core::rng::stream(2, DRAWS);
    let fresh: Vec<_> = (0..100).map(|_| reber::stream_string(&mut rng)).collect();
    let before = stream::step_accuracy(&mut net, &fresh).unwrap();
    for _ in 0..300 {
        stream::present(&mut net, &reber::stream_string(&mut rng), true).unwrap();
    }
    let after = stream::step_accuracy(&mut net, &fresh).unwrap();
    // Chance for a guessed top-k set is 1/7 at a single successor, 1/21 at a branch.
    assert!(before < 0.3, "before training {before}");
    assert!(after > 0.8, "after 300 strings {after}");
}

/// Ten Elman runs under Ring's protocol with a 50,000-string budget. With back-propagation
/// through each string and softmax outputs, every run reaches the criterion, in hundreds of
/// strings, not the published copy-back Elman net's 20,000.
#[test]
#[cfg_attr(debug_assertions, ignore = "ten full runs: release only")]
fn elman_baseline_under_ring_protocol() {
    let config = ElmanConfig::reber(SYMBOLS.len());
    let protocol = StreamProtocol::ring1993(50_000);
    let runs: Vec<_> = (1..=10)
        .map(|seed| benchmark::reber_elman(&config, seed, &protocol, &mut |_| {}).unwrap())
        .collect();
    for r in &runs {
        assert!(r.solved, "seed {}", r.seed);
        assert_eq!(r.test_accuracy, 1.0, "seed {}", r.seed);
    }
    let mean = Summary::of(&runs).mean_presentations.unwrap();
    assert!(mean < 2_000.0, "mean strings {mean}");
}
