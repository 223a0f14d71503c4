//! Files, written so that a crash never leaves a half-written one: [`write_atomic`] writes a
//! temporary file beside the target (`.NAME.tmp-PID`), flushes it to disk and renames it over
//! the target, so a reader sees the old file or the new one, never a part. Errors name the
//! file and what could not be done with it.

use std::fs;
use std::io::{self, Write};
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
    fn new(path: &Path, action: FileAction, error: &io::Error) -> Self {
        FileError {
            path: path.to_path_buf(),
            action,
            kind: error.kind(),
            message: error.to_string(),
        }
    }
}

/// Reads a whole file.
pub fn read(path: impl AsRef<Path>) -> Result<Vec<u8>, FileError> {
    let path = path.as_ref();
    fs::read(path).map_err(|e| FileError::new(path, FileAction::Read, &e))
}

/// Writes `bytes` to `path` atomically: a temporary sibling, flushed and synced, then renamed
/// over `path`. On failure the temporary file is removed and `path` is as it was.
pub fn write_atomic(path: impl AsRef<Path>, bytes: &[u8]) -> Result<(), FileError> {
    let path = path.as_ref();
    let fail = |e: io::Error| FileError::new(path, FileAction::Write, &e);
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path.file_name().ok_or_else(|| {
        fail(io::Error::new(
            io::ErrorKind::InvalidInput,
            "not a file name",
        ))
    })?;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_replace_whole_files_and_failures_name_the_file() {
        let dir = std::env::temp_dir().join(format!("tth-io-test-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let path = dir.join("out.bin");
        write_atomic(&path, b"first").unwrap();
        write_atomic(&path, b"second").unwrap();
        assert_eq!(read(&path).unwrap(), b"second");
        // Only the target is left: the temporary file was renamed.
        assert_eq!(fs::read_dir(&dir).unwrap().count(), 1);
        let missing = dir.join("no-such-dir").join("x");
        let e = write_atomic(&missing, b"x").unwrap_err();
        assert_eq!(
            (e.action, e.kind),
            (FileAction::Write, io::ErrorKind::NotFound)
        );
        assert!(
            e.to_string()
                .starts_with(&format!("{}: cannot write", missing.display()))
        );
        let e = read(dir.join("absent")).unwrap_err();
        assert_eq!(
            (e.action, e.kind),
            (FileAction::Read, io::ErrorKind::NotFound)
        );
        let e = write_atomic(dir.join(".."), b"x").unwrap_err();
        assert_eq!(e.kind, io::ErrorKind::InvalidInput);
        fs::remove_dir_all(&dir).unwrap();
    }
}
