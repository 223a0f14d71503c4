//! One run at a time in an output directory: [`DirLock::acquire`] creates `DIR/tth.lock`,
//! holds the operating system's advisory lock on it and writes its process id into it; the
//! lock is released (and the file removed) when the [`DirLock`] is dropped.
//!
//! The operating system drops a killed process's lock, so a lock file left by a dead run is
//! recognised as such (nobody holds it) and taken over; [`DirLock::took_over`] then names the
//! dead run's process id, for a note to the user. A run still at work keeps its lock, and a
//! second one is refused with a [`LockError::Held`] naming it.

use super::error::{FileAction, FileError};
use super::identity::still_at;
use std::fs::{self, File, OpenOptions, TryLockError};
use std::io::{self, Read, Seek, Write};
use std::path::{Path, PathBuf};

/// Attempts at a lock file that its owner keeps removing as it ends.
const ATTEMPTS: usize = 8;

/// An output directory held by this process.
#[derive(Debug)]
pub struct DirLock {
    dir: PathBuf,
    path: PathBuf,
    /// Open for as long as the lock is held: closing it releases the lock.
    file: File,
    took_over: Option<u32>,
}

/// Why a directory could not be locked.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LockError {
    /// Another run holds the directory.
    #[error(
        "{}: another run{} is writing into this directory (it holds {}): wait for it to end, or give another directory",
        dir.display(),
        owner.map_or(String::new(), |pid| format!(" (process {pid})")),
        file.display()
    )]
    Held {
        /// The directory.
        dir: PathBuf,
        /// The lock file.
        file: PathBuf,
        /// The process id the lock file names, if it names one.
        owner: Option<u32>,
    },
    /// The lock file could not be created, locked or written.
    #[error(transparent)]
    File(#[from] FileError),
}

impl DirLock {
    /// The lock file's name in the directory.
    pub const FILE_NAME: &'static str = "tth.lock";

    /// Locks the existing directory `dir` for this process, taking over a lock file left by a
    /// process that is no longer running.
    pub fn acquire(dir: impl AsRef<Path>) -> Result<DirLock, LockError> {
        let dir = dir.as_ref();
        let path = dir.join(Self::FILE_NAME);
        let fail = |e: io::Error| LockError::File(FileError::new(&path, FileAction::Write, &e));
        for _ in 0..ATTEMPTS {
            let mut file = OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path)
                .map_err(fail)?;
            match file.try_lock() {
                Ok(()) => {}
                Err(TryLockError::WouldBlock) => {
                    return Err(LockError::Held {
                        dir: dir.to_path_buf(),
                        file: path.clone(),
                        owner: owner(&mut file),
                    });
                }
                Err(TryLockError::Error(e)) => return Err(fail(e)),
            }
            // An owner that was ending removed the file after we opened it: that one is no
            // longer the lock; start again.
            if !still_at(&file, &path) {
                continue;
            }
            let own = std::process::id();
            let took_over = owner(&mut file).filter(|&pid| pid != own);
            file.set_len(0).map_err(fail)?;
            file.rewind().map_err(fail)?;
            writeln!(file, "{own}").map_err(fail)?;
            file.flush().map_err(fail)?;
            return Ok(DirLock {
                dir: dir.to_path_buf(),
                path,
                file,
                took_over,
            });
        }
        Err(fail(io::Error::other(format!(
            "removed by another process {ATTEMPTS} times while being locked"
        ))))
    }

    /// The process id of the dead run whose lock file this one took over, if there was one.
    pub fn took_over(&self) -> Option<u32> {
        self.took_over
    }

    /// The directory held.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for DirLock {
    /// Removes the lock file while still holding it (so nobody can take the file that is
    /// about to go), then releases the lock by closing it.
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
        let _ = self.file.unlock();
    }
}

/// The process id written in a lock file, if it holds one.
fn owner(file: &mut File) -> Option<u32> {
    let mut text = String::new();
    file.rewind().ok()?;
    file.take(64).read_to_string(&mut text).ok()?;
    text.trim().parse().ok()
}

#[cfg(test)]
mod tests {
    use super::super::scratch::scratch;
    use super::*;

    #[test]
    fn a_second_run_is_refused_and_a_dead_runs_lock_taken_over() {
        let dir = scratch("lock");
        let lock = DirLock::acquire(&dir).unwrap();
        assert_eq!(lock.took_over(), None);
        let own = std::process::id();
        assert_eq!(fs::read_to_string(lock.path()).unwrap(), format!("{own}\n"));
        // Another holder (here another open file: locks belong to open files) is refused.
        match DirLock::acquire(&dir).unwrap_err() {
            LockError::Held { owner, file, .. } => {
                assert_eq!(owner, Some(own));
                assert_eq!(file, dir.join("tth.lock"));
            }
            other => panic!("{other}"),
        }
        drop(lock);
        assert!(!dir.join("tth.lock").exists(), "released, the file goes");
        // What a killed run leaves: the file with its process id, and no lock.
        fs::write(dir.join("tth.lock"), "4000001\n").unwrap();
        let lock = DirLock::acquire(&dir).unwrap();
        assert_eq!(lock.took_over(), Some(4000001));
        drop(lock);
        let e = DirLock::acquire(dir.join("absent")).unwrap_err();
        assert!(matches!(e, LockError::File(f) if f.kind == io::ErrorKind::NotFound));
        fs::remove_dir_all(&dir).unwrap();
    }
}
