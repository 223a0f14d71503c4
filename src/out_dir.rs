//! Output directories held for one run: the engine's [`DirLock`] with the library's errors,
//! and the note to give when the lock of a run that was killed is taken over (returned, not
//! printed: the binary prints a run's notes, a library user does with them what it likes).

use crate::error::RunError;
use std::fs;
use std::path::Path;
use tth_core::io::DirLock;

/// An output directory held by this run, and what taking it found.
#[derive(Debug)]
pub struct HeldDir {
    /// Released when dropped.
    pub lock: DirLock,
    /// A note for the person who asked when the lock of a killed run was taken over.
    pub note: Option<String>,
}

/// Creates the output directory `dir` and holds it for this run (`DIR/tth.lock`, released
/// when the returned lock is dropped): a second run into the same directory is refused, and
/// the lock of a run that was killed is taken over, with a note saying so.
pub fn lock_dir(dir: &Path) -> Result<HeldDir, RunError> {
    fs::create_dir_all(dir).map_err(|e| {
        RunError::Failure(format!(
            "{}: cannot create the directory: {e}",
            dir.display()
        ))
    })?;
    let lock = DirLock::acquire(dir)?;
    let note = lock.took_over().map(|pid| {
        format!(
            "{}: took over the lock of process {pid}, which is no longer running (a run that \
             was killed)",
            lock.path().display()
        )
    });
    Ok(HeldDir { lock, note })
}
