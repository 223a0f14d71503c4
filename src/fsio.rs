//! Reading user files with errors that name them, and writing outputs so that a crash never
//! leaves a half-written file (the engine's [`tth_core::io::write_atomic`]: a temporary file
//! beside the target, renamed over it once complete).

use crate::cmd::CliError;
use std::fs;
use std::io::ErrorKind;
use std::path::Path;
use tth_core::io::{FileAction, FileError};

/// A file error as the binary reports it: a file the user named that cannot be read, or a
/// path that names no file, is bad input; a write that fails is a failure.
impl From<FileError> for CliError {
    fn from(e: FileError) -> Self {
        if e.action == FileAction::Read || e.kind == ErrorKind::InvalidInput {
            CliError::BadInput(e.to_string())
        } else {
            CliError::Failure(e.to_string())
        }
    }
}

/// Reads a whole text file, or says which file could not be read.
pub fn read_text(path: &Path) -> Result<String, CliError> {
    fs::read_to_string(path)
        .map_err(|e| CliError::BadInput(format!("{}: cannot read: {e}", path.display())))
}

/// Reads a whole binary file, or says which file could not be read.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, CliError> {
    Ok(tth_core::io::read(path)?)
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    Ok(tth_core::io::write_atomic(path, bytes)?)
}
