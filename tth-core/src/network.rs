//! The network: units, weights, activations, and the forward pass.
//!
//! All activations at `t` depend on the input at `t` and on high-level activations at `t-1`
//! only, so one pass computes the whole network: `N = W I(t)` plus, for every high-level unit
//! `L_xy`, the correction `N_x += I_y(t) L_xy(t-1)`.

use crate::clock::{Clock, ClockState};
use crate::config::{InitialWeights, KernelChoice, TthConfig};
use crate::error::{Result, TthError, check_finite, check_len};
use crate::growth::GrowthEvent;
use crate::history::InputHistory;
use crate::matrix::Matrix;
use crate::output::OutputLayer;
use crate::rng::{INITIAL_WEIGHTS_STREAM, stream};
use crate::unit::{InputId, Link, Node, NodeId, NodeKind};
use faer::{Accum, MatMut, MatRef, Par};
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// Marks a weight without a high-level unit in the modifier table.
pub(crate) const NO_UNIT: u32 = u32::MAX;

/// A high-level unit's wiring, kept in a flat list for the forward correction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct Modifier {
    /// The high-level unit's row.
    pub row: u32,
    /// The row of the unit whose weight it modifies.
    pub to: u32,
    /// The input column of that weight.
    pub from: u32,
}

/// A temporal transition hierarchy: Ring's constructive high-order network.
///
/// Build one from a [`TthConfig`]; feed it with [`step`](Tth::step); teach it with
/// [`learn_targets`](Tth::learn_targets) or [`learn_errors`](Tth::learn_errors). Save it alone
/// with [`to_bytes`](Tth::to_bytes) or [`save`](Tth::save); run it without disturbing it
/// (evaluation, greedy paths) with [`step_forward`](Tth::step_forward).
///
/// Saved and loaded through its plain image (`snapshot.rs`), so that every network decoded
/// from outside, in whatever it is embedded, is checked for consistency before use.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(
    into = "crate::snapshot::NetworkImage",
    try_from = "crate::snapshot::NetworkImage"
)]
pub struct Tth {
    pub(crate) config: TthConfig,
    /// Weights: one row per non-input unit, one column per input (bias last).
    pub(crate) weights: Matrix,
    pub(crate) nodes: Vec<Node>,
    /// The row of each output, in output order.
    pub(crate) output_rows: Vec<u32>,
    /// For each weight, row-major (`row * width + col`), the high-level unit on it or `NO_UNIT`.
    pub(crate) modifier_of: Vec<u32>,
    /// High-level units in creation order.
    pub(crate) modifiers: Vec<Modifier>,
    /// Activations at `t` and `t-1`.
    pub(crate) act: Vec<f64>,
    pub(crate) prev: Vec<f64>,
    /// Outputs at `t`, gathered from `act`.
    pub(crate) out: Vec<f64>,
    pub(crate) history: InputHistory,
    /// Which recent steps moved the hierarchy's clock (read only with
    /// [`Clock::InputChanges`]).
    pub(crate) clock: ClockState,
    /// Running average of each weight's raw change, and of its magnitude.
    pub(crate) mean: Matrix,
    pub(crate) mabs: Matrix,
    /// Weight changes waiting to be applied (deferred updates), or `None` when learning online.
    pub(crate) pending: Option<Matrix>,
    /// Scratch for learning, sized with the network so that a step allocates nothing.
    pub(crate) delta: Vec<f64>,
    /// With normalised steps, each unit's step, `eta` or less (see
    /// [`StepSize`](crate::config::StepSize)); unused with fixed steps.
    pub(crate) step_scale: Vec<f64>,
    pub(crate) source_slot: Vec<usize>,
    pub(crate) growth_log: Vec<GrowthEvent>,
    /// Creations refused because a cap was reached.
    pub(crate) refused_growth: u64,
    pub(crate) steps: u64,
    pub(crate) learn_steps: u64,
    pub(crate) max_height: u32,
}

