//! Output directories held for one run: the engine's [`DirLock`] with the binary's errors,
//! and a note on standard error when the lock of a run that was killed is taken over.

use crate::cmd::CliError;
use std::fs;
use std::path::Path;
use tth_core::io::DirLock;

/// Creates the output directory `dir` and holds it for this run (`DIR/tth.lock`, released
/// when the returned lock is dropped): a second run into the same directory is refused, and
/// the lock of a run that was killed is taken over with a note.
pub fn lock_dir(dir: &Path) -> Result<DirLock, CliError> {
    fs::create_dir_all(dir).map_err(|e| {
        CliError::Failure(format!(
            "{}: cannot create the directory: {e}",
            dir.display()
        ))
    })?;
    let lock = DirLock::acquire(dir)?;
    if let Some(pid) = lock.took_over() {
        note!(
            "{}: took over the lock of process {pid}, which is no longer running (a run that \
             was killed)",
            lock.path().display()
        );
    }
    Ok(lock)
}
