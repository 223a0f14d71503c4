//! The one interface the protocols need from a model: see a symbol, predict the next, learn
//! from the symbol that came. The TTH and the Elman baseline both implement it, so both are
//! judged by the same code.

use super::error::SequenceError;
use super::labelled::{SymbolSet, one_hot_into};
use serde::{Deserialize, Serialize};
use tth_core::{GrowthRule, Tth, UpdateMode};

/// A next-symbol predictor over one-hot symbols.
pub trait SequenceLearner {
    /// Forgets the past (the start of a sequence in the reset protocols).
    fn reset(&mut self);
    /// Takes the symbol at `t`; returns one score per symbol for `t + 1`.
    fn observe(&mut self, symbol: usize) -> Result<&[f64], SequenceError>;
    /// Learns that `next` followed the last observed symbol.
    fn learn(&mut self, next: usize) -> Result<(), SequenceError>;
    /// Learns that `next` followed, where any symbol of `legal` could have: learners that can
    /// take the set as their target override this; the default learns `next`.
    fn learn_labelled(&mut self, next: usize, legal: SymbolSet) -> Result<(), SequenceError> {
        let _ = legal;
        self.learn(next)
    }
    /// A sequence (a string, in a continuous stream) is over: learners with per-sequence
    /// updates apply them here.
    fn end_sequence(&mut self) -> Result<(), SequenceError> {
        Ok(())
    }
    /// Units the model has: high-level units for a TTH, hidden units for a recurrent net.
    fn units(&self) -> usize;
    /// The TTH's greatest unit height; 1 for a one-layer recurrent net.
    fn height(&self) -> usize;
    /// Units the model wanted but a cap refused (0 for fixed-size models).
    fn refused_units(&self) -> u64 {
        0
    }
}

/// What a TTH predicting the next symbol learns towards.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Targets {
    /// One-hot on the symbol that came. At a 50/50 branch of a grammar this pulls the same
    /// weights both ways at random.
    Observed,
    /// 1 on every legal successor (multi-hot): a branch pulls no weight both ways.
    LegalSet,
    /// `1/k` on each of the `k` legal successors: the successors' probabilities.
    LegalShare,
}

impl Targets {
    /// Writes the target for `next` out of `legal` into `out` (the symbol that came when the
    /// step has no legal set).
    pub fn write(self, next: usize, legal: SymbolSet, out: &mut [f64]) {
        if self == Targets::Observed || legal.is_empty() {
            one_hot_into(next, out);
            return;
        }
        let value = match self {
            Targets::LegalShare => 1.0 / legal.len() as f64,
            _ => 1.0,
        };
        for (s, t) in out.iter_mut().enumerate() {
            *t = if legal.contains(s) { value } else { 0.0 };
        }
    }
}

/// When a TTH predicting the next symbol may add units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GrowthGate {
    /// Whenever the configured growth test passes (Ring's).
    Always,
    /// Only at steps where the symbol that came was not among the learner's `rank` most
    /// probable predictions (its own surprise: no legal set is consulted). A 50/50 branch the
    /// outputs already predict leaves an error of about 0.5 on both successors for ever, which
    /// passes the ratio test on every weight it reaches; but the symbol that came is then
    /// always among the top two, so those steps grow nothing, while a context the net has not
    /// yet learned keeps putting the symbol that came outside them.
    Surprised {
        /// How many of the most probable symbols count as predicted.
        rank: usize,
    },
}

/// A TTH predicting the next symbol: one input and one output per symbol, learning towards the
/// next symbol (or the set of legal successors, see [`Targets`]), either online (Ring's Reber
/// protocol) or per sequence.
#[derive(Debug, Clone)]
pub struct TthLearner {
    pub net: Tth,
    update: UpdateMode,
    targets: Targets,
    target: Vec<f64>,
    errors: Vec<f64>,
    input: Vec<f64>,
    learned: usize,
    gate: GrowthGate,
}

impl TthLearner {
    /// Wraps `net` (its inputs and outputs must both be the alphabet's size), learning towards
    /// the symbol that came.
    pub fn new(net: Tth, update: UpdateMode) -> TthLearner {
        TthLearner::with_targets(net, update, Targets::Observed)
    }

    /// Wraps `net`, learning towards `targets`.
    pub fn with_targets(net: Tth, update: UpdateMode, targets: Targets) -> TthLearner {
        let n = net.outputs();
        let mut net = net;
        if update != UpdateMode::Online {
            net.defer_updates();
        }
        TthLearner {
            target: vec![0.0; n],
            errors: vec![0.0; n],
            gate: GrowthGate::Always,
            input: vec![0.0; net.inputs()],
            net,
            update,
            targets,
            learned: 0,
        }
    }
}

impl TthLearner {
    /// The same learner, growing only as `gate` allows.
    pub fn with_gate(mut self, gate: GrowthGate) -> TthLearner {
        self.gate = gate;
        self
    }

    /// Whether the last prediction had `next` outside its `rank` most active outputs (ties
    /// with `next` count against it, as in the criterion).
    fn surprised(&self, next: usize, rank: usize) -> bool {
        let out = self.net.output_values();
        let o = out[next];
        out.iter().filter(|&&v| v >= o).count() > rank
    }
}

impl SequenceLearner for TthLearner {
    fn reset(&mut self) {
        self.net.reset();
    }

    fn observe(&mut self, symbol: usize) -> Result<&[f64], SequenceError> {
        one_hot_into(symbol, &mut self.input);
        Ok(self.net.step(&self.input)?)
    }

    fn learn(&mut self, next: usize) -> Result<(), SequenceError> {
        self.learn_labelled(next, SymbolSet::EMPTY)
    }

    fn learn_labelled(&mut self, next: usize, legal: SymbolSet) -> Result<(), SequenceError> {
        self.targets.write(next, legal, &mut self.target);
        match self.gate {
            GrowthGate::Always => {
                self.net.learn_targets(&self.target)?;
            }
            GrowthGate::Surprised { rank } => {
                let grow = self.surprised(next, rank);
                for ((e, &t), &o) in self
                    .errors
                    .iter_mut()
                    .zip(&self.target)
                    .zip(self.net.output_values())
                {
                    *e = t - o;
                }
                let rule = if grow {
                    self.net.config().growth.rule
                } else {
                    GrowthRule::Never
                };
                self.net.learn_errors_with(&self.errors, 0, &rule)?;
            }
        }
        self.learned += 1;
        Ok(())
    }

    fn end_sequence(&mut self) -> Result<(), SequenceError> {
        let scale = match self.update {
            UpdateMode::Online => return Ok(()),
            UpdateMode::PerSequence => 1.0,
            UpdateMode::PerSequenceMean => 1.0 / self.learned.max(1) as f64,
        };
        self.learned = 0;
        Ok(self.net.apply_deferred(scale)?)
    }

    fn units(&self) -> usize {
        self.net.high_level_units()
    }

    fn height(&self) -> usize {
        self.net.max_height()
    }

    fn refused_units(&self) -> u64 {
        self.net.refused_growth()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::benchmark::TthSetup;
    use crate::reber::{self, SYMBOLS};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// Presents `strings` Reber strings of seed 5 to `learner`, online; returns every output
    /// it gave, in order.
    fn feed(learner: &mut TthLearner, strings: usize) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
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
}