impl TthConfig {
    /// Validates and builds the network.
    pub fn build(&self) -> Result<Tth> {
        self.validate()?;
        Ok(Tth::from_valid_config(self.clone()))
    }
}

/// The activations of one run through a network, kept outside it: [`Tth::step_forward`] runs
/// the network on this state, so a network can be evaluated (a greedy path, a prediction)
/// while its own activations, input history and pending delayed learn stay untouched, and
/// without cloning its weights. Sized for the network's shape when made; a step allocates
/// nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct ForwardState {
    /// The input at `t` (bias last), activations at `t` and `t-1`, outputs at `t`.
    input: Vec<f64>,
    act: Vec<f64>,
    prev: Vec<f64>,
    out: Vec<f64>,
    /// No step since the last reset (the next one moves a [`Clock::InputChanges`] clock).
    fresh: bool,
}

impl ForwardState {
    /// Forgets the past, as [`Tth::reset`] does for the network's own state.
    pub fn reset(&mut self) {
        self.fresh = true;
        self.act.fill(0.0);
        self.prev.fill(0.0);
        self.out.fill(0.0);
    }

    /// The outputs of the last step.
    pub fn outputs(&self) -> &[f64] {
        &self.out
    }
}

impl Tth {
    /// From this many weights up, [`KernelChoice::Auto`] uses faer's product.
    pub const FAER_THRESHOLD: usize = 1024;

    pub(crate) fn from_valid_config(config: TthConfig) -> Self {
        let width = config.input_width();
        let m = config.outputs;
        let mut weights = Matrix::zeros(m, width);
        if let InitialWeights::Uniform { range, seed } = config.initial_weights {
            let mut rng = stream(seed, INITIAL_WEIGHTS_STREAM);
            for j in 0..width {
                for w in weights.col_mut(j) {
                    *w = rng.random_range(-range..=range);
                }
            }
        }
        let nodes = (0..m as u32)
            .map(|index| Node {
                kind: NodeKind::Output { index },
                height: 0,
            })
            .collect();
        let depth = 1 + config.max_lag;
        Tth {
            weights,
            nodes,
            output_rows: (0..m as u32).collect(),
            modifier_of: vec![NO_UNIT; m * width],
            modifiers: Vec::new(),
            act: vec![0.0; m],
            prev: vec![0.0; m],
            out: vec![0.0; m],
            history: InputHistory::new(width, depth),
            clock: ClockState::new(),
            mean: Matrix::zeros(m, width),
            mabs: Matrix::zeros(m, width),
            pending: None,
            delta: vec![0.0; m],
            step_scale: vec![0.0; m],
            source_slot: vec![0; m],
            growth_log: Vec::new(),
            refused_growth: 0,
            steps: 0,
            learn_steps: 0,
            max_height: 0,
            config,
        }
    }

    /// The configuration the network was built with (structure changes update the unit counts).
    pub fn config(&self) -> &TthConfig {
        &self.config
    }

    /// Changes the growth parameters of a living network (the paper switches from the
    /// imitation test, `Theta = 0.05`, to the utility test, `Theta = 0.01`). Validated as in
    /// [`TthConfig::validate`].
    pub fn set_growth(&mut self, growth: crate::growth::GrowthConfig) -> Result<()> {
        let config = TthConfig {
            growth,
            ..self.config.clone()
        };
        config.validate()?;
        self.config = config;
        Ok(())
    }

    /// Changes the learning rate of a living network.
    pub fn set_learning_rate(&mut self, learning_rate: f64) -> Result<()> {
        let config = TthConfig {
            learning_rate,
            ..self.config.clone()
        };
        config.validate()?;
        self.config = config;
        Ok(())
    }

    /// Number of input units, not counting the bias.
    pub fn inputs(&self) -> usize {
        self.config.inputs
    }

    /// Number of output units.
    pub fn outputs(&self) -> usize {
        self.output_rows.len()
    }

