//! Supervised training over sequences: epochs of presentations, a convergence test after each,
//! and a report of what happened. The trainer holds no network state; what it must remember
//! between calls (epochs done, when units were made) lives in a [`TrainState`] the caller owns,
//! so a run can be checkpointed and resumed.

use crate::data::{Dataset, Step};
use crate::error::{Result, TthError};
use crate::growth::GrowthEvent;
use crate::network::Tth;
use serde::{Deserialize, Serialize};

/// Whether activations are reset between sequences.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StreamMode {
    /// Each sequence starts from reset activations (the `tth fit` data format's meaning).
    ResetPerSequence,
    /// The sequences of an epoch form one stream: reset only at the start of each epoch.
    Continuous,
}

/// When weight changes are applied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UpdateMode {
    /// After every step (the paper's and Ring's Reber protocol).
    Online,
    /// Summed over a sequence and applied at its end, the weights frozen meanwhile.
    PerSequence,
    /// Averaged over a sequence's learn steps and applied at its end.
    PerSequenceMean,
}

/// How to train.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrainerConfig {
    /// The most epochs one call to `train` runs.
    pub max_epochs: u64,
    /// Convergence: every targeted output within this distance of its target.
    pub tolerance: f64,
    /// Whether activations are reset between sequences.
    pub stream: StreamMode,
    /// When weight changes are applied ([`crate::Preset::trainer`] gives the one a preset
    /// needs).
    pub update: UpdateMode,
    /// Stop at the first epoch after which the data is learned.
    pub stop_when_converged: bool,
}

impl Default for TrainerConfig {
    /// At most 100 epochs, tolerance 0.1, a reset before each sequence, online updates, stop
    /// at convergence.
    fn default() -> Self {
        TrainerConfig {
            max_epochs: 100,
            tolerance: 0.1,
            stream: StreamMode::ResetPerSequence,
            update: UpdateMode::Online,
            stop_when_converged: true,
        }
    }
}

impl TrainerConfig {
    /// Checks the parameters' ranges: a positive finite tolerance (a NaN one never converges
    /// and a non-finite one converges on anything) and at most
    /// [`TthConfig::MAX_COUNT`](crate::TthConfig::MAX_COUNT) epochs.
    pub fn validate(&self) -> Result<()> {
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(TthError::InvalidConfig {
                field: "tolerance".into(),
                reason: format!("must be a positive number, got {}", self.tolerance),
            });
        }
        if self.max_epochs > crate::TthConfig::MAX_COUNT {
            return Err(TthError::InvalidConfig {
                field: "max_epochs".into(),
                reason: format!(
                    "must be at most {}, got {}",
                    crate::TthConfig::MAX_COUNT,
                    self.max_epochs
                ),
            });
        }
        Ok(())
    }
}

/// One epoch, as recorded.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpochRecord {
    /// 1-based epoch number over the whole run.
    pub epoch: u64,
    /// Sum of squared errors over the targeted steps during the epoch's presentation.
    pub training_sse: f64,
    /// Sum of squared errors of the network after the epoch.
    pub sse: f64,
    /// Targeted steps the network gets wrong after the epoch.
    pub wrong_steps: usize,
    /// High-level units after the epoch.
    pub high_level_units: usize,
    /// The greatest unit height after the epoch.
    pub max_height: usize,
}

/// A unit created during training, with the epoch that created it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CreatedUnit {
    /// The 1-based epoch that created it.
    pub epoch: u64,
    /// The unit and the weight it modifies.
    pub event: GrowthEvent,
}

/// What a training run has done so far: everything needed to continue it exactly.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TrainState {
    /// Epochs run so far.
    pub epochs: u64,
    /// The first epoch after which the data was learned, if any.
    pub converged_at: Option<u64>,
    /// Every epoch's record, in order.
    pub history: Vec<EpochRecord>,
    /// Every unit created, with its epoch.
    pub created: Vec<CreatedUnit>,
}

