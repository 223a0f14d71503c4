//! The published experiments, one seeded run at a time: which network, which protocol, which
//! random streams. A run's record is the row of the `tth sequences --json` report.

use super::elman::{ElmanConfig, ElmanNet};
use super::epochs::EpochProtocol;
use super::error::SequenceError;
use super::gap::{GapTask, TRIGGER_X, TRIGGER_Y};
use super::labelled::LabelledSequence;
use super::learner::SequenceLearner;
use super::reber;
use super::stream::StreamProtocol;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::time::Instant;

// The setups are their own module; their public paths here stay as they were.
pub use super::setup::{SOFTMAX_REBER_ETA, SURPRISE_REBER, SurpriseParameters, TthSetup};

/// The random streams of one run's seed ([`tth_core::rng::stream`]): each component draws
/// from its own.
pub mod streams {
    /// The training strings (Reber) or sequences (gap tasks).
    pub const TRAINING: u64 = 1;
    /// The fresh test strings.
    pub const TEST: u64 = 2;
    /// The order the training set is presented in, pass after pass.
    pub const ORDER: u64 = 3;
    /// The baseline network's initial weights.
    pub const WEIGHTS: u64 = 4;
}

fn rng(seed: u64, stream: u64) -> ChaCha8Rng {
    tth_core::rng::stream(seed, stream)
}

/// One run, as reported.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    pub seed: u64,
    pub solved: bool,
    /// Strings (Reber grammars) or epochs (gap tasks) to the criterion, or all presented.
    pub presentations: u64,
    /// High-level units (TTH) or hidden units (Elman).
    pub high_level_units: usize,
    pub max_height: usize,
    /// Unit creations the cap refused: the net wanted more units than it was allowed.
    pub refused_units: u64,
    /// Fraction of held-out strings predicted entirely correctly.
    pub test_accuracy: f64,
    pub seconds: f64,
}

/// The two random streams of a Reber run of `seed`: the training strings' and the fresh test
/// strings'. Every Reber run, and [`reber_strings`], draws from these two alone.
pub fn reber_rngs(seed: u64) -> (ChaCha8Rng, ChaCha8Rng) {
    (rng(seed, streams::TRAINING), rng(seed, streams::TEST))
}

/// The first `train` training strings and the first `test` fresh test strings that a Reber run
/// of `seed` presents, in order: the same data for a learner outside this crate (the PyTorch
/// peers read them through the Python package), so that nobody re-implements the grammar.
pub fn reber_strings(
    seed: u64,
    train: usize,
    test: usize,
) -> (Vec<LabelledSequence>, Vec<LabelledSequence>) {
    let (mut train_rng, mut test_rng) = reber_rngs(seed);
    (
        (0..train)
            .map(|_| reber::stream_string(&mut train_rng))
            .collect(),
        (0..test)
            .map(|_| reber::stream_string(&mut test_rng))
            .collect(),
    )
}

