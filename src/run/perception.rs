//! `tth perception`'s work: the learner's senses (light classifier, distance estimator, turn
//! detector) trained on simulated readings from generated mazes, with the simulator's noise
//! as the robot will meet it. The senses built into `tth sim` and `tth paper` are these with
//! seed 1 (`data/perception/ksim-seed1.json`).

use crate::error::RunError;
use crate::progress::Progress;
use tth_khepera::SimConfig;
use tth_khepera::senses::SavedSenses;
use tth_khepera::training::train_saved;

/// The senses to train: the seed of the training data and of the networks' initial weights.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PerceptionRequest {
    pub seed: u64,
}

/// Trains the senses and scores them on held-out data; `progress` hears of the start and the
/// end (the training is one step). No request is refused today: the `Result` is the runs'
/// common form.
pub fn run_perception(
    request: &PerceptionRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<SavedSenses, RunError> {
    progress(Progress::new(0, 1, "training the senses"));
    let saved = train_saved(request.seed, &SimConfig::with_noise(true));
    progress(Progress::new(1, 1, "trained"));
    Ok(saved)
}
