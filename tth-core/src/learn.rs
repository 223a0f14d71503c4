//! Ring's learning rule and growth.
//!
//! For a unit `i` of height `tau_i`, `dw_ij(t) = I_j(t - tau_i) delta_i(t)`, where `delta` is the
//! output error for outputs and, for a high-level unit `L_xy`, the raw change `dw_xy(t)` of the
//! weight it modifies. Computed bottom-up from the pre-update weights this is the exact gradient
//! of `E(t) = 1/2 sum (T - O)^2`, with no back-propagation through time: a unit's activation
//! reaches an output along one path, after exactly `tau` steps.
//!
//! With a softmax output layer ([`OutputLayer::Softmax`](crate::OutputLayer)) `O` is the
//! softmax of the linear sums and `E` the cross-entropy; its gradient at the sums is again
//! `T - O`, so the same code computes the exact gradient of that loss.

use crate::config::StepSize;
use crate::error::{Result, TthError, check_finite, check_len};
use crate::growth::{GrowthEvent, GrowthPolicy, GrowthRule, StatisticsMode, UnitsPerStep};
use crate::matrix::Matrix;
use crate::network::{NO_UNIT, Tth};
use crate::unit::{InputId, Link, NodeId};

/// Magnitudes below this are flushed to zero in errors and growth statistics. A converging
/// network's errors, and the running averages of weights no longer used, shrink geometrically;
/// left alone they reach subnormal numbers, whose arithmetic is a hundred times slower, and a
/// long-lived learner would slow to a crawl for nothing: nothing this small affects learning.
const FLUSH: f64 = 1e-150;

/// The statistics are swept for tiny values once every this many learn steps rather than at
/// every update (which cost a fifth of a small network's step). Between sweeps a value shrinks
/// by at most `(1 - sigma)^256` (about 1e-40 at sigma 0.3), so it stays far from subnormal.
const FLUSH_EVERY: u64 = 256;

#[inline]
pub(crate) fn flushed(x: f64) -> f64 {
    if x.abs() < FLUSH { 0.0 } else { x }
}

/// What one learn step did to the structure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LearnOutcome {
    /// High-level units created in this step.
    pub created: usize,
    /// Creations a cap refused in this step.
    pub refused: usize,
}

impl Tth {
    /// Learns the last step's outputs towards `targets` (one per output). With a softmax
    /// output layer the targets should sum to 1 (a one-hot symbol, or probabilities).
    pub fn learn_targets(&mut self, targets: &[f64]) -> Result<LearnOutcome> {
        check_len("targets", targets, self.outputs())?;
        check_finite("targets", targets)?;
        self.delta.fill(0.0);
        for ((&row, &t), &o) in self.output_rows.iter().zip(targets).zip(&self.out) {
            self.delta[row as usize] = t - o;
        }
        self.learn_from_output_deltas(0, None)
    }

    /// Learns the last step's outputs towards `targets`, where `None` means no target (no error)
    /// for that output. With a softmax output layer the outputs depend on each other, so the
    /// error `T - O` on the outputs given is the gradient of a squared error on them only.
    pub fn learn_partial_targets(&mut self, targets: &[Option<f64>]) -> Result<LearnOutcome> {
        if targets.len() != self.outputs() {
            return Err(TthError::Length {
                what: "targets",
                expected: self.outputs(),
                got: targets.len(),
            });
        }
        self.delta.fill(0.0);
        for (k, (&row, t)) in self.output_rows.iter().zip(targets).enumerate() {
            if let Some(t) = *t {
                if !t.is_finite() {
                    return Err(TthError::NonFinite {
                        what: "targets",
                        index: k,
                        value: t,
                    });
                }
                self.delta[row as usize] = t - self.out[k];
            }
        }
        self.learn_from_output_deltas(0, None)
    }

    /// Learns from output errors `T - O` of the step `lag` steps ago (0 = the last step).
    /// The errors are taken at the linear sums: with a softmax output layer, pass
    /// `T - softmax` (the cross-entropy's gradient) yourself.
    ///
    /// Reinforcement learning knows the target of step `t` only at `t+1`: call this with
    /// `lag = 1` after the next step. The weights must not have changed in between (they do
    /// not unless you learned in between). `lag` is at most the configured `max_lag`.
    pub fn learn_errors(&mut self, errors: &[f64], lag: usize) -> Result<LearnOutcome> {
        self.learn_errors_inner(errors, lag, None)
    }