/// The network's behaviour on a dataset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// Every targeted step right: the largest output is the target's largest, and every output
    /// within the tolerance.
    pub converged: bool,
    /// Sum of squared errors over the targeted steps.
    pub sse: f64,
    /// Targeted steps the network gets wrong.
    pub wrong_steps: usize,
    /// The outputs of every step of every sequence.
    pub outputs: Vec<Vec<Vec<f64>>>,
}

/// The summary of a training run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainReport {
    /// Epochs run over the whole run (all calls).
    pub epochs: u64,
    /// Epochs run by this call.
    pub epochs_this_call: u64,
    /// The network gets every targeted step right at the end.
    pub converged: bool,
    /// The first epoch after which the data was learned, if any.
    pub converged_at: Option<u64>,
    /// High-level units at the end.
    pub high_level_units: usize,
    /// The greatest unit height at the end.
    pub max_height: usize,
    /// Every unit created over the run, with its epoch.
    pub created: Vec<CreatedUnit>,
    /// Unit creations a cap refused (over the network's life).
    pub refused_growth: u64,
    /// The network's behaviour on the data at the end (after a failure: as the failure left
    /// it; empty outputs if even that could not be run).
    pub final_evaluation: Evaluation,
}

/// Training stopped by an error: what went wrong, where, and the report of the run up to
/// there (the epochs before the failing one are in it and in the caller's [`TrainState`]).
/// The network is left as the failure found it.
///
/// It displays as its error, which names the place itself (a divergence its epoch, sequence
/// and step, counted from 1; bad data its sequence and step); the fields give the place to
/// programs. Converts into the [`TthError`] alone, so `?` works in functions returning
/// `TthError`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{error}")]
pub struct TrainFailure {
    /// The engine's error (a [`TthError::Divergence`], mostly).
    pub error: TthError,
    /// The epoch that failed, counted from 1 (0: the data was refused before the first).
    pub epoch: u64,
    /// The index of the sequence being presented in `data.sequences`.
    pub sequence: usize,
    /// The index of the step within it (the sequence's last step for a deferred update
    /// applied at its end).
    pub step: usize,
    /// The run's report up to the failure.
    pub report: Box<TrainReport>,
}

impl From<TrainFailure> for TthError {
    fn from(failure: TrainFailure) -> Self {
        failure.error
    }
}

/// Where training is, for [`TrainFailure`].
#[derive(Debug, Clone, Copy, Default)]
struct Position {
    epoch: u64,
    sequence: usize,
    step: usize,
}

/// Trains a network on sequences.
#[derive(Debug, Clone, Default)]
pub struct SupervisedTrainer {
    /// How to train.
    pub config: TrainerConfig,
}

/// Whether `output` is right for `target`.
pub fn step_correct(output: &[f64], target: &[f64], tolerance: f64) -> bool {
    let argmax = |v: &[f64]| {
        v.iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |best, (i, &x)| {
                if x > best.1 { (i, x) } else { best }
            })
    };
    let (o_max, _) = argmax(output);
    let (_, t_max) = argmax(target);
    target[o_max] == t_max
        && output
            .iter()
            .zip(target)
            .all(|(o, t)| (o - t).abs() <= tolerance)
}

/// How far outputs may stray before a run counts as diverged: this many times the largest
/// target magnitude (at least 1). A run that learns stays within a few times its targets; one
/// that diverges passes any such bound within a few steps on its way to infinity, so the
/// exact factor matters little, and it is far from any figure a sane run reaches.
pub const DIVERGENCE_FACTOR: f64 = 1e6;

/// The divergence bound for `data` (see [`DIVERGENCE_FACTOR`]).
pub fn divergence_bound(data: &Dataset) -> f64 {
    let largest = data
        .sequences
        .iter()
        .flatten()
        .filter_map(|s| s.target.as_deref())
        .flatten()
        .fold(1.0f64, |m, t| m.max(t.abs()));
    DIVERGENCE_FACTOR * largest
}

/// Where in a run a step is: `epoch` (None when evaluating a network without training it),
/// sequence and step counted from 0 and shown from 1.
fn place(epoch: Option<u64>, sequence: usize, step: usize) -> String {
    let epoch = epoch.map_or(String::new(), |e| format!("epoch {e}, "));
    format!("{epoch}sequence {}, step {}", sequence + 1, step + 1)
}

