//! Many independent streams through one network at once. The weights are shared; each stream
//! has its own activations and input history.
//!
//! Every per-unit quantity is a row of `streams` contiguous values (a units x streams matrix
//! stored row by row, its first value on a cache line), so that all the work is contiguous:
//! - the forward pass, the product `N = W I` and the corrections `N_x += I_y L(t-1)` of the
//!   high-level units, is one sweep over tiles of units by streams held in registers, with the
//!   machine's widest vector instructions (see `batch_fused`); the inputs are checked finite
//!   in the pass that copies them into the history (see `batch_kernels`);
//! - when the outputs are the first rows and linear (the usual case) they are read in place.
//!
//! Stream by stream the sweep does exactly the arithmetic of [`Tth::step`] (with faer's kernel
//! the fused multiply-adds of faer's matrix-vector product, in its order; with the loop kernel
//! a multiplication then an addition; each correction a multiplication then an addition, in
//! the modifiers' order), so a batch agrees with the streams run one by one to the bit.
//!
//! [`Tth::learn_batch_targets`] learns from every stream at once: the mean over the streams of
//! each stream's change under Ring's rule, all from the same pre-update weights. The changes
//! of the units of one height come from the inputs of that many steps ago, so they are one
//! faer product of those units' errors by those inputs; the errors are kept grouped by height
//! for it.

use crate::aligned::AlignedBuf;
use crate::batch_fused::{ForwardPlan, FusedForward};
use crate::batch_kernels::{AllFinite, Backward, CopyFinite};
use crate::config::StepSize;
use crate::error::{Result, TthError};
use crate::growth::StatisticsMode;
use crate::learn::{LearnOutcome, flushed};
use crate::matrix::Matrix;
use crate::network::Tth;
use crate::output::{OutputLayer, softmax_in_place};
use faer::{Accum, MatMut, MatRef, Par};
use pulp::Arch;

/// The per-stream state of a batch: inputs of the last steps, activations at `t` and `t-1`,
/// and the scratch of a batched learn step, sized with the network so that neither a step nor
/// a learn step allocates (until growth adds units).
#[derive(Debug, Clone, PartialEq)]
pub struct BatchState {
    streams: usize,
    /// Input width (bias included), non-input units and outputs of the network it fits.
    width: usize,
    units: usize,
    outputs: usize,
    /// `slots` input blocks of `width x streams` (row `j` is input `j` of every stream); block
    /// `head` holds the newest. One more slot than the highest unit needs, so that a step
    /// writes its inputs into the oldest one and can still refuse them without losing a thing.
    history: AlignedBuf,
    slots: usize,
    head: usize,
    /// Activations, `units x streams`: at `t-1` before a step, overwritten with those at `t`
    /// (one buffer, not two in turn: a step streams through half the memory, which then stays
    /// in the core's second-level cache from one step to the next).
    act: AlignedBuf,
    /// Outputs when they must be gathered (a softmax, or outputs that are not the first rows).
    out: Vec<f64>,
    outputs_in_act: bool,
    /// One stream's outputs, for the softmax.
    scratch_out: Vec<f64>,
    /// Learning: each unit's errors, `units x streams`, in the order of `position` (units
    /// grouped by height); where each height's group starts (and a cursor to fill them).
    delta: AlignedBuf,
    position: Vec<usize>,
    group_start: Vec<usize>,
    cursor: Vec<usize>,
    /// The summed raw changes, `units x width`, rows in `position` order.
    grad: Matrix,
    /// Whether input `j` of the block `h` steps old is non-zero in some stream (`h * width +
    /// j`), and whether unit `i` has an error in some stream: the growth statistics' tests.
    active: Vec<bool>,
    has_error: Vec<bool>,
    /// The order of the forward pass's sweep, for the network's modifiers.
    plan: ForwardPlan,
}

impl BatchState {
    /// Number of streams.
    pub fn streams(&self) -> usize {
        self.streams
    }

