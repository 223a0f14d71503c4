//! `tth predict`'s work: a saved network run over sequences (each from reset activations, or
//! as one stream if the model was trained so), its outputs judged as `tth fit` judges them
//! where the data has targets.

use crate::ckptfile::load_model;
use crate::error::RunError;
use crate::progress::Progress;
use crate::run::fit::load_dataset;
use std::path::PathBuf;
use tth_core::{Dataset, Evaluation, SupervisedTrainer, TrainerConfig};
use tth_input::Limits;

/// A model (a checkpoint of `tth fit --save`, or a network saved alone) to run over data,
/// judged with a tolerance (`None`: the model's own), the files read under the limits.
#[derive(Debug, Clone)]
pub struct PredictRequest {
    pub model: PathBuf,
    pub data: PathBuf,
    pub tolerance: Option<f64>,
    pub limits: Limits,
}

/// The outputs of every step, judged where the data has targets.
#[derive(Debug)]
pub struct PredictOutcome {
    pub data: Dataset,
    pub eval: Evaluation,
    /// The tolerance the outputs were judged with.
    pub tolerance: f64,
    pub high_level_units: usize,
}

impl PredictOutcome {
    /// The steps of the data that have a target (those the verdict counts).
    pub fn targeted_steps(&self) -> usize {
        self.data
            .sequences
            .iter()
            .flatten()
            .filter(|s| s.target.is_some())
            .count()
    }
}

/// Loads the model and the data (checked to fit each other) and runs one over the other;
/// `progress` hears of the start and the end.
pub fn run_predict(
    request: &PredictRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<PredictOutcome, RunError> {
    let limits = &request.limits;
    let (net, trainer) = load_model(&request.model, limits)?;
    let data = load_dataset(&request.data, limits)?;
    let (model, shown) = (request.model.display(), request.data.display());
    tth_core::input::data::check_fits(&shown.to_string(), &data, &model.to_string(), &net)
        .map_err(|e| RunError::BadInput(e.to_string()))?;
    let judge = SupervisedTrainer::new(TrainerConfig {
        tolerance: request.tolerance.unwrap_or(trainer.tolerance),
        ..trainer
    });
    progress(Progress::new(0, 1, "predicting"));
    let eval = judge.evaluate(&net, &data).map_err(|e| match e {
        tth_core::TthError::Divergence { .. } => {
            RunError::Failure(format!("{model} on {shown}: {e}"))
        }
        other => RunError::BadInput(format!("{shown}: {other}")),
    })?;
    progress(Progress::new(1, 1, "predicted"));
    Ok(PredictOutcome {
        data,
        eval,
        tolerance: judge.config.tolerance,
        high_level_units: net.high_level_units(),
    })
}