/// Refuses outputs that are non-finite, or beyond `bound` (from the target where there is
/// one, else from zero).
fn check_bounded(
    out: &[f64],
    target: Option<&[f64]>,
    bound: f64,
    at: impl Fn() -> String,
) -> Result<()> {
    for (i, &o) in out.iter().enumerate() {
        let t = target.map_or(0.0, |t| t[i]);
        if !(o - t).abs().is_finite() || (o - t).abs() > bound {
            let from = if target.is_some() {
                "its target"
            } else {
                "zero"
            };
            return Err(TthError::Divergence {
                at: at(),
                what: format!("output {} is {o:e}, more than {bound:e} from {from}", i + 1),
            });
        }
    }
    Ok(())
}

/// Adds the place to an error of the learning rule that has none.
fn locate(e: TthError, at: impl Fn() -> String) -> TthError {
    match e {
        TthError::Diverged { step } => TthError::Divergence {
            at: at(),
            what: format!(
                "a weight became non-finite at learn step {step} (lower the learning rate)"
            ),
        },
        other => other,
    }
}

impl SupervisedTrainer {
    /// A trainer with `config`.
    pub fn new(config: TrainerConfig) -> Self {
        SupervisedTrainer { config }
    }

    /// Runs the network over `data` without learning (on a [`ForwardState`](crate::ForwardState)
    /// of its own, so the network is untouched) and judges it. Outputs beyond the divergence
    /// bound are an error naming the sequence and step.
    pub fn evaluate(&self, net: &Tth, data: &Dataset) -> Result<Evaluation> {
        self.evaluate_in(net, data, None)
    }

    fn evaluate_in(&self, net: &Tth, data: &Dataset, epoch: Option<u64>) -> Result<Evaluation> {
        let bound = divergence_bound(data);
        let mut run = net.forward_state();
        let mut eval = Evaluation {
            converged: true,
            sse: 0.0,
            wrong_steps: 0,
            outputs: Vec::with_capacity(data.sequences.len()),
        };
        for (s, seq) in data.sequences.iter().enumerate() {
            if self.config.stream == StreamMode::ResetPerSequence {
                run.reset();
            }
            let mut outs = Vec::with_capacity(seq.len());
            for (t, step) in seq.iter().enumerate() {
                let out = net.step_forward(&mut run, &step.input)?;
                check_bounded(out, step.target.as_deref(), bound, || place(epoch, s, t))?;
                if let Some(target) = &step.target {
                    eval.sse += out
                        .iter()
                        .zip(target)
                        .map(|(o, t)| (t - o).powi(2))
                        .sum::<f64>();
                    if !step_correct(out, target, self.config.tolerance) {
                        eval.converged = false;
                        eval.wrong_steps += 1;
                    }
                }
                outs.push(out.to_vec());
            }
            eval.outputs.push(outs);
        }
        Ok(eval)
    }

    /// Trains for up to `max_epochs` more epochs (none if `state` says the data is already
    /// learned and the trainer stops at convergence). `on_epoch` sees each epoch's record.
    ///
    /// Invalid data is refused before anything changes (a [`TthError::Data`] naming the
    /// sequence and step, in a `TrainFailure` of epoch 0). A failure during training (a
    /// diverging learning rate) comes with where it happened and the report so far.
    pub fn train(
        &self,
        net: &mut Tth,
        data: &Dataset,
        state: &mut TrainState,
        on_epoch: impl FnMut(&EpochRecord),
    ) -> std::result::Result<TrainReport, TrainFailure> {
        let start = state.epochs;
        let mut at = Position::default();
        let result = data
            .validate()
            .and_then(|()| self.run_epochs(net, data, state, on_epoch, &mut at));
        let evaluation = self.evaluate(net, data);
        let report = |final_evaluation: Evaluation| TrainReport {
            epochs: state.epochs,
            epochs_this_call: state.epochs - start,
            converged: final_evaluation.converged,
            converged_at: state.converged_at,
            high_level_units: net.high_level_units(),
            max_height: net.max_height(),
            created: state.created.clone(),
            refused_growth: net.refused_growth(),
            final_evaluation,
        };
        let (error, evaluation) = match (result, evaluation) {
            (Ok(()), Ok(evaluation)) => return Ok(report(evaluation)),
            (Err(error), evaluation) => (error, evaluation.ok()),
            (Ok(()), Err(error)) => (error, None),
        };
        let evaluation = evaluation.unwrap_or_else(|| Evaluation {
            converged: false,
            sse: f64::NAN,
            wrong_steps: data.steps(),
            outputs: Vec::new(),
        });
        Err(TrainFailure {
            error,
            epoch: at.epoch,
            sequence: at.sequence,
            step: at.step,
            report: Box::new(report(evaluation)),
        })
    }