    /// The outputs of the last step: one column per stream.
    pub fn outputs(&self) -> MatRef<'_, f64> {
        let values = if self.outputs_in_act {
            &self.act[..self.outputs * self.streams]
        } else {
            &self.out[..]
        };
        MatRef::from_row_major_slice(values, self.outputs, self.streams)
    }

    /// Starts every stream afresh.
    pub fn reset(&mut self) {
        self.act.fill(0.0);
        self.out.fill(0.0);
        self.history.fill(0.0);
        self.outputs_in_act = false;
        self.head = 0;
    }

    /// The input block `age` steps old.
    fn block(&self, age: usize) -> &[f64] {
        let s = (self.head + self.slots - age) % self.slots;
        let size = self.width * self.streams;
        &self.history[s * size..(s + 1) * size]
    }

    /// Makes room for the units and heights the network has grown to (new units start at 0).
    fn fit(&mut self, net: &Tth) {
        let (m, b) = (net.node_count(), self.streams);
        self.units = m;
        for v in [&mut self.act, &mut self.delta] {
            v.resize(m * b);
        }
        self.position.resize(m, 0);
        self.has_error.resize(m, false);

        self.grad.resize(m, self.width, 0.0);
        let slots = net.max_height() + 2;
        if slots > self.slots {
            // Keep every age: in the new ring the newest block is slot 0, older ones below it.
            let size = self.width * b;
            let mut history = AlignedBuf::zeros(slots * size);
            for age in 0..self.slots {
                let s = (slots - age) % slots;
                history[s * size..(s + 1) * size].copy_from_slice(self.block(age));
            }
            self.history = history;
            self.slots = slots;
            self.head = 0;
            self.active.resize(slots * self.width, false);
            self.group_start.resize(slots + 1, 0);
            self.cursor.resize(slots, 0);
        }
    }
}

impl Tth {
    /// A batch state of `streams` fresh streams for this network.
    pub fn batch_state(&self, streams: usize) -> BatchState {
        let (m, n, o) = (self.node_count(), self.input_width(), self.outputs());
        let slots = self.max_height() + 2;
        let mut state = BatchState {
            streams,
            width: n,
            units: m,
            outputs: o,
            history: AlignedBuf::zeros(slots * n * streams),
            slots,
            head: 0,
            act: AlignedBuf::zeros(m * streams),
            out: vec![0.0; o * streams],
            outputs_in_act: false,
            scratch_out: vec![0.0; o],
            delta: AlignedBuf::zeros(m * streams),
            position: vec![0; m],
            group_start: vec![0; slots + 1],
            cursor: vec![0; slots],
            grad: Matrix::zeros(m, n),
            active: vec![false; slots * n],
            has_error: vec![false; m],
            plan: ForwardPlan::default(),
        };
        state.plan.update(&self.modifiers, m);
        state
    }

    fn check_batch(&self, state: &BatchState) -> Result<()> {
        if self.config.clock != crate::clock::Clock::EveryStep {
            // Each stream would hold its clock at its own steps: not batched (yet).
            return Err(TthError::InvalidConfig {
                field: "clock".into(),
                reason: "must be every_step for batched streams".into(),
            });
        }
        if state.streams == 0 {
            return Err(TthError::StateShape("a batch of no streams".into()));
        }
        if state.units != self.node_count()
            || state.width != self.input_width()
            || state.outputs != self.outputs()
            || state.slots < self.max_height() + 2
        {
            return Err(TthError::StateShape(format!(
                "state for {} units and {} inputs, network has {} and {}",
                state.units,
                state.width,
                self.node_count(),
                self.input_width()
            )));
        }
        Ok(())
    }

