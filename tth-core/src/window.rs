//! How far back the state a step carries reaches: a finite window of past inputs, so that a
//! run restarted after [`Tth::reset`] a few steps before step `k` reaches step `k` in exactly
//! the state, bit for bit, of the run from the start.
//!
//! Why (read from [`Tth::step`] and the forward pass): a step reads the newest input, the
//! previous step's activations and the weights; it writes the activations, the outputs, the
//! input history and the step counter, nothing else (the growth statistics and weights change
//! only in a learn). A unit's activation at `t` is its weights times the input at `t` plus, for
//! each high-level unit on one of its weights, that unit's activation at `t - 1` times an input
//! at `t`. A unit on a weight of a unit of height `h` has height `h + 1`, and a unit of the
//! greatest height `H` has no unit on its weights: its activation at `t` is a function of the
//! input at `t` alone. By induction down the heights, a unit of height `h` at `t` is a function
//! of the inputs at `t - (H - h) ..= t` only, through the same floating-point operations in the
//! same order; every unit (the outputs, height 0, included) at `t` of the inputs at
//! `t - H ..= t`. A learn at lag `l` after step `t` reads the history at ages
//! `l + height <= l + H` (the inputs at `t - l - H` and later), the activations and outputs
//! of `t`, and the weights and statistics: so the learn of the decision at `k` after the next
//! step, `l = 1`, reads the inputs at `k - H ..= k + 1`, all of them in the window.
//!
//! Not so under [`Clock::InputChanges`]: a repeated input holds the activations and the
//! history, so the window counts changes of the input, not steps, and may reach back to the
//! start of the sequence; a reset also makes its first step move the clock whatever the input.

use crate::clock::Clock;
use crate::network::Tth;

impl Tth {
    /// How many steps before step `k` the activations and outputs at `k` depend on: after
    /// [`reset`](Tth::reset), stepping the inputs of `k - L ..= k` (`L` the answer) leaves
    /// every activation and output as stepping the whole sequence from its start does, to the
    /// bit, and a learn at lag `l` after step `k + l` as well (it reads back to `k - L`). The
    /// network's greatest unit height under [`Clock::EveryStep`]; `None` under
    /// [`Clock::InputChanges`], where the state may depend on the whole sequence. The proof is
    /// in the module's documentation; the input history and step counter of the two runs
    /// differ (older inputs, fewer steps), and neither is read by a step or a learn there.
    pub fn memory_steps(&self) -> Option<usize> {
        match self.config.clock {
            Clock::EveryStep => {
                let height = self.nodes.iter().map(|n| n.height).max().unwrap_or(0);
                Some(height as usize)
            }
            Clock::InputChanges => None,
        }
    }

    /// Whether every activation and output stays finite on any sequence of inputs of at most
    /// `input_bound` in size (the bias included), whatever its length: then a run over fewer
    /// of its steps cannot miss a step whose outputs would have been refused as not finite.
    ///
    /// A bound `A` of each unit's activation, from the top of the hierarchy down: the sum of
    /// its weights' sizes times the input bound, plus the input bound times the bound of each
    /// unit on its weights (a unit is always created after the unit it modifies, so the units
    /// in reverse creation order see their modifiers' bounds first). True when every bound is
    /// below `1e300`: the floating-point sums exceed the exact bounds by a few roundings per
    /// height at most, far from overflowing. Costs about one forward step.
    pub fn activations_bounded(&self, input_bound: f64) -> bool {
        if !input_bound.is_finite() {
            return false;
        }
        let x = input_bound.max(self.config.bias.map_or(0.0, f64::abs));
        // Column by column: a column is contiguous.
        let mut bound = vec![0.0; self.nodes.len()];
        for j in 0..self.weights.ncols() {
            for (b, w) in bound.iter_mut().zip(self.weights.col(j)) {
                *b += x * w.abs();
            }
        }
        for md in self.modifiers.iter().rev() {
            bound[md.to as usize] += x * bound[md.row as usize];
        }
        bound.iter().all(|&a| a < 1e300)
    }
}
