//! Reading user files with errors that name them, and writing outputs so that a crash never
//! leaves a half-written file: everything goes to a temporary file beside the target and is
//! renamed over it once complete.

use crate::cmd::CliError;
use std::fs;
use std::io::{ErrorKind, Read};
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

/// Reads a whole input file of at most `limit` bytes (checked before reading, and while
/// reading, for files that grow or lie about their size), or says which file could not be read.
pub fn read_input(path: &Path, limit: u64) -> Result<Vec<u8>, CliError> {
    let shown = path.display().to_string();
    let fail = |e: std::io::Error| CliError::BadInput(format!("{shown}: cannot read: {e}"));
    let file = fs::File::open(path).map_err(fail)?;
    let too_big = |len: u64| {
        CliError::BadInput(format!(
            "{shown}: the file has {len} bytes or more, over the limit of {limit} (raise it with \
             --max-file-mib)"
        ))
    };
    let meta = file.metadata().map_err(fail)?;
    if meta.is_dir() {
        return Err(CliError::BadInput(format!(
            "{shown}: is a directory, not a file"
        )));
    }
    if meta.len() > limit {
        return Err(too_big(meta.len()));
    }
    let mut bytes = Vec::new();
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(fail)?;
    if bytes.len() as u64 > limit {
        return Err(too_big(bytes.len() as u64));
    }
    Ok(bytes)
}

/// Writes `bytes` to `path` atomically (the engine's [`tth_core::io::write_atomic`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    Ok(tth_core::io::write_atomic(path, bytes)?)
}
