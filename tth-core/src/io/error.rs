//! A file that could not be read or written, named with what was being done with it.

use std::io;
use std::path::{Path, PathBuf};

/// What was being done with a file when it failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileAction {
    /// Reading it.
    Read,
    /// Writing it (the temporary file, or the rename over the target).
    Write,
}

/// A file that could not be read or written.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}: cannot {}: {message}", path.display(), match action { FileAction::Read => "read", FileAction::Write => "write" })]
pub struct FileError {
    /// The file.
    pub path: PathBuf,
    /// Reading or writing.
    pub action: FileAction,
    /// The kind of failure (`NotFound`, `PermissionDenied`, `InvalidInput` for a path that
    /// names no file).
    pub kind: io::ErrorKind,
    /// The operating system's message.
    pub message: String,
}

impl FileError {
    pub(super) fn new(path: &Path, action: FileAction, error: &io::Error) -> Self {
        FileError {
            path: path.to_path_buf(),
            action,
            kind: error.kind(),
            message: error.to_string(),
        }
    }
}