    /// One step of every stream: `inputs` holds one column per stream (`inputs` rows). Returns
    /// the outputs, one column per stream. Fastest when each input's row is contiguous
    /// (a row-major matrix, as `MatRef::from_row_major_slice` makes): the state keeps them so.
    ///
    /// Allocates nothing. Errors if the state was made for a network of another shape (the
    /// network grew since), or an input is not finite (then no stream has moved).
    pub fn step_batch<'s>(
        &self,
        state: &'s mut BatchState,
        inputs: MatRef<'_, f64>,
    ) -> Result<MatRef<'s, f64>> {
        self.check_batch(state)?;
        let next = self.load_batch_inputs(state, inputs)?;
        state.head = next;
        self.batch_forward(state);
        self.batch_outputs(state);
        Ok(state.outputs())
    }

    /// Writes `inputs` (and the bias) into the history's oldest block, which no learn step
    /// needs any more, and returns that block's slot; the head is left where it is, so that
    /// on an error (a shape, an input not finite) no stream has moved.
    fn load_batch_inputs(&self, state: &mut BatchState, inputs: MatRef<'_, f64>) -> Result<usize> {
        let (n, b, ni) = (self.input_width(), state.streams, self.inputs());
        if inputs.nrows() != ni || inputs.ncols() != b {
            return Err(TthError::StateShape(format!(
                "inputs are {}x{}, expected {ni}x{b}",
                inputs.nrows(),
                inputs.ncols(),
            )));
        }
        let next = if state.head + 1 == state.slots {
            0
        } else {
            state.head + 1
        };
        let block = &mut state.history[next * n * b..(next + 1) * n * b];
        let arch = Arch::new();
        let finite = match inputs.try_as_row_major() {
            // The usual layout: each row copied and checked in the one pass.
            Some(rows) => {
                block[..ni * b]
                    .chunks_exact_mut(b)
                    .enumerate()
                    .fold(true, |finite, (j, to)| {
                        let from = rows.row(j).as_slice();
                        arch.dispatch(CopyFinite { from, to }) && finite
                    })
            }
            None => {
                MatMut::from_row_major_slice_mut(&mut block[..ni * b], ni, b).copy_from(inputs);
                arch.dispatch(AllFinite(&block[..ni * b]))
            }
        };
        let given = &block[..ni * b];
        if !finite {
            let at = given.iter().position(|v| !v.is_finite()).unwrap_or(0);
            return Err(TthError::NonFinite {
                what: "batch input",
                index: at / b,
                value: given[at],
            });
        }
        if let Some(bias) = self.config.bias {
            block[ni * b..].fill(bias);
        }
        Ok(next)
    }

    /// The units' activations of every stream from the inputs at the head: the product and
    /// the high-level units' corrections in one sweep (see `batch_fused`).
    fn batch_forward(&self, state: &mut BatchState) {
        let (n, b, head) = (self.input_width(), state.streams, state.head);
        state.plan.update(&self.modifiers, state.units);
        Arch::new().dispatch(FusedForward {
            weights: &self.weights,
            x: &state.history[head * n * b..(head + 1) * n * b],
            act: &mut state.act,
            streams: b,
            plan: &state.plan,
            fused: self.use_faer(),
        });
    }

    /// The outputs of every stream: read in place from the activations when the output units
    /// are the first rows and linear, else copied out (and through the softmax).
    fn batch_outputs(&self, state: &mut BatchState) {
        let b = state.streams;
        state.outputs_in_act = self.config.output == OutputLayer::Linear
            && self
                .output_rows
                .iter()
                .enumerate()
                .all(|(k, &row)| row as usize == k);
        if state.outputs_in_act {
            return;
        }
        for (o, &row) in self.output_rows.iter().enumerate() {
            let row = row as usize;
            state.out[o * b..(o + 1) * b].copy_from_slice(&state.act[row * b..(row + 1) * b]);
        }
        if self.config.output == OutputLayer::Softmax {
            // Stream by stream: a stream's outputs are a column, `b` apart.
            let o = self.outputs();
            for k in 0..b {
                let scratch = &mut state.scratch_out;
                for (c, v) in scratch.iter_mut().enumerate() {
                    *v = state.out[c * b + k];
                }
                softmax_in_place(scratch);
                for (c, &v) in scratch[..o].iter().enumerate() {
                    state.out[c * b + k] = v;
                }
            }
        }
    }

    /// Learns the last batched step's outputs towards `targets` (one column per stream, one
    /// row per output): every weight moves by the mean over the streams of the change Ring's
    /// rule gives that stream, all computed from the weights before the step, and the growth
    /// statistics see that mean change. With one stream this is exactly
    /// [`learn_targets`](Tth::learn_targets). If growth adds units, the state grows with the
    /// network (that step allocates); otherwise nothing is allocated.
    ///
    /// Errors if the state does not fit the network, a target is not finite (nothing moves),
    /// normalised, bounded or stable steps are configured (they are per stream), or a weight
    /// diverges.
    pub fn learn_batch_targets(
        &mut self,
        state: &mut BatchState,
        targets: MatRef<'_, f64>,
    ) -> Result<LearnOutcome> {
        self.check_batch(state)?;
        let (m, b) = (self.node_count(), state.streams);
        self.check_batch_targets(targets, b)?;
        let heights = self.group_by_height(state);
        self.batch_errors(state, targets);
        self.batch_changes(state, heights);
        let finite = self.update_weights_batch(state, 1.0 / b as f64);
        let outcome = self.finish_learn(finite, None)?;
        if outcome.created > 0 {
            state.fit(self);
            state.plan.update(&self.modifiers, state.units);
        }
        debug_assert_eq!(state.units, m + outcome.created);
        Ok(outcome)
    }

    /// Refuses targets of the wrong shape or not finite, and normalised steps (they are per
    /// stream), before anything moves.
    fn check_batch_targets(&self, targets: MatRef<'_, f64>, b: usize) -> Result<()> {
        let o = self.outputs();
        if targets.nrows() != o || targets.ncols() != b {
            return Err(TthError::StateShape(format!(
                "targets are {}x{}, expected {o}x{b}",
                targets.nrows(),
                targets.ncols(),
            )));
        }
        for c in 0..o {
            for k in 0..b {
                let v = targets[(c, k)];
                if !v.is_finite() {
                    return Err(TthError::NonFinite {
                        what: "batch targets",
                        index: c,
                        value: v,
                    });
                }
            }
        }
        if self.config.step_size != StepSize::Fixed {
            return Err(TthError::InvalidConfig {
                field: "step_size".into(),
                reason: "is not fixed (the other step rules are per stream): batched learning \
                         takes fixed steps"
                    .into(),
            });
        }
        Ok(())
    }

    /// Units grouped by height (a counting sort: heights are small), stable in row order:
    /// each unit's position in the error rows. Returns the number of heights.
    fn group_by_height(&self, st: &mut BatchState) -> usize {
        let heights = self.max_height() + 1;
        st.group_start[..=heights].fill(0);
        for node in &self.nodes {
            st.group_start[node.height as usize + 1] += 1;
        }
        for h in 0..heights {
            st.group_start[h + 1] += st.group_start[h];
        }
        st.cursor[..heights].copy_from_slice(&st.group_start[..heights]);
        for (p, node) in st.position.iter_mut().zip(&self.nodes) {
            let h = node.height as usize;
            *p = st.cursor[h];
            st.cursor[h] += 1;
        }
        heights
    }

    /// The errors of every stream: outputs first, then each high-level unit from the unit it
    /// feeds.
    fn batch_errors(&self, st: &mut BatchState, targets: MatRef<'_, f64>) {
        let (n, b, o) = (self.input_width(), st.streams, self.outputs());
        let outputs = if st.outputs_in_act {
            &st.act[..o * b]
        } else {
            &st.out[..]
        };
        for (c, &row) in self.output_rows.iter().enumerate() {
            let p = st.position[row as usize];
            let d = &mut st.delta[p * b..(p + 1) * b];
            for (k, (d, &out)) in d.iter_mut().zip(&outputs[c * b..(c + 1) * b]).enumerate() {
                *d = flushed(targets[(c, k)] - out);
            }
        }
        let arch = Arch::new();
        let size = n * b;
        for md in &self.modifiers {
            let age = self.nodes[md.to as usize].height as usize;
            let s = (st.head + st.slots - age) % st.slots;
            let from = md.from as usize;
            let x = &st.history[s * size + from * b..s * size + (from + 1) * b];
            let (pt, pr) = (st.position[md.to as usize], st.position[md.row as usize]);
            // A unit sits higher than the unit it feeds, so its group comes later.
            let (low, high) = st.delta.split_at_mut(pr * b);
            arch.dispatch(Backward {
                x,
                to: &low[pt * b..(pt + 1) * b],
                row: &mut high[..b],
            });
        }
    }

    /// Each height's changes: its units' errors times the inputs of that many steps ago
    /// (which inputs were active, and which units have an error, for the update).
    fn batch_changes(&self, st: &mut BatchState, heights: usize) {
        let (n, b) = (self.input_width(), st.streams);
        let size = n * b;
        for h in 0..heights {
            let (start, end) = (st.group_start[h], st.group_start[h + 1]);
            let s = (st.head + st.slots - h) % st.slots;
            let x = &st.history[s * size..(s + 1) * size];
            for (j, row) in x.chunks_exact(b).enumerate() {
                st.active[h * n + j] = row.iter().any(|&v| v != 0.0);
            }
            if start == end {
                continue;
            }
            faer::linalg::matmul::matmul(
                st.grad.0.as_mut().subrows_mut(start, end - start),
                Accum::Replace,
                MatRef::from_row_major_slice(&st.delta[start * b..end * b], end - start, b),
                MatRef::from_row_major_slice(x, n, b).transpose(),
                1.0,
                Par::Seq,
            );
        }
        for (e, &p) in st.has_error.iter_mut().zip(&st.position) {
            *e = st.delta[p * b..(p + 1) * b].iter().any(|&d| d != 0.0);
        }
    }

    /// `w += eta * dw` with `dw` the summed changes times `scale`, and the growth statistics of
    /// `dw`, as the per-stream rule does with fixed steps (the same expressions, so that one
    /// stream gives its very bits). Returns whether every weight is still finite.
    fn update_weights_batch(&mut self, st: &BatchState, scale: f64) -> bool {
        let eta = self.config.learning_rate;
        let sigma = self.config.growth.sigma;
        let keep = 1.0 - sigma;
        let statistics = self.config.growth.statistics;
        let every_step = statistics == StatisticsMode::EveryStep;
        let on_change = statistics == StatisticsMode::OnChange;
        let n = self.weights.ncols();
        let mut finite = true;
        for j in 0..n {
            let mean = self.mean.col_mut(j);
            let mabs = self.mabs.col_mut(j);
            let target = match &mut self.pending {
                Some(p) => p.col_mut(j),
                None => self.weights.col_mut(j),
            };
            let g = st.grad.col(j);
            let rows = mean
                .iter_mut()
                .zip(mabs.iter_mut())
                .zip(target.iter_mut())
                .zip(self.nodes.iter().zip(&st.position).zip(&st.has_error));
            for (((m, a), w), ((node, &p), &has_error)) in rows {
                let dw = g[p] * scale;
                let active = st.active[node.height as usize * n + j];
                if every_step || (active && (has_error || !on_change)) {
                    *m = sigma * dw + keep * *m;
                    *a = sigma * dw.abs() + keep * *a;
                }
                *w += eta * dw;
                finite &= w.is_finite();
            }
        }
        finite
    }
}
