//! The files of a simulated paper run: the built-in default mazes and senses, and a checkpoint after each
//! phase so that `--resume DIR` continues from the last one finished and ends exactly as an
//! uninterrupted run would. The run itself is `tth_khepera::paper::PaperRun`.

use crate::error::RunError;
use crate::fsio::{read_input, write_atomic};
use std::path::{Path, PathBuf};
use tth_input::Limits;
use tth_khepera::input::{paper_run, senses};
use tth_khepera::paper::{PaperError, PaperRun};
use tth_khepera::senses::SavedSenses;
use tth_rl::Phase;

/// The shipped mazes, built in so that `tth paper` runs from any directory.
pub const FIG1_MAZE: &str = include_str!("../mazes/fig1.maze");
pub const FIG5_MAZE: &str = include_str!("../mazes/fig5.maze");

/// The learner's senses trained with seed 1, built in so that no run waits for training:
/// `tth perception --seed 1 --out data/perception/ksim-seed1.json` makes this file again.
pub const SHIPPED_SENSES: &str = tth_khepera::training::BUILT_IN_SEED_1;

/// The senses in the file the user named, or the built-in ones.
pub fn load_senses(path: Option<&Path>, limits: &Limits) -> Result<SavedSenses, RunError> {
    match path {
        Some(p) => {
            let bytes = read_input(p, limits.max_file_bytes)?;
            senses::load(&p.display().to_string(), &bytes, limits)
                .map_err(|e| RunError::BadInput(e.to_string()))
        }
        None => SavedSenses::from_json(SHIPPED_SENSES)
            .map_err(|e| RunError::Failure(format!("the built-in senses are damaged: {e}"))),
    }
}

/// A run's error as the command reports it: mazes and saved runs are the user's input.
pub fn cli_error(e: PaperError) -> RunError {
    match e {
        PaperError::Maze(_) => RunError::BadInput(e.to_string()),
        other => RunError::Failure(other.to_string()),
    }
}

/// The checkpoint file of `phase` in `dir`.
pub fn checkpoint_path(dir: &Path, phase: Phase) -> PathBuf {
    dir.join(checkpoint_name(phase))
}

/// The name of the checkpoint file of `phase`.
fn checkpoint_name(phase: Phase) -> String {
    format!("checkpoint-{}-{}.bin", phase.number(), phase.name())
}

/// The names of every phase's checkpoint file.
pub fn checkpoint_names() -> Vec<String> {
    Phase::ALL.iter().map(|p| checkpoint_name(*p)).collect()
}

/// Reads the checkpoint of the latest phase finished in `dir`.
pub fn load_latest(dir: &Path, limits: &Limits) -> Result<PaperRun, RunError> {
    for phase in Phase::ALL.iter().rev() {
        let path = checkpoint_path(dir, *phase);
        if path.exists() {
            let bytes = read_input(&path, limits.max_file_bytes)?;
            return paper_run::load(&path.display().to_string(), &bytes, limits)
                .map_err(|e| RunError::BadInput(e.to_string()));
        }
    }
    Err(RunError::BadInput(format!(
        "{}: no checkpoint to resume from (checkpoint-N-PHASE.bin, written by --out)",
        dir.display()
    )))
}

/// Saves the run after `phase`.
pub fn save(dir: &Path, phase: Phase, run: &PaperRun) -> Result<(), RunError> {
    let bytes = run
        .to_bytes()
        .map_err(|e| RunError::Failure(format!("cannot encode the checkpoint: {e}")))?;
    write_atomic(&checkpoint_path(dir, phase), &bytes)
}
