//! Many independent streams through one network at once. The weights are shared; each stream
//! has its own activations. The dense part of the pass becomes one matrix product
//! `N = W I` over all streams (where faer shines), the high-level corrections a sparse update.

use crate::error::{Result, TthError};
use crate::matrix::Matrix;
use crate::network::Tth;
use faer::{Accum, MatRef, Par};

/// The per-stream state of a batch: activations at `t` and `t-1` for every stream.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchState {
    streams: usize,
    input: Matrix,
    act: Matrix,
    prev: Matrix,
    out: Matrix,
}

impl BatchState {
    /// Number of streams.
    pub fn streams(&self) -> usize {
        self.streams
    }

    /// The outputs of the last step: one column per stream.
    pub fn outputs(&self) -> MatRef<'_, f64> {
        self.out.0.as_ref()
    }

    /// Starts every stream afresh.
    pub fn reset(&mut self) {
        self.act.fill(0.0);
        self.prev.fill(0.0);
        self.out.fill(0.0);
    }
}

impl Tth {
    /// A batch state of `streams` fresh streams for this network.
    pub fn batch_state(&self, streams: usize) -> BatchState {
        let m = self.node_count();
        BatchState {
            streams,
            input: Matrix::zeros(self.input_width(), streams),
            act: Matrix::zeros(m, streams),
            prev: Matrix::zeros(m, streams),
            out: Matrix::zeros(self.outputs(), streams),
        }
    }

    /// One step of every stream: `inputs` holds one column per stream (`inputs` rows). Returns
    /// the outputs, one column per stream. Forward only: learning is per stream.
    ///
    /// Errors if the state was made for a network of another shape (the network grew since).
    pub fn step_batch<'s>(
        &self,
        state: &'s mut BatchState,
        inputs: MatRef<'_, f64>,
    ) -> Result<MatRef<'s, f64>> {
        let (m, n) = (self.node_count(), self.input_width());
        if state.act.nrows() != m || state.input.nrows() != n || state.out.nrows() != self.outputs()
        {
            return Err(TthError::BatchShape(format!(
                "state for {} units and {} inputs, network has {m} and {n}",
                state.act.nrows(),
                state.input.nrows()
            )));
        }
        if inputs.nrows() != self.inputs() || inputs.ncols() != state.streams {
            return Err(TthError::BatchShape(format!(
                "inputs are {}x{}, expected {}x{}",
                inputs.nrows(),
                inputs.ncols(),
                self.inputs(),
                state.streams
            )));
        }
        for b in 0..state.streams {
            let col = state.input.col_mut(b);
            for (i, c) in col.iter_mut().take(self.inputs()).enumerate() {
                let v = inputs[(i, b)];
                if !v.is_finite() {
                    return Err(TthError::NonFinite {
                        what: "batch input",
                        index: i,
                        value: v,
                    });
                }
                *c = v;
            }
            if let Some(bias) = self.config.bias {
                col[n - 1] = bias;
            }
        }
        std::mem::swap(&mut state.act, &mut state.prev);
        if self.use_faer() {
            faer::linalg::matmul::matmul(
                state.act.0.as_mut(),
                Accum::Replace,
                self.weights.0.as_ref(),
                state.input.0.as_ref(),
                1.0,
                Par::Seq,
            );
        } else {
            // The same loop as the single-stream pass, so small networks agree to the bit.
            for b in 0..state.streams {
                let act = state.act.col_mut(b);
                act.fill(0.0);
                for (j, &x) in state.input.col(b).iter().enumerate() {
                    if x != 0.0 {
                        for (a, &w) in act.iter_mut().zip(self.weights.col(j)) {
                            *a += x * w;
                        }
                    }
                }
            }
        }
        for b in 0..state.streams {
            let input = state.input.col(b);
            let prev = state.prev.col(b);
            let act = state.act.0.col_as_slice_mut(b);
            for md in &self.modifiers {
                act[md.to as usize] += input[md.from as usize] * prev[md.row as usize];
            }
            let out = state.out.0.col_as_slice_mut(b);
            for (o, &row) in out.iter_mut().zip(&self.output_rows) {
                *o = act[row as usize];
            }
        }
        Ok(state.out.0.as_ref())
    }
}
