//! The recurrent baseline: an Elman network (Elman 1990), one tanh hidden layer fed back to
//! itself, softmax outputs read as the probabilities of the next symbol, trained on the cross
//! entropy by back-propagation through time.
//!
//! The gradient runs back over the steps since the last [`end_sequence`]: a whole string in a
//! reset protocol, the current string in Ring's continuous stream (there the hidden state flows
//! on from string to string, the gradient stops at the string's start). One update per string,
//! plain gradient descent. This is a stronger learner than the copy-back Elman net of the
//! published Reber figures (Cleeremans et al. 1989), which propagated errors one step only.
//!
//! The network itself is the project's one Elman implementation, [`tth_nets::elman`];
//! this file is its [`SequenceLearner`] face.
//!
//! [`end_sequence`]: SequenceLearner::end_sequence

use super::error::SequenceError;
use super::learner::SequenceLearner;
use rand_chacha::ChaCha8Rng;
use tth_nets::elman::{Elman, ElmanState, Input, Shape, Trace};

/// The Elman network's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElmanConfig {
    /// Input and output units: one per symbol.
    pub symbols: usize,
    /// Hidden (and context) units: 15 in the published Reber and embedded Reber figures.
    pub hidden: usize,
    pub learning_rate: f64,
    /// Initial weights uniform in `[-range, range]`.
    pub init_range: f64,
    /// Back-propagate through the recurrent weights to earlier steps of the string. Off, each
    /// step's error stops at the context units, which hold a constant copy of the previous
    /// hidden state: Elman's (1990) original copy-back training.
    pub through_time: bool,
}

impl ElmanConfig {
    /// 15 hidden units as in the published baselines. The learning rate is the largest of
    /// 0.1, 0.05, 0.02 that stays stable on the Reber stream: at 0.1 and 0.05 the net learns
    /// the grammar within 1,000 strings, then the summed string gradients blow it apart.
    pub fn reber(symbols: usize) -> ElmanConfig {
        ElmanConfig {
            symbols,
            hidden: 15,
            learning_rate: 0.02,
            init_range: 0.3,
            through_time: true,
        }
    }

    /// Elman's original training: errors stop at the context units (no gradient through time),
    /// as in the copy-back networks of the published Reber figures.
    pub fn copy_back(symbols: usize) -> ElmanConfig {
        ElmanConfig {
            through_time: false,
            ..ElmanConfig::reber(symbols)
        }
    }

    fn validate(&self) -> Result<(), SequenceError> {
        let bad = |name, reason: &str| {
            Err(SequenceError::InvalidParameter {
                name,
                reason: reason.into(),
            })
        };
        if self.symbols == 0 || self.hidden == 0 {
            return bad("elman.symbols/hidden", "must be at least 1");
        }
        if !(self.learning_rate.is_finite() && self.learning_rate > 0.0) {
            return bad("elman.learning_rate", "must be a positive number");
        }
        if !(self.init_range.is_finite() && self.init_range >= 0.0) {
            return bad("elman.init_range", "must be a non-negative number");
        }
        Ok(())
    }
}

/// An Elman network with its recent trajectory.
#[derive(Debug, Clone)]
pub struct ElmanNet {
    config: ElmanConfig,
    net: Elman,
    state: ElmanState,
    last_symbol: usize,
    /// The last observed step was learned (so the next one continues the recorded chain).
    last_recorded: bool,
    /// The current step continues the recorded chain, once learned.
    step_continues: bool,
    trace: Trace,
    grad: Vec<f64>,
    updates: u64,
}

impl ElmanNet {
    /// A network with weights drawn from `rng`.
    pub fn new(config: &ElmanConfig, rng: &mut ChaCha8Rng) -> Result<ElmanNet, SequenceError> {
        config.validate()?;
        let shape = Shape {
            inputs: config.symbols,
            hidden: config.hidden,
            outputs: config.symbols,
        };
        let net = Elman::new(shape, config.init_range, rng);
        Ok(ElmanNet {
            config: *config,
            state: net.start(),
            grad: vec![0.0; shape.parameters()],
            net,
            last_symbol: 0,
            last_recorded: false,
            step_continues: false,
            trace: Trace::default(),
            updates: 0,
        })
    }

    /// Weight updates applied so far (one per learned sequence).
    pub fn updates(&self) -> u64 {
        self.updates
    }
}

impl SequenceLearner for ElmanNet {
    fn reset(&mut self) {
        self.state.h.fill(0.0);
        self.last_recorded = false;
    }

    fn observe(&mut self, symbol: usize) -> Result<&[f64], SequenceError> {
        if symbol >= self.config.symbols {
            return Err(SequenceError::InvalidParameter {
                name: "symbol",
                reason: format!("{symbol} is beyond the {} symbols", self.config.symbols),
            });
        }
        self.net.step(&mut self.state, Input::Symbol(symbol));
        self.last_symbol = symbol;
        // Until this step is learned, the chain of recorded steps is broken here.
        self.step_continues = self.last_recorded;
        self.last_recorded = false;
        Ok(&self.state.y)
    }

    fn learn(&mut self, next: usize) -> Result<(), SequenceError> {
        if next >= self.config.symbols {
            return Err(SequenceError::InvalidParameter {
                name: "next",
                reason: format!("{next} is beyond the {} symbols", self.config.symbols),
            });
        }
        self.trace.push(
            Input::Symbol(self.last_symbol),
            next,
            1.0,
            self.step_continues,
            &self.state,
        );
        self.last_recorded = true;
        Ok(())
    }

    fn end_sequence(&mut self) -> Result<(), SequenceError> {
        if self.trace.is_empty() {
            return Ok(());
        }
        self.net
            .backward(&self.trace, self.config.through_time, &mut self.grad);
        let finite = self.net.descend(&self.grad, self.config.learning_rate);
        self.trace.clear();
        self.last_recorded = false;
        self.updates += 1;
        if finite {
            Ok(())
        } else {
            Err(SequenceError::Diverged {
                model: "elman",
                presentations: self.updates,
            })
        }
    }

    fn units(&self) -> usize {
        self.config.hidden
    }

    fn height(&self) -> usize {
        1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unlearned_step_breaks_the_chain() {
        let config = ElmanConfig::reber(7);
        let mut net = ElmanNet::new(&config, &mut tth_core::rng::stream(1, 0)).unwrap();
        net.observe(0).unwrap();
        net.learn(1).unwrap();
        net.observe(1).unwrap();
        net.observe(2).unwrap();
        net.learn(3).unwrap();
        assert_eq!(net.trace.continuations(), [false, false]);
        net.end_sequence().unwrap();
        assert_eq!(net.updates(), 1);
        assert!(net.trace.is_empty());
    }
}
