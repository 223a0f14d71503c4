//! Supervised training over sequences: epochs of presentations, a convergence test after each,
//! and a report of what happened. The trainer holds no network state; what it must remember
//! between calls (epochs done, when units were made) lives in a [`TrainState`] the caller owns,
//! so a run can be checkpointed and resumed.

use crate::data::Dataset;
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
    pub stream: StreamMode,
    pub update: UpdateMode,
    /// Stop at the first epoch after which the data is learned.
    pub stop_when_converged: bool,
}

impl Default for TrainerConfig {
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
    pub high_level_units: usize,
    pub max_height: usize,
}

/// A unit created during training, with the epoch that created it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CreatedUnit {
    pub epoch: u64,
    pub event: GrowthEvent,
}

/// What a training run has done so far: everything needed to continue it exactly.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TrainState {
    pub epochs: u64,
    /// The first epoch after which the data was learned, if any.
    pub converged_at: Option<u64>,
    pub history: Vec<EpochRecord>,
    pub created: Vec<CreatedUnit>,
}

/// The network's behaviour on a dataset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// Every targeted step right: the largest output is the target's largest, and every output
    /// within the tolerance.
    pub converged: bool,
    pub sse: f64,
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
    pub converged: bool,
    pub converged_at: Option<u64>,
    pub high_level_units: usize,
    pub max_height: usize,
    pub created: Vec<CreatedUnit>,
    /// Unit creations a cap refused (over the network's life).
    pub refused_growth: u64,
    pub final_evaluation: Evaluation,
}

/// Trains a network on sequences.
#[derive(Debug, Clone, Default)]
pub struct SupervisedTrainer {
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
    pub fn new(config: TrainerConfig) -> Self {
        SupervisedTrainer { config }
    }

    /// Runs the network over `data` without learning (on a copy) and judges it. Outputs
    /// beyond the divergence bound are an error naming the sequence and step.
    pub fn evaluate(&self, net: &Tth, data: &Dataset) -> Result<Evaluation> {
        self.evaluate_in(net, data, None)
    }

    fn evaluate_in(&self, net: &Tth, data: &Dataset, epoch: Option<u64>) -> Result<Evaluation> {
        let bound = divergence_bound(data);
        let mut net = net.clone();
        net.reset();
        let mut eval = Evaluation {
            converged: true,
            sse: 0.0,
            wrong_steps: 0,
            outputs: Vec::with_capacity(data.sequences.len()),
        };
        for (s, seq) in data.sequences.iter().enumerate() {
            if self.config.stream == StreamMode::ResetPerSequence {
                net.reset();
            }
            let mut outs = Vec::with_capacity(seq.len());
            for (t, step) in seq.iter().enumerate() {
                let out = net.step(&step.input)?;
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
    pub fn train(
        &self,
        net: &mut Tth,
        data: &Dataset,
        state: &mut TrainState,
        mut on_epoch: impl FnMut(&EpochRecord),
    ) -> Result<TrainReport> {
        data.validate()?;
        let bound = divergence_bound(data);
        let start = state.epochs;
        let stop = self.config.stop_when_converged;
        let deferred = self.config.update != UpdateMode::Online;
        while state.epochs - start < self.config.max_epochs
            && !(stop && state.converged_at.is_some())
        {
            let epoch = state.epochs + 1;
            let units_before = net.growth_log().len();
            if deferred {
                net.defer_updates();
            }
            net.reset();
            let mut training_sse = 0.0;
            for (s, seq) in data.sequences.iter().enumerate() {
                if self.config.stream == StreamMode::ResetPerSequence {
                    net.reset();
                }
                let mut learned = 0usize;
                for (t, step) in seq.iter().enumerate() {
                    let at = || place(Some(epoch), s, t);
                    let out = net.step(&step.input)?;
                    check_bounded(out, step.target.as_deref(), bound, at)?;
                    if let Some(target) = &step.target {
                        training_sse += out
                            .iter()
                            .zip(target)
                            .map(|(o, t)| (t - o).powi(2))
                            .sum::<f64>();
                        net.learn_targets(target).map_err(|e| locate(e, at))?;
                        learned += 1;
                    }
                }
                let at = || place(Some(epoch), s, seq.len().saturating_sub(1));
                match self.config.update {
                    UpdateMode::Online => {}
                    UpdateMode::PerSequence => {
                        net.apply_deferred(1.0).map_err(|e| locate(e, at))?
                    }
                    UpdateMode::PerSequenceMean => net
                        .apply_deferred(1.0 / learned.max(1) as f64)
                        .map_err(|e| locate(e, at))?,
                }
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
        let final_evaluation = self.evaluate(net, data)?;
        Ok(TrainReport {
            epochs: state.epochs,
            epochs_this_call: state.epochs - start,
            converged: final_evaluation.converged,
            converged_at: state.converged_at,
            high_level_units: net.high_level_units(),
            max_height: net.max_height(),
            created: state.created.clone(),
            refused_growth: net.refused_growth(),
            final_evaluation,
        })
    }
}
