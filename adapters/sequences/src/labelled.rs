//! The common currency of every sequence task: symbols, the set of symbols that may legally come
//! next, and a sequence labelled with both the symbol that did come next (to learn from) and the
//! set that could have (to judge by).

use serde::{Deserialize, Serialize};

/// A set of symbols of an alphabet of at most 64, as a bit mask.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct SymbolSet(pub u64);

impl SymbolSet {
    /// The largest alphabet a set can hold.
    pub const CAPACITY: usize = 64;

    /// The empty set: at a step marked with it nothing is judged.
    pub const EMPTY: SymbolSet = SymbolSet(0);

    /// The set holding exactly `symbol`.
    pub fn single(symbol: usize) -> SymbolSet {
        SymbolSet::EMPTY.with(symbol)
    }

    /// This set with `symbol` added.
    pub fn with(self, symbol: usize) -> SymbolSet {
        assert!(symbol < Self::CAPACITY, "symbol {symbol} beyond 64");
        SymbolSet(self.0 | (1 << symbol))
    }

    pub fn contains(self, symbol: usize) -> bool {
        symbol < Self::CAPACITY && self.0 & (1 << symbol) != 0
    }

    pub fn len(self) -> usize {
        self.0.count_ones() as usize
    }

    pub fn is_empty(self) -> bool {
        self.0 == 0
    }
}

impl FromIterator<usize> for SymbolSet {
    fn from_iter<I: IntoIterator<Item = usize>>(iter: I) -> Self {
        iter.into_iter().fold(SymbolSet::EMPTY, SymbolSet::with)
    }
}

/// One sequence of a task. At step `k` the learner sees `symbols[k]`; it learns towards
/// `next[k]` (the symbol that actually follows, `None` when nothing does) and is judged by
/// `legal[k]` (the symbols that may follow; empty where nothing is judged, such as a step whose
/// successor is random by construction).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct LabelledSequence {
    pub symbols: Vec<usize>,
    pub next: Vec<Option<usize>>,
    pub legal: Vec<SymbolSet>,
}

impl LabelledSequence {
    pub fn len(&self) -> usize {
        self.symbols.len()
    }

    pub fn is_empty(&self) -> bool {
        self.symbols.is_empty()
    }
}

/// Ring's criterion for a prediction: the most active outputs are exactly the legal successors.
/// With `k` legal successors the `k` largest outputs must be those `k` (a tie at the boundary
/// counts as wrong: the prediction does not single them out). An empty set judges nothing.
pub fn predicts_exactly(outputs: &[f64], legal: SymbolSet) -> bool {
    let k = legal.len();
    if k == 0 {
        return true;
    }
    if k >= outputs.len() {
        return true;
    }
    let weakest_legal = (0..outputs.len())
        .filter(|&s| legal.contains(s))
        .map(|s| outputs[s])
        .fold(f64::INFINITY, f64::min);
    let strongest_other = (0..outputs.len())
        .filter(|&s| !legal.contains(s))
        .map(|s| outputs[s])
        .fold(f64::NEG_INFINITY, f64::max);
    weakest_legal > strongest_other
}

/// How a prediction is judged against the legal successors: the readings of Ring's "the most
/// active outputs are the legal successors".
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    /// The `k` most active outputs are exactly the `k` legal successors; a tie at the
    /// boundary is wrong ([`predicts_exactly`]).
    TopK,
    /// The most active output is a legal successor (a tie at the top is right only when every
    /// output at the top is legal).
    MostActiveLegal,
    /// Every legal successor's output is above the threshold and every other output below it.
    Threshold(f64),
}

impl Criterion {
    /// Whether `outputs` predict `legal` (an empty set judges nothing: always right).
    pub fn judge(self, outputs: &[f64], legal: SymbolSet) -> bool {
        if legal.is_empty() {
            return true;
        }
        match self {
            Criterion::TopK => predicts_exactly(outputs, legal),
            Criterion::MostActiveLegal => {
                let top = outputs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                (0..outputs.len()).all(|s| outputs[s] < top || legal.contains(s))
            }
            Criterion::Threshold(level) => {
                (0..outputs.len()).all(|s| (outputs[s] > level) == legal.contains(s))
            }
        }
    }
}

/// A one-hot vector of `width` with a 1 at `symbol`, written into `out`.
pub fn one_hot_into(symbol: usize, out: &mut [f64]) {
    out.fill(0.0);
    out[symbol] = 1.0;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn top_k_must_be_exactly_the_legal_set() {
        let legal: SymbolSet = [1, 3].into_iter().collect();
        assert!(predicts_exactly(&[0.1, 0.5, 0.2, 0.4], legal));
        assert!(!predicts_exactly(&[0.1, 0.5, 0.45, 0.4], legal));
        assert!(
            !predicts_exactly(&[0.4, 0.5, 0.2, 0.4], legal),
            "a tie is wrong"
        );
        assert!(predicts_exactly(&[0.0, 1.0, 0.0], SymbolSet::single(1)));
        assert!(!predicts_exactly(&[0.0, 1.0, 0.0], SymbolSet::single(2)));
        assert!(predicts_exactly(&[0.3, 0.1], SymbolSet::EMPTY));
    }

    #[test]
    fn the_three_criteria() {
        let legal: SymbolSet = [1, 3].into_iter().collect();
        let both = [0.1, 0.5, 0.2, 0.4];
        let one = [0.1, 0.5, 0.45, 0.4];
        assert!(Criterion::TopK.judge(&both, legal));
        assert!(!Criterion::TopK.judge(&one, legal));
        assert!(Criterion::MostActiveLegal.judge(&one, legal));
        assert!(
            !Criterion::MostActiveLegal.judge(&[0.5, 0.5, 0.0, 0.0], legal),
            "tie at top"
        );
        assert!(
            Criterion::MostActiveLegal.judge(&[0.0, 0.5, 0.0, 0.5], legal),
            "legal tie"
        );
        assert!(!Criterion::MostActiveLegal.judge(&[0.6, 0.5, 0.0, 0.4], legal));
        assert!(Criterion::Threshold(0.3).judge(&both, legal));
        assert!(
            !Criterion::Threshold(0.3).judge(&one, legal),
            "0.45 is not legal"
        );
        assert!(
            !Criterion::Threshold(0.45).judge(&both, legal),
            "0.4 is legal"
        );
        for c in [
            Criterion::TopK,
            Criterion::MostActiveLegal,
            Criterion::Threshold(0.3),
        ] {
            assert!(c.judge(&[0.0; 4], SymbolSet::EMPTY));
        }
    }

    #[test]
    fn sets_hold_what_was_put_in() {
        let s = SymbolSet::single(5).with(63);
        assert!(s.contains(5) && s.contains(63) && !s.contains(4) && !s.contains(64));
        assert_eq!(s.len(), 2);
    }
}
