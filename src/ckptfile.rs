//! Checkpoint files: the engine turns a run's state into bytes and back; this writes them
//! atomically (a crash mid-write keeps the previous checkpoint) and reads them with errors that
//! name the file. A refused file is never touched.

use crate::cmd::CliError;
use crate::fsio::{read_bytes, write_atomic};
use std::path::Path;
use tth_core::{Checkpoint, CheckpointError, EnvelopeError, TrainerConfig, Tth};

/// Reads and checks a checkpoint, or says which file is wrong and how.
pub fn load_checkpoint(path: &Path) -> Result<Checkpoint, CliError> {
    let bytes = read_bytes(path)?;
    Checkpoint::decode(&bytes).map_err(|e| CliError::BadInput(format!("{}: {e}", path.display())))
}

/// Writes a checkpoint through a temporary file renamed over `path`.
pub fn save_checkpoint(path: &Path, checkpoint: &Checkpoint) -> Result<(), CliError> {
    let bytes = checkpoint
        .encode()
        .map_err(|e| CliError::Failure(format!("{}: {e}", path.display())))?;
    write_atomic(path, &bytes)
}

/// Reads the model `tth predict` runs: a training run's checkpoint (`tth fit --save`), or a
/// network saved alone (`Tth::save`, as a library or the Python package writes it), which is
/// judged with the default trainer's settings.
pub fn load_model(path: &Path) -> Result<(Tth, TrainerConfig), CliError> {
    let bytes = read_bytes(path)?;
    let bad = |e: CheckpointError| CliError::BadInput(format!("{}: {e}", path.display()));
    let wrong_kind =
        |e: &CheckpointError| matches!(e, CheckpointError::Frame(EnvelopeError::WrongKind { .. }));
    match Checkpoint::decode(&bytes) {
        Ok(run) => Ok((run.network, run.trainer)),
        Err(e) if wrong_kind(&e) => match Tth::from_bytes(&bytes) {
            Ok(net) => Ok((net, TrainerConfig::default())),
            // Neither kind: name the run checkpoint `tth predict` documents.
            Err(other) if wrong_kind(&other) => Err(bad(e)),
            Err(other) => Err(bad(other)),
        },
        Err(e) => Err(bad(e)),
    }
}
