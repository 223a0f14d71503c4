//! Ring's (1993) protocol for the Reber grammar: one continuous stream of strings, never reset,
//! learned online; every prediction is judged as it is made (before learning from the symbol
//! that came), and training stops once `streak` strings in a row were predicted entirely
//! correctly. Then `test_strings` fresh strings continue the stream with learning off.

use super::error::SequenceError;
use super::labelled::{Criterion, LabelledSequence};
use super::learner::SequenceLearner;
use rand_chacha::ChaCha8Rng;

/// The stream protocol's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StreamProtocol {
    /// Strings in a row that must be entirely correct (Ring: 100).
    pub streak: u64,
    /// Training strings at most before the run counts as failed.
    pub max_strings: u64,
    /// Fresh strings predicted after training, with learning off (Ring: 128).
    pub test_strings: usize,
    /// How a prediction is judged, in training and in the test.
    pub criterion: Criterion,
}

impl StreamProtocol {
    /// Ring's criterion: 100 in a row, then 128 fresh strings; `max_strings` to give up after.
    pub fn ring1993(max_strings: u64) -> StreamProtocol {
        StreamProtocol {
            streak: 100,
            max_strings,
            test_strings: 128,
            criterion: Criterion::TopK,
        }
    }
}

/// What one run of the stream protocol gave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StreamOutcome {
    /// The criterion was reached within the budget.
    pub solved: bool,
    /// Strings presented until the criterion (the streak included), or all presented if not
    /// solved.
    pub strings: u64,
    /// Fresh test strings predicted entirely correctly, of `test_strings`.
    pub test_correct: usize,
    pub test_total: usize,
}

impl StreamOutcome {
    pub fn test_accuracy(&self) -> f64 {
        self.test_correct as f64 / self.test_total.max(1) as f64
    }
}

/// Presents `seq` (without reset) and returns whether every judged prediction was right by
/// Ring's top-k criterion. Learns from each step when `learn` is set.
pub fn present<L: SequenceLearner + ?Sized>(
    learner: &mut L,
    seq: &LabelledSequence,
    learn: bool,
) -> Result<bool, SequenceError> {
    present_judged(learner, seq, learn, Criterion::TopK)
}

/// As [`present`], judging by `criterion`.
pub fn present_judged<L: SequenceLearner + ?Sized>(
    learner: &mut L,
    seq: &LabelledSequence,
    learn: bool,
    criterion: Criterion,
) -> Result<bool, SequenceError> {
    let mut all_right = true;
    for k in 0..seq.len() {
        let outputs = learner.observe(seq.symbols[k])?;
        if outputs.iter().any(|o| !o.is_finite()) {
            return Err(SequenceError::Diverged {
                model: "learner",
                presentations: 0,
            });
        }
        all_right &= criterion.judge(outputs, seq.legal[k]);
        if learn && let Some(next) = seq.next[k] {
            learner.learn_labelled(next, seq.legal[k])?;
        }
    }
    if learn {
        learner.end_sequence()?;
    }
    Ok(all_right)
}

/// The fraction of judged predictions the frozen learner gets right over `seqs`, presented
/// as one stream (no reset): a finer measure than whole strings, for learners still far from
/// the criterion.
pub fn step_accuracy<L: SequenceLearner + ?Sized>(
    learner: &mut L,
    seqs: &[LabelledSequence],
) -> Result<f64, SequenceError> {
    let (mut right, mut judged) = (0usize, 0usize);
    for seq in seqs {
        for k in 0..seq.len() {
            let outputs = learner.observe(seq.symbols[k])?;
            if !seq.legal[k].is_empty() {
                judged += 1;
                right += usize::from(Criterion::TopK.judge(outputs, seq.legal[k]));
            }
        }
    }
    Ok(right as f64 / judged.max(1) as f64)
}

impl StreamProtocol {
    /// Runs the protocol on strings drawn by `source` from `train_rng` (training) and
    /// `test_rng` (the fresh test strings); `progress` hears the strings presented so far.
    pub fn run<L: SequenceLearner + ?Sized>(
        &self,
        learner: &mut L,
        source: &dyn Fn(&mut ChaCha8Rng) -> LabelledSequence,
        train_rng: &mut ChaCha8Rng,
        test_rng: &mut ChaCha8Rng,
        progress: &mut dyn FnMut(u64),
    ) -> Result<StreamOutcome, SequenceError> {
        let mut strings = 0;
        let mut in_a_row = 0;
        while in_a_row < self.streak && strings < self.max_strings {
            let seq = source(train_rng);
            let right = present_judged(learner, &seq, true, self.criterion)
                .map_err(|e| count(e, strings))?;
            strings += 1;
            in_a_row = if right { in_a_row + 1 } else { 0 };
            progress(strings);
        }
        let solved = in_a_row >= self.streak;
        let mut test_correct = 0;
        for _ in 0..self.test_strings {
            let seq = source(test_rng);
            test_correct += usize::from(present_judged(learner, &seq, false, self.criterion)?);
        }
        Ok(StreamOutcome {
            solved,
            strings,
            test_correct,
            test_total: self.test_strings,
        })
    }
}

/// Fills in how far a run got when it diverged.
pub(crate) fn count(e: SequenceError, presentations: u64) -> SequenceError {
    match e {
        SequenceError::Diverged { model, .. } => SequenceError::Diverged {
            model,
            presentations,
        },
        other => other,
    }
}
