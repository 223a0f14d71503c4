//! The epoch protocol of the gap tasks (Mozer 1992, Ring 1993) and of the embedded Reber
//! grammar (Hochreiter and Schmidhuber 1997): a fixed training set presented again and again,
//! activations reset before each sequence; after each epoch the frozen network predicts the
//! training and the test set, and training stops when every judged prediction of both is right.

use super::error::SequenceError;
use super::labelled::LabelledSequence;
use super::learner::SequenceLearner;
use super::stream::{count, present};
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

/// What a presentation is counted as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Counting {
    /// Epochs: one pass over the training set (the gap tasks: both sequences).
    Epochs,
    /// Sequences presented (the embedded Reber grammar's strings).
    Sequences,
}

/// The epoch protocol's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EpochProtocol {
    /// Epochs at most before the run counts as failed.
    pub max_epochs: u64,
    pub counting: Counting,
    /// Present the training set in a fresh random order each epoch.
    pub shuffle: bool,
}

impl EpochProtocol {
    /// The gap tasks: the two sequences in a fixed order, epochs counted.
    pub fn gap(max_epochs: u64) -> EpochProtocol {
        EpochProtocol {
            max_epochs,
            counting: Counting::Epochs,
            shuffle: false,
        }
    }

    /// The embedded Reber grammar: 256 strings shuffled each pass, strings counted.
    pub fn embedded_reber(max_epochs: u64) -> EpochProtocol {
        EpochProtocol {
            max_epochs,
            counting: Counting::Sequences,
            shuffle: true,
        }
    }
}

/// What one run of the epoch protocol gave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EpochOutcome {
    pub solved: bool,
    /// Epochs or sequences (see [`Counting`]) until solved, or all presented if not.
    pub presentations: u64,
    pub epochs: u64,
    /// Fractions of sequences predicted entirely correctly after the last epoch.
    pub train_accuracy: f64,
    pub test_accuracy: f64,
}

/// The fraction of `set` the frozen learner predicts entirely correctly, each from reset.
pub fn accuracy<L: SequenceLearner + ?Sized>(
    learner: &mut L,
    set: &[LabelledSequence],
) -> Result<f64, SequenceError> {
    let mut right = 0;
    for seq in set {
        learner.reset();
        right += usize::from(present(learner, seq, false)?);
    }
    Ok(right as f64 / set.len().max(1) as f64)
}

impl EpochProtocol {
    /// Trains on `train` until it and `test` are predicted entirely; `rng` orders the epochs;
    /// `progress` hears the epochs done.
    pub fn run<L: SequenceLearner + ?Sized>(
        &self,
        learner: &mut L,
        train: &[LabelledSequence],
        test: &[LabelledSequence],
        rng: &mut ChaCha8Rng,
        progress: &mut dyn FnMut(u64),
    ) -> Result<EpochOutcome, SequenceError> {
        let mut order: Vec<usize> = (0..train.len()).collect();
        let mut outcome = EpochOutcome {
            solved: false,
            presentations: 0,
            epochs: 0,
            train_accuracy: 0.0,
            test_accuracy: 0.0,
        };
        while outcome.epochs < self.max_epochs {
            if self.shuffle {
                order.shuffle(rng);
            }
            for &i in &order {
                learner.reset();
                present(learner, &train[i], true).map_err(|e| count(e, outcome.presentations))?;
                if self.counting == Counting::Sequences {
                    outcome.presentations += 1;
                }
            }
            outcome.epochs += 1;
            if self.counting == Counting::Epochs {
                outcome.presentations += 1;
            }
            outcome.train_accuracy = accuracy(learner, train)?;
            outcome.test_accuracy = accuracy(learner, test)?;
            progress(outcome.epochs);
            if outcome.train_accuracy == 1.0 && outcome.test_accuracy == 1.0 {
                outcome.solved = true;
                break;
            }
        }
        Ok(outcome)
    }
}