    /// Width of the input vector the weights see (inputs plus the bias).
    pub fn input_width(&self) -> usize {
        self.weights.ncols()
    }

    /// Number of non-input units (outputs and high-level units).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Number of high-level units.
    pub fn high_level_units(&self) -> usize {
        self.modifiers.len()
    }

    /// The greatest height of any unit (0 without high-level units).
    pub fn max_height(&self) -> usize {
        self.max_height as usize
    }

    /// The non-input units in row order.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The row of output `index`.
    pub fn output_node(&self, index: usize) -> NodeId {
        NodeId(self.output_rows[index])
    }

    /// The weight from `link.from` into `link.to`.
    pub fn weight(&self, link: Link) -> f64 {
        self.weights.get(link.to.0 as usize, link.from.0 as usize)
    }

    /// Sets a weight (for tests, imports and hand-built networks).
    pub fn set_weight(&mut self, link: Link, value: f64) -> Result<()> {
        self.check_link(link)?;
        *self
            .weights
            .get_mut(link.to.0 as usize, link.from.0 as usize) = value;
        Ok(())
    }

    /// The weight matrix: rows are non-input units, columns inputs (bias last). A
    /// [`Matrix`] is this crate's own type: read it with [`Matrix::get`] and [`Matrix::col`]
    /// (a column is a contiguous slice) without depending on faer; its field is the faer
    /// matrix for those who do (the version [`crate::faer`] re-exports).
    pub fn weights(&self) -> &Matrix {
        &self.weights
    }

    /// The high-level unit on weight `link`, if any.
    pub fn modifier(&self, link: Link) -> Option<NodeId> {
        let row = self.modifier_of[link.to.0 as usize * self.input_width() + link.from.0 as usize];
        (row != NO_UNIT).then_some(NodeId(row))
    }

    /// The growth statistics `(mean, mabs)` of weight `link`.
    pub fn growth_statistics(&self, link: Link) -> (f64, f64) {
        let (i, j) = (link.to.0 as usize, link.from.0 as usize);
        (self.mean.get(i, j), self.mabs.get(i, j))
    }

    /// Every unit the network created by itself, in order.
    pub fn growth_log(&self) -> &[GrowthEvent] {
        &self.growth_log
    }

    /// How many unit creations a cap refused.
    pub fn refused_growth(&self) -> u64 {
        self.refused_growth
    }

    /// Forward steps taken since the network was built.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Learn steps taken since the network was built.
    pub fn learn_steps(&self) -> u64 {
        self.learn_steps
    }

    /// The outputs of the last step.
    pub fn output_values(&self) -> &[f64] {
        &self.out
    }

    /// The activation of every non-input unit at the last step, in row order.
    pub fn activations(&self) -> &[f64] {
        &self.act
    }

    /// Forgets the past: activations and input history to zero, as at the start of a sequence.
    /// Weights and growth statistics are kept.
    pub fn reset(&mut self) {
        self.act.fill(0.0);
        self.prev.fill(0.0);
        self.out.fill(0.0);
        self.history.clear();
        self.clock.reset();
    }

    /// One time step: takes the input at `t` and returns the outputs at `t`.
    ///
    /// Allocates nothing. Errors (and changes nothing) if the input has the wrong length or a
    /// non-finite value.
    pub fn step(&mut self, input: &[f64]) -> Result<&[f64]> {
        check_len("input", input, self.config.inputs)?;
        check_finite("input", input)?;
        let clock = self.config.clock;
        let moves = self
            .clock
            .moves(clock, &self.history.get(0)[..input.len()], input);
        if clock != Clock::EveryStep {
            self.clock.record(moves);
        }
        // A held step (the input repeats under `Clock::InputChanges`) keeps the newest input
        // and the previous activations: the activations are recomputed from the same past.
        if moves {
            let slot = self.history.advance();
            slot[..input.len()].copy_from_slice(input);
            if let Some(b) = self.config.bias {
                slot[input.len()] = b;
            }
            std::mem::swap(&mut self.act, &mut self.prev);
        }
        let wiring = Wiring {
            weights: &self.weights,
            modifiers: &self.modifiers,
            output_rows: &self.output_rows,
            faer: self.use_faer(),
            output: self.config.output,
        };
        // Field by field, so that the activations can be written while the wiring is read.
        wiring.forward(
            self.history.get(0),
            &self.prev,
            &mut self.act,
            &mut self.out,
        );
        self.steps += 1;
        Ok(&self.out)
    }