    /// As [`learn_errors`](Tth::learn_errors), with a growth test of your own instead of the
    /// configured one.
    pub fn learn_errors_with(
        &mut self,
        errors: &[f64],
        lag: usize,
        policy: &dyn GrowthPolicy,
    ) -> Result<LearnOutcome> {
        self.learn_errors_inner(errors, lag, Some(policy))
    }

    fn learn_errors_inner(
        &mut self,
        errors: &[f64],
        lag: usize,
        policy: Option<&dyn GrowthPolicy>,
    ) -> Result<LearnOutcome> {
        check_len("errors", errors, self.outputs())?;
        check_finite("errors", errors)?;
        self.delta.fill(0.0);
        for (&row, &e) in self.output_rows.iter().zip(errors) {
            self.delta[row as usize] = e;
        }
        self.learn_from_output_deltas(lag, policy)
    }

    /// The rule itself, once `delta` holds the output errors (zero elsewhere).
    fn learn_from_output_deltas(
        &mut self,
        lag: usize,
        policy: Option<&dyn GrowthPolicy>,
    ) -> Result<LearnOutcome> {
        if lag > self.config.max_lag {
            return Err(TthError::LagTooLarge {
                lag,
                max: self.config.max_lag,
            });
        }
        // Bottom-up: a high-level unit's error is the raw change of the weight it modifies,
        // and that weight's unit was created (so handled) before it.
        for d in &mut self.delta {
            *d = flushed(*d);
        }
        // The delay in steps of the hierarchy's clock (`lag` itself unless the clock holds on
        // repeated inputs).
        let delayed = lag > 0;
        let lag = self.clock.age(self.config.clock, lag);
        for md in &self.modifiers {
            let to = md.to as usize;
            let age = lag + self.nodes[to].height as usize;
            let x = self.history.at(self.history.slot(age), md.from as usize);
            self.delta[md.row as usize] = flushed(x * self.delta[to]);
        }
        let width = self.history.width();
        for (offset, node) in self.source_slot.iter_mut().zip(&self.nodes) {
            *offset = self.history.slot(lag + node.height as usize) * width;
        }
        // Normalised and bounded steps both scale each output's step by its gradient.
        let scaled = self.config.step_size != StepSize::Fixed;
        if scaled {
            self.set_step_scales(delayed, lag);
        }
        let statistics = self.config.growth.statistics;
        let finite = if scaled {
            self.update_weights::<true>(statistics)
        } else {
            self.update_weights::<false>(statistics)
        };
        self.finish_learn(finite, policy)
    }

    /// What every learn step does once the weights have moved (per stream or batched): counts
    /// it, sweeps tiny statistics now and then, reports divergence, and runs the growth test.
    pub(crate) fn finish_learn(
        &mut self,
        finite: bool,
        policy: Option<&dyn GrowthPolicy>,
    ) -> Result<LearnOutcome> {
        self.learn_steps += 1;
        if self.learn_steps.is_multiple_of(FLUSH_EVERY) {
            for stats in [&mut self.mean, &mut self.mabs] {
                for j in 0..stats.ncols() {
                    for v in stats.col_mut(j) {
                        *v = flushed(*v);
                    }
                }
            }
        }
        if !finite {
            return Err(TthError::Diverged {
                step: self.learn_steps,
            });
        }
        let rule = self.config.growth.rule;
        match policy {
            Some(p) => Ok(self.grow(p)),
            None if rule == GrowthRule::Never => Ok(LearnOutcome::default()),
            None => Ok(self.grow(&rule)),
        }
    }

