//! The last step's activations and outputs computed again from the input history with the
//! weights as they stand now.
//!
//! A delayed learn (`lag = 1`, Q-learning's) changes the weights after the newest step was
//! computed, so the newest outputs, and the activations the next step reads, are those of the
//! weights before that update. A learner that reads them as its next prediction learns from an
//! error stale by one update (and, through the units' delays, by more). The output at `t`
//! depends on the inputs at `t - max_height ..= t` only (a unit of height `h` reaches an
//! output after exactly `h` steps), and the history keeps at least that many, so the newest
//! step can be computed again exactly, as if the current weights had been there from the
//! trial's start.

use crate::network::{Tth, Wiring};

impl Tth {
    /// Computes the newest step's activations and outputs again with the current weights,
    /// from the inputs the history keeps, and returns the outputs: afterwards the network is as
    /// if it had run the whole sequence with these weights (its next step reads the new
    /// activations). Allocates nothing; costs `max_height + 1` forward passes. Does not count
    /// as a step.
    ///
    /// ```
    /// use tth_core::TthConfig;
    ///
    /// let mut net = TthConfig::new(1, 1).build()?;
    /// net.step(&[1.0])?;
    /// net.step(&[1.0])?;
    /// net.learn_errors(&[1.0], 1)?; // the step before the newest, learned late
    /// assert_eq!(net.output_values()[0], 0.0); // computed before the update
    /// assert_eq!(net.refresh()[0], 0.5); // as the weights stand now
    /// # Ok::<(), tth_core::TthError>(())
    /// ```
    pub fn refresh(&mut self) -> &[f64] {
        let oldest = self.max_height as usize;
        self.prev.fill(0.0);
        let faer = self.use_faer();
        // Field by field, so that the activations can be written while the wiring is read.
        let wiring = Wiring {
            weights: &self.weights,
            modifiers: &self.modifiers,
            output_rows: &self.output_rows,
            faer,
            output: self.config.output,
        };
        for age in (0..=oldest).rev() {
            // Older activations than `oldest` reach no output at the newest step: zero is as
            // good as their value.
            wiring.forward(
                self.history.get(age),
                &self.prev,
                &mut self.act,
                &mut self.out,
            );
            if age > 0 {
                std::mem::swap(&mut self.act, &mut self.prev);
            }
        }
        &self.out
    }
}

impl Tth {
    /// Whether the last learn, a delayed one of `lag` steps, moved some output's value at the
    /// newest step: its gradient overlaps that output's gradient at the newest step (with
    /// one-hot inputs, the sensation learned is the one now seen, at every height the update
    /// reached). Only then are the newest outputs [`refresh`](Tth::refresh) would compute
    /// other than those the network holds. Read from the last learn's errors and the input
    /// history, so it holds until the next step; `false` for `lag = 0`.
    pub fn moved_newest(&self, lag: usize) -> bool {
        if lag == 0 {
            return false;
        }
        let lag = self.clock.age(self.config.clock, lag);
        self.output_rows
            .iter()
            .any(|&row| self.delta[row as usize] != 0.0 && self.coupling(row as usize, lag) != 0.0)
    }
}
