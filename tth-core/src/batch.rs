//! Many independent streams through one network at once. The weights are shared; each stream
//! has its own activations. The state is kept with the streams contiguous (a matrix of streams
//! by units), so the dense part of the pass is one faer product `N^T = I^T W^T` and each
//! high-level unit's correction `N_x += I_y L(t-1)` is one vectorisable loop over the streams.

use crate::error::{Result, TthError};
use crate::matrix::Matrix;
use crate::network::Tth;
use crate::output::{OutputLayer, softmax_in_place};
use faer::{Accum, MatRef, Par};

/// The per-stream state of a batch: activations at `t` and `t-1` for every stream.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchState {
    streams: usize,
    /// Streams by inputs (bias last), streams by units, streams by outputs.
    input: Matrix,
    act: Matrix,
    prev: Matrix,
    out: Matrix,
    /// One stream's vectors, for the small-network path that must agree with `step` bit for bit.
    scratch_act: Vec<f64>,
    /// One stream's outputs, for the softmax of [`OutputLayer::Softmax`].
    scratch_out: Vec<f64>,
}

impl BatchState {
    /// Number of streams.
    pub fn streams(&self) -> usize {
        self.streams
    }

    /// The outputs of the last step: one column per stream.
    pub fn outputs(&self) -> MatRef<'_, f64> {
        self.out.0.as_ref().transpose()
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
            input: Matrix::zeros(streams, self.input_width()),
            act: Matrix::zeros(streams, m),
            prev: Matrix::zeros(streams, m),
            out: Matrix::zeros(streams, self.outputs()),
            scratch_act: vec![0.0; m],
            scratch_out: vec![0.0; self.outputs()],
        }
    }

    /// One step of every stream: `inputs` holds one column per stream (`inputs` rows). Returns
    /// the outputs, one column per stream. Forward only: learning is per stream.
    ///
    /// Errors if the state was made for a network of another shape (the network grew since),
    /// or an input is not finite (then no stream has moved).
    pub fn step_batch<'s>(
        &self,
        state: &'s mut BatchState,
        inputs: MatRef<'_, f64>,
    ) -> Result<MatRef<'s, f64>> {
        let (m, n, b) = (self.node_count(), self.input_width(), state.streams);
        if state.act.ncols() != m || state.input.ncols() != n || state.out.ncols() != self.outputs()
        {
            return Err(TthError::StateShape(format!(
                "state for {} units and {} inputs, network has {m} and {n}",
                state.act.ncols(),
                state.input.ncols()
            )));
        }
        if inputs.nrows() != self.inputs() || inputs.ncols() != b {
            return Err(TthError::StateShape(format!(
                "inputs are {}x{}, expected {}x{b}",
                inputs.nrows(),
                inputs.ncols(),
                self.inputs(),
            )));
        }
        state
            .input
            .0
            .as_mut()
            .subcols_mut(0, self.inputs())
            .copy_from(inputs.transpose());
        // Checked after the copy, on contiguous columns; the activations are not touched yet.
        for j in 0..self.inputs() {
            if let Some(k) = state.input.col(j).iter().position(|v| !v.is_finite()) {
                return Err(TthError::NonFinite {
                    what: "batch input",
                    index: j,
                    value: state.input.get(k, j),
                });
            }
        }
        if let Some(bias) = self.config.bias {
            state.input.col_mut(n - 1).fill(bias);
        }
        std::mem::swap(&mut state.act, &mut state.prev);
        if self.use_faer() {
            faer::linalg::matmul::matmul(
                state.act.0.as_mut(),
                Accum::Replace,
                state.input.0.as_ref(),
                self.weights.0.as_ref().transpose(),
                1.0,
                Par::Seq,
            );
            for md in &self.modifiers {
                let (to, from, row) = (md.to as usize, md.from as usize, md.row as usize);
                let x = state.input.col(from);
                let l = state.prev.col(row);
                for ((a, &x), &l) in state.act.col_mut(to).iter_mut().zip(x).zip(l) {
                    *a += x * l;
                }
            }
        } else {
            // Small networks: stream by stream, in exactly the order of `step`, so that the
            // results agree to the bit.
            for k in 0..b {
                let act = &mut state.scratch_act;
                act.fill(0.0);
                for j in 0..n {
                    let x = state.input.get(k, j);
                    if x != 0.0 {
                        for (a, &w) in act.iter_mut().zip(self.weights.col(j)) {
                            *a += x * w;
                        }
                    }
                }
                for md in &self.modifiers {
                    act[md.to as usize] +=
                        state.input.get(k, md.from as usize) * state.prev.get(k, md.row as usize);
                }
                for (i, &a) in act.iter().enumerate() {
                    *state.act.get_mut(k, i) = a;
                }
            }
        }
        for (o, &row) in self.output_rows.iter().enumerate() {
            let (act, out) = (&state.act, &mut state.out);
            out.col_mut(o).copy_from_slice(act.col(row as usize));
        }
        if self.config.output == OutputLayer::Softmax {
            // Stream by stream: the columns of `out` are outputs, a stream is a row.
            for k in 0..b {
                let out = &mut state.scratch_out;
                for (o, v) in out.iter_mut().enumerate() {
                    *v = state.out.get(k, o);
                }
                softmax_in_place(out);
                for (o, &v) in out.iter().enumerate() {
                    *state.out.get_mut(k, o) = v;
                }
            }
        }
        Ok(state.out.0.as_ref().transpose())
    }
}