    /// `w += eta * dw` for every weight (into the pending changes when deferring), and the
    /// growth statistics of `dw`; with `NORMALISED` (normalised, bounded or stable steps) each unit's
    /// `eta` is its step scale.
    /// Returns whether every weight is still finite.
    fn update_weights<const NORMALISED: bool>(&mut self, statistics: StatisticsMode) -> bool {
        let eta = self.config.learning_rate;
        let sigma = self.config.growth.sigma;
        let keep = 1.0 - sigma;
        let every_step = statistics == StatisticsMode::EveryStep;
        let on_change = statistics == StatisticsMode::OnChange;
        let inputs = self.history.data();
        let mut finite = true;
        for j in 0..self.weights.ncols() {
            let mean = self.mean.col_mut(j);
            let mabs = self.mabs.col_mut(j);
            let target = match &mut self.pending {
                Some(p) => p.col_mut(j),
                None => self.weights.col_mut(j),
            };
            let rows = mean
                .iter_mut()
                .zip(mabs.iter_mut())
                .zip(target.iter_mut())
                .zip(self.source_slot.iter().zip(&self.delta));
            for (r, (((m, a), w), (&offset, &d))) in rows.enumerate() {
                let x = inputs[offset + j];
                let dw = x * d;
                // Straight-line code in the every-step case, so the loop stays branch-free.
                if every_step || (x != 0.0 && (d != 0.0 || !on_change)) {
                    *m = sigma * dw + keep * *m;
                    *a = sigma * dw.abs() + keep * *a;
                }
                let eta = if NORMALISED { self.step_scale[r] } else { eta };
                *w += eta * dw;
                finite &= w.is_finite();
            }
        }
        finite
    }

    /// Each unit's step with normalised steps, `eta / max(1, G)`, or with bounded steps,
    /// `min(eta, 1 / G)` (the effective step `eta * G` held at 1 at most), where `G` is the
    /// squared length of the gradient of the unit's output with respect to every weight of
    /// that output's tree. A unit's delta is its output's error times the product of the link
    /// inputs on its way down, so `G * e^2` is the sum over the tree of `delta^2 |I|^2`, with
    /// `I` the input vector the unit's weights see; the sums gather up the tree, the scales
    /// come back down it (a unit is always created after the unit it feeds).
    fn set_step_scales(&mut self, delayed: bool, lag: usize) {
        let eta = self.config.learning_rate;
        let inputs = self.history.data();
        let width = self.history.width();
        for ((g, &d), &offset) in self
            .step_scale
            .iter_mut()
            .zip(&self.delta)
            .zip(&self.source_slot)
        {
            let norm: f64 = inputs[offset..offset + width].iter().map(|x| x * x).sum();
            *g = d * d * norm;
        }
        for md in self.modifiers.iter().rev() {
            self.step_scale[md.to as usize] += self.step_scale[md.row as usize];
        }
        for k in 0..self.output_rows.len() {
            let row = self.output_rows[k] as usize;
            let (d, total) = (self.delta[row], self.step_scale[row]);
            let length = if d == 0.0 { 0.0 } else { total / (d * d) };
            self.step_scale[row] = match self.config.step_size {
                StepSize::Bounded if eta * length > 1.0 => 1.0 / length,
                StepSize::Normalised if length > 1.0 => eta / length,
                StepSize::Stable if eta * length > 1.0 => {
                    let coupled = delayed && self.coupling(row, lag) != 0.0;
                    if coupled || eta * length >= 2.0 {
                        1.0 / length
                    } else {
                        eta
                    }
                }
                _ => eta,
            };
        }
        for md in &self.modifiers {
            self.step_scale[md.row as usize] = self.step_scale[md.to as usize];
        }
    }

    /// The inner product of output `row`'s gradient at the step being learned (`lag` steps
    /// ago, scaled by its error: the deltas) with its gradient at the newest step: how far the
    /// update moves the output's value at the newest step, over `eta`. A unit's gradient at a
    /// step is the input its weights saw (`height` steps before) times the product of the link
    /// inputs on its way down to the output; the newest step's product is walked down here (a
    /// few units deep, and only for an output whose step would pass `k = 1`).
    pub(crate) fn coupling(&self, row: usize, lag: usize) -> f64 {
        let width = self.history.width();
        let mut sum = 0.0;
        for r in 0..self.nodes.len() {
            if self.delta[r] == 0.0 {
                continue;
            }
            let (mut down, mut at) = (1.0, r);
            while let crate::unit::NodeKind::HighLevel { link } = self.nodes[at].kind {
                let to = link.to.0 as usize;
                let age = self.nodes[to].height as usize;
                down *= self
                    .history
                    .at(self.history.slot(age), link.from.0 as usize);
                at = to;
            }
            if at != row || down == 0.0 {
                continue;
            }
            let height = self.nodes[r].height as usize;
            let (then, now) = (self.history.slot(lag + height), self.history.slot(height));
            let data = self.history.data();
            let overlap: f64 = (0..width)
                .map(|j| data[then * width + j] * data[now * width + j])
                .sum();
            sum += self.delta[r] * down * overlap;
        }
        sum
    }