    /// A fresh [`ForwardState`] for this network (as after [`reset`](Tth::reset)).
    pub fn forward_state(&self) -> ForwardState {
        let m = self.nodes.len();
        ForwardState {
            input: vec![0.0; self.input_width()],
            act: vec![0.0; m],
            prev: vec![0.0; m],
            out: vec![0.0; self.outputs()],
            fresh: true,
        }
    }

    /// One time step on `state` instead of the network's own activations: the outputs are
    /// exactly those [`step`](Tth::step) would give from the same past, and the network is not
    /// changed (its step counter included). Allocates nothing.
    ///
    /// Errors if the input is wrong (as `step`) or the state was made for a network of
    /// another shape (the network grew since: make a new state).
    pub fn step_forward<'s>(
        &self,
        state: &'s mut ForwardState,
        input: &[f64],
    ) -> Result<&'s [f64]> {
        check_len("input", input, self.config.inputs)?;
        check_finite("input", input)?;
        if state.act.len() != self.nodes.len() || state.input.len() != self.input_width() {
            return Err(TthError::StateShape(format!(
                "state for {} units and {} inputs, network has {} and {}",
                state.act.len(),
                state.input.len(),
                self.nodes.len(),
                self.input_width()
            )));
        }
        let moves = match self.config.clock {
            Clock::EveryStep => true,
            Clock::InputChanges => state.fresh || state.input[..input.len()] != *input,
        };
        state.fresh = false;
        if moves {
            state.input[..input.len()].copy_from_slice(input);
            if let Some(b) = self.config.bias {
                state.input[input.len()] = b;
            }
            std::mem::swap(&mut state.act, &mut state.prev);
        }
        self.wiring()
            .forward(&state.input, &state.prev, &mut state.act, &mut state.out);
        Ok(&state.out)
    }

    /// What the forward pass reads of the network.
    fn wiring(&self) -> Wiring<'_> {
        Wiring {
            weights: &self.weights,
            modifiers: &self.modifiers,
            output_rows: &self.output_rows,
            faer: self.use_faer(),
            output: self.config.output,
        }
    }

    pub(crate) fn use_faer(&self) -> bool {
        match self.config.kernel {
            KernelChoice::Loop => false,
            KernelChoice::Faer => true,
            KernelChoice::Auto => self.nodes.len() * self.input_width() >= Self::FAER_THRESHOLD,
        }
    }

    pub(crate) fn check_link(&self, link: Link) -> Result<()> {
        if link.to.0 as usize >= self.nodes.len() {
            return Err(TthError::UnknownUnit(format!(
                "unit {}",
                self.unit_number(link.to)
            )));
        }
        if link.from.0 as usize >= self.input_width() {
            return Err(TthError::UnknownUnit(link.from.to_string()));
        }
        Ok(())
    }

    /// Adds a high-level unit on weight `link` by hand, with zero incoming weights, so that no
    /// output changes. Growth normally does this by itself; this is the same operation.
    ///
    /// Errors if the weight already has a unit, or if a cap forbids it.
    pub fn add_unit(&mut self, link: Link) -> Result<NodeId> {
        self.check_link(link)?;
        if self.modifier(link).is_some() {
            return Err(TthError::WeightTaken(
                link.numbered(self.input_width()).to_string(),
            ));
        }
        let height = self.nodes[link.to.0 as usize].height + 1;
        if let Some(cap) = self.config.growth.max_units
            && self.modifiers.len() >= cap
        {
            return Err(TthError::CapReached(format!("{cap} high-level units")));
        }
        if let Some(cap) = self.config.growth.max_height
            && height as usize > cap
        {
            return Err(TthError::CapReached(format!("height {cap}")));
        }
        Ok(self.insert_unit(link, height))
    }

    /// Appends the row of a new high-level unit; checks were done by the caller.
    pub(crate) fn insert_unit(&mut self, link: Link, height: u32) -> NodeId {
        let row = self.nodes.len();
        let width = self.input_width();
        self.nodes.push(Node {
            kind: NodeKind::HighLevel { link },
            height,
        });
        self.weights.resize(row + 1, width, 0.0);
        self.mean.resize(row + 1, width, 0.0);
        self.mabs.resize(row + 1, width, 0.0);
        if let Some(p) = &mut self.pending {
            p.resize(row + 1, width, 0.0);
        }
        self.modifier_of.extend(std::iter::repeat_n(NO_UNIT, width));
        self.modifier_of[link.to.0 as usize * width + link.from.0 as usize] = row as u32;
        self.modifiers.push(Modifier {
            row: row as u32,
            to: link.to.0,
            from: link.from.0,
        });
        self.act.push(0.0);
        self.prev.push(0.0);
        self.delta.push(0.0);
        self.step_scale.push(0.0);
        self.source_slot.push(0);
        if height > self.max_height {
            self.max_height = height;
            self.history
                .set_depth(self.max_height as usize + self.config.max_lag + 1);
        }
        NodeId(row as u32)
    }

    /// The paper's number of a non-input unit: inputs come first (`0..width`), then the
    /// non-input units in row order (see [`crate::unit`] for the one numbering people read).
    pub fn unit_number(&self, node: NodeId) -> usize {
        node.unit_number(self.input_width())
    }

    /// Input `index` (the bias, if any, is the last input).
    pub fn input_id(&self, index: usize) -> Result<InputId> {
        if index < self.input_width() {
            Ok(InputId(index as u32))
        } else {
            Err(TthError::UnknownUnit(format!("input {index}")))
        }
    }
}

