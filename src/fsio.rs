//! Reading user files with errors that name them, and writing outputs so that a crash never
//! leaves a half-written file: everything goes to a temporary file beside the target and is
//! renamed over it once complete.

use crate::cmd::CliError;
use std::fs;
use std::io::Write;
use std::path::Path;

/// Reads a whole text file, or says which file could not be read.
pub fn read_text(path: &Path) -> Result<String, CliError> {
    fs::read_to_string(path)
        .map_err(|e| CliError::BadInput(format!("{}: cannot read: {e}", path.display())))
}

/// Reads a whole binary file, or says which file could not be read.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, CliError> {
    fs::read(path).map_err(|e| CliError::BadInput(format!("{}: cannot read: {e}", path.display())))
}

/// Writes `bytes` to `path` atomically: a temporary sibling, flushed and synced, then renamed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let fail =
        |e: std::io::Error| CliError::Failure(format!("{}: cannot write: {e}", path.display()));
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or_else(|| CliError::BadInput(format!("{}: not a file name", path.display())))?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut file = fs::File::create(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.map_err(fail)
}
