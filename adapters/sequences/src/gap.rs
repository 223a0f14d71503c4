//! Mozer's (1992) variable-gap tasks, as Ring (1993) ran them: two sequences alternate,
//!
//! ```text
//! X a b X c d ... k        Y a b Y c d ... k        (gap 2)
//! ```
//!
//! identical but for the trigger (`X` or `Y`), which comes back after `gap` symbols. Predicting
//! the second trigger means remembering the first across the gap. The alphabet is the two
//! triggers and enough common symbols (never repeated) for both the gap and a tail: 11 common
//! symbols, 13 in all, for gaps up to 10, and `gap + 1` common symbols beyond that (27 for
//! gap 24).
//!
//! The random variant draws the symbols inside the gap afresh for every presentation (from the
//! common symbols, repeats allowed), so only the trigger and the fixed tail can be predicted.

use super::labelled::{LabelledSequence, SymbolSet};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// Symbol index of the trigger `X`; `Y` is 1; common symbols start at 2.
pub const TRIGGER_X: usize = 0;
pub const TRIGGER_Y: usize = 1;
const FIRST_COMMON: usize = 2;

/// The largest gap whose alphabet fits a [`SymbolSet`].
pub const MAX_GAP: usize = SymbolSet::CAPACITY - 3;

/// A variable-gap task of a given gap.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GapTask {
    pub gap: usize,
}

impl GapTask {
    /// The task of `gap` symbols between the triggers, or `None` outside `1..=MAX_GAP`.
    pub fn new(gap: usize) -> Option<GapTask> {
        (1..=MAX_GAP).contains(&gap).then_some(GapTask { gap })
    }

    /// Common symbols: 11 up to gap 10 (the 13-symbol alphabet), else one after the gap.
    pub fn common_symbols(self) -> usize {
        (self.gap + 1).max(11)
    }

    /// Size of the alphabet: the two triggers and the common symbols.
    pub fn alphabet(self) -> usize {
        FIRST_COMMON + self.common_symbols()
    }

    /// The `X` sequence (`trigger = TRIGGER_X`) or the `Y` sequence, with its fixed gap.
    pub fn sequence(self, trigger: usize) -> LabelledSequence {
        let gap_symbols: Vec<usize> = (FIRST_COMMON..FIRST_COMMON + self.gap).collect();
        self.build(trigger, &gap_symbols, false)
    }

    /// Both sequences, `X` first: one epoch.
    pub fn epoch(self) -> Vec<LabelledSequence> {
        vec![self.sequence(TRIGGER_X), self.sequence(TRIGGER_Y)]
    }

    /// A sequence of the random variant: the gap filled with common symbols drawn afresh.
    pub fn random_sequence(self, trigger: usize, rng: &mut ChaCha8Rng) -> LabelledSequence {
        let common = FIRST_COMMON..FIRST_COMMON + self.common_symbols();
        let gap_symbols: Vec<usize> = (0..self.gap)
            .map(|_| rng.random_range(common.clone()))
            .collect();
        self.build(trigger, &gap_symbols, true)
    }

    /// `trigger gap... trigger tail...`; in the random variant the successors of the first
    /// trigger and of every gap symbol but the last are random, so not judged.
    fn build(self, trigger: usize, gap_symbols: &[usize], random: bool) -> LabelledSequence {
        let tail = FIRST_COMMON + self.gap..FIRST_COMMON + self.common_symbols();
        let mut symbols = vec![trigger];
        symbols.extend(gap_symbols);
        symbols.push(trigger);
        symbols.extend(tail);
        let n = symbols.len();
        let mut next: Vec<Option<usize>> = symbols[1..].iter().copied().map(Some).collect();
        next.push(None);
        let legal = (0..n)
            .map(|k| match next[k] {
                None => SymbolSet::EMPTY,
                Some(_) if random && k < self.gap => SymbolSet::EMPTY,
                Some(s) => SymbolSet::single(s),
            })
            .collect();
        LabelledSequence {
            symbols,
            next,
            legal,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_trigger_comes_back_after_the_gap() {
        for gap in [1, 2, 10, 24] {
            let task = GapTask::new(gap).unwrap();
            for (trigger, seq) in [TRIGGER_X, TRIGGER_Y].into_iter().zip(task.epoch()) {
                assert_eq!(seq.symbols[0], trigger);
                assert_eq!(seq.symbols[gap + 1], trigger);
                assert_eq!(seq.next[gap], Some(trigger));
                assert_eq!(seq.len(), task.alphabet());
                let mut others: Vec<usize> = seq.symbols.clone();
                others.retain(|&s| s != trigger);
                others.dedup();
                assert_eq!(others.len(), task.common_symbols(), "no repeats");
            }
        }
        assert_eq!(GapTask::new(10).unwrap().alphabet(), 13);
        assert_eq!(GapTask::new(24).unwrap().alphabet(), 27);
        assert!(GapTask::new(0).is_none());
    }

    #[test]
    fn the_random_variant_judges_only_what_can_be_known() {
        let task = GapTask::new(4).unwrap();
        let mut rng = tth_core::rng::stream(1, 0);
        let a = task.random_sequence(TRIGGER_Y, &mut rng);
        let b = task.random_sequence(TRIGGER_Y, &mut rng);
        assert_ne!(a.symbols, b.symbols);
        assert!(a.legal[..4].iter().all(|s| s.is_empty()));
        assert_eq!(a.legal[4], SymbolSet::single(TRIGGER_Y));
        assert_eq!(a.symbols[5], TRIGGER_Y);
    }
}