/// The parts of a network the forward pass reads, borrowed apart from the activations it
/// writes, so that [`Tth::step`] and [`Tth::step_forward`] run the same code on different
/// states.
pub(crate) struct Wiring<'a> {
    pub(crate) weights: &'a Matrix,
    pub(crate) modifiers: &'a [Modifier],
    pub(crate) output_rows: &'a [u32],
    pub(crate) faer: bool,
    pub(crate) output: OutputLayer,
}

impl Wiring<'_> {
    /// Computes `act` from the input `current` and the previous activations `prev`, and
    /// gathers the outputs into `out`.
    pub(crate) fn forward(&self, current: &[f64], prev: &[f64], act: &mut [f64], out: &mut [f64]) {
        let (m, n) = (act.len(), current.len());
        if self.faer {
            faer::linalg::matmul::matmul(
                MatMut::from_column_major_slice_mut(act, m, 1),
                Accum::Replace,
                self.weights.0.as_ref(),
                MatRef::from_column_major_slice(current, n, 1),
                1.0,
                Par::Seq,
            );
        } else {
            act.fill(0.0);
            for (j, &x) in current.iter().enumerate() {
                if x != 0.0 {
                    for (a, &w) in act.iter_mut().zip(self.weights.col(j)) {
                        *a += x * w;
                    }
                }
            }
        }
        for md in self.modifiers {
            act[md.to as usize] += current[md.from as usize] * prev[md.row as usize];
        }
        for (o, &row) in out.iter_mut().zip(self.output_rows) {
            *o = act[row as usize];
        }
        // The activations stay the linear sums (a unit on an output's weight never sees the
        // softmax); only the outputs are normalised.
        self.output.apply(out);
    }
}
