//! Checkpoint files: the engine turns a run's state into bytes and back; this writes them
//! atomically (a crash mid-write keeps the previous checkpoint) and reads them with errors that
//! name the file. A refused file is never touched.

use crate::error::RunError;
use crate::fsio::{read_input, write_atomic};
use std::path::Path;
use tth_core::input::checkpoint;
use tth_core::{Checkpoint, TrainerConfig, Tth};
use tth_input::Limits;

/// Reads and checks a checkpoint, or says which file is wrong and how.
pub fn load_checkpoint(path: &Path, limits: &Limits) -> Result<Checkpoint, RunError> {
    let bytes = read_input(path, limits.max_file_bytes)?;
    checkpoint::load_training(&path.display().to_string(), &bytes, limits)
        .map_err(|e| RunError::BadInput(e.to_string()))
}

/// Reads the model `tth predict` runs: a training run's checkpoint (`tth fit --save`), or a
/// network saved alone (`Tth::save`, as a library or the Python package writes it), which is
/// judged with the default trainer's settings.
pub fn load_model(path: &Path, limits: &Limits) -> Result<(Tth, TrainerConfig), RunError> {
    let bytes = read_input(path, limits.max_file_bytes)?;
    checkpoint::load_model(&path.display().to_string(), &bytes, limits)
        .map_err(|e| RunError::BadInput(e.to_string()))
}

/// Writes a checkpoint through a temporary file renamed over `path`.
pub fn save_checkpoint(path: &Path, checkpoint: &Checkpoint) -> Result<(), RunError> {
    let bytes = checkpoint
        .encode()
        .map_err(|e| RunError::Failure(format!("{}: {e}", path.display())))?;
    write_atomic(path, &bytes)
}
