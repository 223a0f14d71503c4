//! Saved training runs: a `tth fit` checkpoint, and a network saved alone. The frame (magic
//! number, version, checksum) and every network inside are checked by the engine as they are
//! decoded (shapes against the values present before anything is allocated from them, tables
//! against each other, every number finite); this adds the limits and the trainer's settings,
//! so that a file with a valid checksum but inconsistent content is refused as
//! `FILE: damaged: what is inconsistent` instead of trusted. A `tth paper` phase checkpoint
//! is `tth-khepera`'s (`tth_khepera::input::paper_run`), which uses [`check_network`] and
//! [`damaged`] from here.

use super::{InputError, Limits};
use crate::{Checkpoint, CheckpointError, EnvelopeError, TrainerConfig, Tth};

/// A training checkpoint (`tth fit --save`).
pub fn load_training(file: &str, bytes: &[u8], limits: &Limits) -> Result<Checkpoint, InputError> {
    limits.check_size(file, bytes.len() as u64)?;
    let checkpoint =
        Checkpoint::decode(bytes).map_err(|e| InputError::file(file, e.to_string()))?;
    check_training(file, checkpoint, limits)
}

/// A decoded training checkpoint within the limits, with a usable tolerance.
fn check_training(
    file: &str,
    checkpoint: Checkpoint,
    limits: &Limits,
) -> Result<Checkpoint, InputError> {
    check_network(file, &checkpoint.network, limits)?;
    let tolerance = checkpoint.trainer.tolerance;
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(damaged(
            file,
            format!("the trainer's tolerance is {tolerance}"),
        ));
    }
    Ok(checkpoint)
}

/// A model to predict with: a training checkpoint (its network and trainer settings), or a
/// network saved alone ([`Tth::to_bytes`]; judged with the default trainer settings). A file
/// of neither kind is refused as not a training checkpoint, the kind `tth predict` names.
pub fn load_model(
    file: &str,
    bytes: &[u8],
    limits: &Limits,
) -> Result<(Tth, TrainerConfig), InputError> {
    limits.check_size(file, bytes.len() as u64)?;
    let wrong_kind =
        |e: &CheckpointError| matches!(e, CheckpointError::Frame(EnvelopeError::WrongKind { .. }));
    let refused = |e: CheckpointError| InputError::file(file, e.to_string());
    match Checkpoint::decode(bytes) {
        Ok(run) => check_training(file, run, limits).map(|c| (c.network, c.trainer)),
        Err(e) if wrong_kind(&e) => match Tth::from_bytes(bytes) {
            Ok(net) => {
                check_network(file, &net, limits)?;
                Ok((net, TrainerConfig::default()))
            }
            Err(other) if wrong_kind(&other) => Err(refused(e)),
            Err(other) => Err(refused(other)),
        },
        Err(e) => Err(refused(e)),
    }
}

/// A file whose content is inconsistent.
pub fn damaged(file: &str, what: impl AsRef<str>) -> InputError {
    InputError::file(file, format!("damaged: {}", what.as_ref()))
}

/// A decoded network within the limits (its consistency the engine checked on decoding).
pub fn check_network(file: &str, net: &Tth, limits: &Limits) -> Result<(), InputError> {
    if net.inputs().max(net.outputs()) > limits.max_width {
        return Err(InputError::file(
            file,
            format!(
                "the network has {} inputs and {} outputs, over the limit of {} (raise it with --max-width)",
                net.inputs(),
                net.outputs(),
                limits.max_width
            ),
        ));
    }
    if net.high_level_units() > limits.max_units {
        return Err(InputError::file(
            file,
            format!(
                "the network has {} high-level units, over the limit of {} (raise it with --max-units)",
                net.high_level_units(),
                limits.max_units
            ),
        ));
    }
    Ok(())
}