    /// Adds a unit on the weight of each unit that wants one most (or on every weight that
    /// wants one, by [`UnitsPerStep`]), if caps allow.
    fn grow<P: GrowthPolicy + ?Sized>(&mut self, policy: &P) -> LearnOutcome {
        let mut outcome = LearnOutcome::default();
        let width = self.input_width();
        let rows = self.nodes.len();
        let every_weight = self.config.growth.units_per_step == UnitsPerStep::EveryWeight;
        for r in 0..rows {
            let mut best: Option<(usize, f64)> = None;
            let mut created_here = false;
            for j in 0..width {
                if self.modifier_of[r * width + j] != NO_UNIT {
                    continue;
                }
                let Some(s) = policy.score(self.mean.get(r, j), self.mabs.get(r, j)) else {
                    continue;
                };
                if every_weight {
                    created_here |= self.try_add_unit(r, j, &mut outcome);
                } else if best.is_none_or(|(_, b)| s > b) {
                    best = Some((j, s));
                }
            }
            if let Some((j, _)) = best {
                created_here |= self.try_add_unit(r, j, &mut outcome);
            }
            if created_here && self.config.growth.reset_on_creation {
                for c in 0..width {
                    *self.mean.get_mut(r, c) = 1.0;
                    *self.mabs.get_mut(r, c) = 0.0;
                }
            }
        }
        outcome
    }

    /// Adds a unit on the weight into row `r` from input `j` unless a cap refuses it; says
    /// whether it was added.
    fn try_add_unit(&mut self, r: usize, j: usize, outcome: &mut LearnOutcome) -> bool {
        let height = self.nodes[r].height + 1;
        let growth = &self.config.growth;
        let over_units = growth
            .max_units
            .is_some_and(|cap| self.modifiers.len() >= cap);
        let over_height = growth.max_height.is_some_and(|cap| height as usize > cap);
        if over_units || over_height {
            outcome.refused += 1;
            self.refused_growth += 1;
            return false;
        }
        let link = Link {
            to: NodeId(r as u32),
            from: InputId(j as u32),
        };
        let node = self.insert_unit(link, height);
        self.growth_log.push(GrowthEvent {
            learn_step: self.learn_steps,
            node,
            link,
            height,
        });
        outcome.created += 1;
        true
    }

    /// From now on, collect weight changes instead of applying them (Ring's per-sequence
    /// updates: the weights stay frozen while a sequence is presented).
    pub fn defer_updates(&mut self) {
        if self.pending.is_none() {
            self.pending = Some(Matrix::zeros(self.nodes.len(), self.input_width()));
        }
    }

    /// Applies the collected changes, scaled by `scale` (1 for the sum, `1/steps` for the
    /// average), and keeps deferring. Errors if a weight becomes non-finite.
    pub fn apply_deferred(&mut self, scale: f64) -> Result<()> {
        let Some(p) = &mut self.pending else {
            return Ok(());
        };
        let mut finite = true;
        for j in 0..p.ncols() {
            for (w, d) in self.weights.col_mut(j).iter_mut().zip(p.col_mut(j)) {
                *w += scale * *d;
                *d = 0.0;
                finite &= w.is_finite();
            }
        }
        if finite {
            Ok(())
        } else {
            Err(TthError::Diverged {
                step: self.learn_steps,
            })
        }
    }

    /// Applies what was collected and goes back to changing weights at every learn step.
    pub fn learn_online(&mut self) -> Result<()> {
        let result = self.apply_deferred(1.0);
        self.pending = None;
        result
    }

    /// Whether weight changes are being collected rather than applied.
    pub fn is_deferring(&self) -> bool {
        self.pending.is_some()
    }
}
