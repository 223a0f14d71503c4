//! The Reber grammar (Reber 1967, as used by Cleeremans et al. 1989, Fahlman 1991 and Ring 1993)
//! and its embedded form (Hochreiter and Schmidhuber 1997).
//!
//! Seven symbols `B T S X V P E`. From the start, after `B`:
//!
//! ```text
//! state 0: T -> 1 | P -> 2        state 3: X -> 2 | S -> 5
//! state 1: S -> 1 | X -> 3        state 4: P -> 3 | V -> 5
//! state 2: T -> 2 | V -> 4        state 5: E (end)
//! ```
//!
//! each branch taken with probability 1/2. Which symbols may follow depends on the state, not
//! on the last symbol alone (`T` leads to states 1 and 2, `S` to 1 and 5...): a predictor needs
//! context.

use super::labelled::{LabelledSequence, SymbolSet};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// The alphabet, in the order of the network's input and output units.
pub const SYMBOLS: [char; 7] = ['B', 'T', 'S', 'X', 'V', 'P', 'E'];
pub const B: usize = 0;
pub const T: usize = 1;
pub const S: usize = 2;
pub const X: usize = 3;
pub const V: usize = 4;
pub const P: usize = 5;
pub const E: usize = 6;

/// The two branches `(symbol, next state)` out of each inner state 0..=4; state 5 emits `E`.
const BRANCHES: [[(usize, usize); 2]; 5] = [
    [(T, 1), (P, 2)],
    [(S, 1), (X, 3)],
    [(T, 2), (V, 4)],
    [(X, 2), (S, 5)],
    [(P, 3), (V, 5)],
];

/// The symbols that may come after a symbol emitted into `state` (5 = the end, `E` next).
fn successors(state: usize) -> SymbolSet {
    match state {
        5 => SymbolSet::single(E),
        s => BRANCHES[s].iter().map(|&(sym, _)| sym).collect(),
    }
}

/// The symbols of one Reber string, `B ... E`, with, for each symbol, the set that may follow
/// inside the string (the set after `E` is empty: what follows depends on the protocol).
pub fn reber_string(rng: &mut ChaCha8Rng) -> (Vec<usize>, Vec<SymbolSet>) {
    let mut symbols = vec![B];
    let mut legal = vec![successors(0)];
    let mut state = 0;
    while state != 5 {
        let (sym, next) = BRANCHES[state][usize::from(rng.random_bool(0.5))];
        symbols.push(sym);
        legal.push(successors(next));
        state = next;
    }
    symbols.push(E);
    legal.push(SymbolSet::EMPTY);
    (symbols, legal)
}

/// Whether `symbols` is a string of the grammar (`B ... E`).
pub fn is_reber_string(symbols: &[usize]) -> bool {
    let [B, inner @ .., E] = symbols else {
        return false;
    };
    let mut state = 0;
    for &sym in inner {
        match state {
            5 => return false,
            s => match BRANCHES[s].iter().find(|&&(b, _)| b == sym) {
                Some(&(_, next)) => state = next,
                None => return false,
            },
        }
    }
    state == 5
}

/// A Reber string as one piece of Ring's continuous stream: after `E` comes the next string's
/// `B`, so the last step learns towards `B` and is judged by it.
pub fn stream_string(rng: &mut ChaCha8Rng) -> LabelledSequence {
    let (symbols, mut legal) = reber_string(rng);
    let mut next: Vec<Option<usize>> = symbols[1..].iter().copied().map(Some).collect();
    next.push(Some(B));
    *legal.last_mut().expect("a string is never empty") = SymbolSet::single(B);
    LabelledSequence {
        symbols,
        next,
        legal,
    }
}

/// An embedded Reber string, `B T <Reber string> T E` or `B P <Reber string> P E` (each with
/// probability 1/2), as one sequence with reset activations: the last `E` has no successor.
/// The symbol after the inner string's `E` is the second symbol again, so it must be remembered
/// across the whole inner string.
pub fn embedded_string(rng: &mut ChaCha8Rng) -> LabelledSequence {
    let second = if rng.random_bool(0.5) { T } else { P };
    let (inner, inner_legal) = reber_string(rng);
    let mut symbols = vec![B, second];
    let mut legal = vec![SymbolSet::single(T).with(P), SymbolSet::single(B)];
    symbols.extend(&inner);
    legal.extend(&inner_legal);
    *legal.last_mut().expect("inner string not empty") = SymbolSet::single(second);
    symbols.extend([second, E]);
    legal.extend([SymbolSet::single(E), SymbolSet::EMPTY]);
    let mut next: Vec<Option<usize>> = symbols[1..].iter().copied().map(Some).collect();
    next.push(None);
    LabelledSequence {
        symbols,
        next,
        legal,
    }
}

/// A string as text, `BTXSE`.
pub fn to_text(symbols: &[usize]) -> String {
    symbols.iter().map(|&s| SYMBOLS[s]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_strings_belong_to_the_grammar() {
        let mut rng = tth_core::rng::stream(3, 0);
        let mut lengths = 0;
        for _ in 0..500 {
            let s = stream_string(&mut rng);
            assert!(is_reber_string(&s.symbols), "{}", to_text(&s.symbols));
            assert_eq!(s.next.len(), s.len());
            for k in 0..s.len() {
                let next = s.next[k].unwrap();
                assert!(s.legal[k].contains(next), "{} at {k}", to_text(&s.symbols));
            }
            lengths += s.len();
        }
        // The mean length of a Reber string, B and E included, is 8.
        let mean = lengths as f64 / 500.0;
        assert!((7.5..8.5).contains(&mean), "mean length {mean}");
        assert!(is_reber_string(&[B, T, X, S, E]));
        assert!(is_reber_string(&[B, P, V, V, E]));
        assert!(!is_reber_string(&[B, T, V, E]));
        assert!(!is_reber_string(&[B, T, X, S]));
    }

    #[test]
    fn embedded_strings_remember_their_second_symbol() {
        let mut rng = tth_core::rng::stream(4, 0);
        for _ in 0..200 {
            let s = embedded_string(&mut rng);
            let n = s.len();
            assert_eq!((s.symbols[0], s.symbols[n - 1]), (B, E));
            assert_eq!(s.symbols[1], s.symbols[n - 2]);
            assert!(is_reber_string(&s.symbols[2..n - 2]));
            assert_eq!(s.legal[n - 3], SymbolSet::single(s.symbols[1]));
            assert_eq!(s.next[n - 1], None);
            for k in 0..n - 1 {
                assert!(s.legal[k].contains(s.next[k].unwrap()));
            }
        }
    }
}