/// Ring's Reber protocol for any learner.
pub fn reber_run<L: SequenceLearner + ?Sized>(
    learner: &mut L,
    seed: u64,
    protocol: &StreamProtocol,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    let start = Instant::now();
    let (mut train_rng, mut test_rng) = reber_rngs(seed);
    let outcome = protocol.run(
        learner,
        &reber::stream_string,
        &mut train_rng,
        &mut test_rng,
        progress,
    )?;
    Ok(RunRecord {
        seed,
        solved: outcome.solved,
        presentations: outcome.strings,
        high_level_units: learner.units(),
        max_height: learner.height(),
        refused_units: learner.refused_units(),
        test_accuracy: outcome.test_accuracy(),
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// The epoch protocol for any learner, on given sets.
fn epoch_run<L: SequenceLearner + ?Sized>(
    learner: &mut L,
    seed: u64,
    protocol: &EpochProtocol,
    train: &[LabelledSequence],
    test: &[LabelledSequence],
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    let start = Instant::now();
    let outcome = protocol.run(
        learner,
        train,
        test,
        &mut rng(seed, streams::ORDER),
        progress,
    )?;
    Ok(RunRecord {
        seed,
        solved: outcome.solved,
        presentations: outcome.presentations,
        high_level_units: learner.units(),
        max_height: learner.height(),
        refused_units: learner.refused_units(),
        test_accuracy: outcome.test_accuracy,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Ring's Reber experiment with a TTH.
pub fn reber_tth(
    setup: &TthSetup,
    seed: u64,
    protocol: &StreamProtocol,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    reber_run(&mut setup.learner()?, seed, protocol, progress)
}

/// Ring's Reber experiment with an Elman network.
pub fn reber_elman(
    config: &ElmanConfig,
    seed: u64,
    protocol: &StreamProtocol,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    let mut net = ElmanNet::new(config, &mut rng(seed, streams::WEIGHTS))?;
    reber_run(&mut net, seed, protocol, progress)
}

/// A gap task with a TTH: the two sequences are both the training and the test set (the task
/// is deterministic, nothing is held out).
pub fn gap_tth(
    setup: &TthSetup,
    task: GapTask,
    seed: u64,
    protocol: &EpochProtocol,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    let epoch = task.epoch();
    epoch_run(
        &mut setup.learner()?,
        seed,
        protocol,
        &epoch,
        &epoch,
        progress,
    )
}

/// A gap task with an Elman network.
pub fn gap_elman(
    config: &ElmanConfig,
    task: GapTask,
    seed: u64,
    protocol: &EpochProtocol,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    let epoch = task.epoch();
    let mut net = ElmanNet::new(config, &mut rng(seed, streams::WEIGHTS))?;
    epoch_run(&mut net, seed, protocol, &epoch, &epoch, progress)
}

/// The random-interval gap task with a TTH: `samples` random sequences of each trigger to train
/// on, as many fresh ones to test.
pub fn random_gap_tth(
    setup: &TthSetup,
    task: GapTask,
    samples: usize,
    seed: u64,
    protocol: &EpochProtocol,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    let draw = |rng: &mut ChaCha8Rng| -> Vec<LabelledSequence> {
        (0..samples)
            .flat_map(|_| [TRIGGER_X, TRIGGER_Y])
            .map(|t| task.random_sequence(t, rng))
            .collect()
    };
    let train = draw(&mut rng(seed, streams::TRAINING));
    let test = draw(&mut rng(seed, streams::TEST));
    epoch_run(
        &mut setup.learner()?,
        seed,
        protocol,
        &train,
        &test,
        progress,
    )
}

/// The embedded Reber sets of a seed: 256 training and 256 test strings.
pub fn embedded_reber_sets(seed: u64) -> (Vec<LabelledSequence>, Vec<LabelledSequence>) {
    let draw = |mut rng: ChaCha8Rng| (0..256).map(|_| reber::embedded_string(&mut rng)).collect();
    (
        draw(rng(seed, streams::TRAINING)),
        draw(rng(seed, streams::TEST)),
    )
}

/// Hochreiter and Schmidhuber's embedded Reber experiment with a TTH.
pub fn embedded_reber_tth(
    setup: &TthSetup,
    seed: u64,
    protocol: &EpochProtocol,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    let (train, test) = embedded_reber_sets(seed);
    epoch_run(
        &mut setup.learner()?,
        seed,
        protocol,
        &train,
        &test,
        progress,
    )
}

/// Hochreiter and Schmidhuber's embedded Reber experiment with an Elman network.
pub fn embedded_reber_elman(
    config: &ElmanConfig,
    seed: u64,
    protocol: &EpochProtocol,
    progress: &mut dyn FnMut(u64),
) -> Result<RunRecord, SequenceError> {
    let (train, test) = embedded_reber_sets(seed);
    let mut net = ElmanNet::new(config, &mut rng(seed, streams::WEIGHTS))?;
    epoch_run(&mut net, seed, protocol, &train, &test, progress)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A learner that predicts nothing and remembers every symbol it was shown.
    struct Recorder {
        seen: Vec<usize>,
        outputs: Vec<f64>,
    }

    impl SequenceLearner for Recorder {
        fn reset(&mut self) {}
        fn observe(&mut self, symbol: usize) -> Result<&[f64], SequenceError> {
            self.seen.push(symbol);
            Ok(&self.outputs)
        }
        fn learn(&mut self, _next: usize) -> Result<(), SequenceError> {
            Ok(())
        }
        fn units(&self) -> usize {
            0
        }
        fn height(&self) -> usize {
            1
        }
    }

    #[test]
    fn the_exported_strings_are_the_ones_a_run_presents() {
        let protocol = StreamProtocol {
            test_strings: 20,
            ..StreamProtocol::ring1993(60)
        };
        for seed in [1, 7] {
            let mut recorder = Recorder {
                seen: Vec::new(),
                outputs: vec![0.0; reber::SYMBOLS.len()],
            };
            // All outputs tie, so no string is right and all 60 are presented, then the test.
            let record = reber_run(&mut recorder, seed, &protocol, &mut |_| {}).unwrap();
            assert_eq!((record.solved, record.presentations), (false, 60));
            let (train, test) = reber_strings(seed, 60, 20);
            let exported: Vec<usize> = train
                .iter()
                .chain(&test)
                .flat_map(|s| s.symbols.iter().copied())
                .collect();
            assert_eq!(recorder.seen, exported, "seed {seed}");
        }
        assert_ne!(reber_strings(1, 5, 0).0, reber_strings(2, 5, 0).0);
    }
}
