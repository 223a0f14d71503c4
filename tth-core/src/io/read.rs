//! Reading a whole file, its failure a [`FileError`] naming the file.

use super::error::{FileAction, FileError};
use std::fs;
use std::path::Path;

/// Reads a whole file.
pub fn read(path: impl AsRef<Path>) -> Result<Vec<u8>, FileError> {
    let path = path.as_ref();
    fs::read(path).map_err(|e| FileError::new(path, FileAction::Read, &e))
}
