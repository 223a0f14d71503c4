//! `tth fit`'s work: the network from a configuration or a checkpoint, trained on the data,
//! pruned if asked, with the whole run kept so that it can be saved and continued.

use crate::ckptfile::load_checkpoint;
use crate::error::RunError;
use crate::fsio::read_input;
use crate::progress::Progress;
use serde::Serialize;
use std::path::{Path, PathBuf};
use tth_core::prune::replay_of;
use tth_core::{
    Checkpoint, Dataset, PruneReport, PruneRule, StreamMode, SupervisedTrainer, TrainReport,
    TrainState, TrainerConfig, Tth, TthError, UpdateMode,
};
use tth_input::Limits;

/// A training run to make: the data, where it starts (a configuration file, the default
/// network, or a checkpoint to continue), the trainer's settings that override the
/// checkpoint's, pruning, and the limits the files are read under.
#[derive(Debug, Clone)]
pub struct FitRequest {
    pub data: PathBuf,
    /// The most epochs to run (on a resumed run: the most to add).
    pub epochs: u64,
    pub config: Option<PathBuf>,
    pub resume: Option<PathBuf>,
    pub tolerance: Option<f64>,
    pub stream: Option<StreamMode>,
    pub update: Option<UpdateMode>,
    /// Remove the high-level units that move no output by more than this after training.
    pub prune: Option<f64>,
    /// The outcome is to be shown with the paper's sensations and actions: the run refuses a
    /// network that has not four inputs and four outputs.
    pub paper_names: bool,
    pub limits: Limits,
}

/// What `--prune` did, and the network's behaviour on the data before and after.
#[derive(Debug, Serialize)]
pub struct Pruning {
    #[serde(flatten)]
    pub report: PruneReport,
    pub wrong_steps_before: usize,
    pub wrong_steps_after: usize,
    pub sse_before: f64,
    pub sse_after: f64,
}

/// A finished training run: the data, the trained (and perhaps pruned) network, the trainer
/// that trained it and its state, and the report.
#[derive(Debug)]
pub struct FitOutcome {
    pub data: Dataset,
    /// The whole run as `--save` writes it.
    pub checkpoint: Checkpoint,
    pub report: TrainReport,
    pub pruned: Option<Pruning>,
}

impl FitOutcome {
    pub fn net(&self) -> &Tth {
        &self.checkpoint.network
    }
}

/// Loads the data and the starting network, trains it and prunes it; `progress` hears of
/// every epoch.
pub fn run_fit(
    request: &FitRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<FitOutcome, RunError> {
    let limits = &request.limits;
    let data = load_dataset(&request.data, limits)?;
    let mut start = match &request.resume {
        Some(path) => resumed(path, &request.data, &data, limits)?,
        None => fresh(request.config.as_deref(), &data, limits)?,
    };
    let net = &start.network;
    if request.paper_names && (net.inputs() != 4 || net.outputs() != 4) {
        return Err(RunError::BadInput(format!(
            "--paper-names needs 4 inputs and 4 outputs; the network has {} and {}",
            net.inputs(),
            net.outputs()
        )));
    }
    let trainer = SupervisedTrainer::new(trainer_config(request, &start.trainer));
    let total = start.train_state.epochs + request.epochs;
    let shown = request.data.display();
    let mut report = trainer
        .train(&mut start.network, &data, &mut start.train_state, |e| {
            progress(Progress::new(e.epoch, total, "training"))
        })
        .map_err(|e| match e.error {
            TthError::Diverged { .. } | TthError::Divergence { .. } => {
                RunError::Failure(format!("{shown}: {e}"))
            }
            other => RunError::BadInput(format!("{shown}: {other}")),
        })?;
    let pruned = match request.prune {
        Some(tolerance) => Some(prune(
            &mut start.network,
            &trainer,
            &data,
            tolerance,
            &mut report,
        )?),
        None => None,
    };
    start.trainer = trainer.config;
    Ok(FitOutcome {
        data,
        checkpoint: start,
        report,
        pruned,
    })
}

/// The checkpoint's trainer settings with those the flags give instead.
fn trainer_config(request: &FitRequest, saved: &TrainerConfig) -> TrainerConfig {
    TrainerConfig {
        max_epochs: request.epochs,
        tolerance: request.tolerance.unwrap_or(saved.tolerance),
        stream: request.stream.unwrap_or(saved.stream),
        update: request.update.unwrap_or(saved.update),
        stop_when_converged: true,
    }
}

/// Reads and checks a data file.
pub fn load_dataset(path: &Path, limits: &Limits) -> Result<Dataset, RunError> {
    let bytes = read_input(path, limits.max_file_bytes)?;
    tth_core::input::data::load(&path.display().to_string(), &bytes, limits)
        .map_err(|e| RunError::BadInput(e.to_string()))
}

/// A new run: the network of the configuration file (or the default one) for the data.
fn fresh(config: Option<&Path>, data: &Dataset, limits: &Limits) -> Result<Checkpoint, RunError> {
    let file = match config {
        Some(path) => Some((
            path.display().to_string(),
            read_input(path, limits.max_file_bytes)?,
        )),
        None => None,
    };
    let config = tth_core::input::config::load(
        file.as_ref()
            .map(|(name, bytes)| (name.as_str(), bytes.as_slice())),
        limits,
        (data.inputs, data.outputs),
    )
    .map_err(|e| RunError::BadInput(e.to_string()))?;
    let network = config
        .build()
        .map_err(|e| RunError::BadInput(e.to_string()))?;
    Ok(Checkpoint {
        network,
        trainer: TrainerConfig::default(),
        train_state: TrainState::default(),
        rngs: Vec::new(),
    })
}

/// The run saved in `path`, checked against the data it is to continue on; the unit cap of
/// this run applies from here on.
fn resumed(
    path: &Path,
    data_path: &Path,
    data: &Dataset,
    limits: &Limits,
) -> Result<Checkpoint, RunError> {
    let mut checkpoint = load_checkpoint(path, limits)?;
    let growth = limits.cap_growth(checkpoint.network.config().growth.clone());
    checkpoint
        .network
        .set_growth(growth)
        .map_err(|e| RunError::BadInput(format!("{}: {e}", path.display())))?;
    tth_core::input::data::check_fits(
        &data_path.display().to_string(),
        data,
        &path.display().to_string(),
        &checkpoint.network,
    )
    .map_err(|e| RunError::BadInput(e.to_string()))?;
    Ok(checkpoint)
}

/// Prunes on the data's inputs and re-judges the pruned network, so that the report's
/// outputs and verdict are those of the network that is saved and exported.
fn prune(
    net: &mut Tth,
    trainer: &SupervisedTrainer,
    data: &Dataset,
    tolerance: f64,
    report: &mut TrainReport,
) -> Result<Pruning, RunError> {
    let rule = PruneRule::OutputEffect { tolerance };
    let pruned = net
        .prune(&rule, &replay_of(data))
        .map_err(|e| RunError::Failure(format!("pruning failed: {e}")))?;
    let before = std::mem::replace(
        &mut report.final_evaluation,
        trainer
            .evaluate(net, data)
            .map_err(|e| RunError::Failure(e.to_string()))?,
    );
    report.converged = report.final_evaluation.converged;
    report.high_level_units = net.high_level_units();
    report.max_height = net.max_height();
    Ok(Pruning {
        report: pruned,
        wrong_steps_before: before.wrong_steps,
        wrong_steps_after: report.final_evaluation.wrong_steps,
        sse_before: before.sse,
        sse_after: report.final_evaluation.sse,
    })
}