    /// The epochs of [`train`](SupervisedTrainer::train), keeping `at` on the step presented.
    fn run_epochs(
        &self,
        net: &mut Tth,
        data: &Dataset,
        state: &mut TrainState,
        mut on_epoch: impl FnMut(&EpochRecord),
        at: &mut Position,
    ) -> Result<()> {
        let bound = divergence_bound(data);
        let start = state.epochs;
        let stop = self.config.stop_when_converged;
        let deferred = self.config.update != UpdateMode::Online;
        while state.epochs - start < self.config.max_epochs
            && !(stop && state.converged_at.is_some())
        {
            let epoch = state.epochs + 1;
            at.epoch = epoch;
            let units_before = net.growth_log().len();
            if deferred {
                net.defer_updates();
            }
            net.reset();
            let mut training_sse = 0.0;
            for (s, seq) in data.sequences.iter().enumerate() {
                at.sequence = s;
                self.train_sequence(net, seq, (epoch, s), bound, at, &mut training_sse)?;
            }
            if deferred {
                net.learn_online()?;
            }
            state.epochs = epoch;
            for event in &net.growth_log()[units_before..] {
                state.created.push(CreatedUnit {
                    epoch,
                    event: event.clone(),
                });
            }
            let eval = self.evaluate_in(net, data, Some(epoch))?;
            if eval.converged && state.converged_at.is_none() {
                state.converged_at = Some(epoch);
            }
            let record = EpochRecord {
                epoch,
                training_sse,
                sse: eval.sse,
                wrong_steps: eval.wrong_steps,
                high_level_units: net.high_level_units(),
                max_height: net.max_height(),
            };
            on_epoch(&record);
            state.history.push(record);
        }
        Ok(())
    }

    /// One epoch's presentation of sequence `s` (`at` follows the step), its squared errors
    /// added to `training_sse` step by step, and its deferred changes applied as the update
    /// mode says.
    fn train_sequence(
        &self,
        net: &mut Tth,
        seq: &[Step],
        (epoch, s): (u64, usize),
        bound: f64,
        at: &mut Position,
        training_sse: &mut f64,
    ) -> Result<()> {
        if self.config.stream == StreamMode::ResetPerSequence {
            net.reset();
        }
        let mut learned = 0usize;
        for (t, step) in seq.iter().enumerate() {
            at.step = t;
            let here = || place(Some(epoch), s, t);
            let out = net.step(&step.input)?;
            check_bounded(out, step.target.as_deref(), bound, here)?;
            if let Some(target) = &step.target {
                *training_sse += out
                    .iter()
                    .zip(target)
                    .map(|(o, t)| (t - o).powi(2))
                    .sum::<f64>();
                net.learn_targets(target).map_err(|e| locate(e, here))?;
                learned += 1;
            }
        }
        let here = || place(Some(epoch), s, seq.len().saturating_sub(1));
        match self.config.update {
            UpdateMode::Online => {}
            UpdateMode::PerSequence => net.apply_deferred(1.0).map_err(|e| locate(e, here))?,
            UpdateMode::PerSequenceMean => net
                .apply_deferred(1.0 / learned.max(1) as f64)
                .map_err(|e| locate(e, here))?,
        }
        Ok(())
    }
}
