//! Writing a file whole or not at all: the bytes go to a temporary sibling `.NAME.tmp-PID`,
//! are flushed to disk, and the temporary is renamed over `NAME`, so a reader sees the old
//! file or the new one, never a part.
//!
//! A writer holds an advisory lock on its temporary file while it writes. A run killed
//! mid-write leaves its temporary behind, and the operating system drops the dead run's lock
//! with it; so the next write of the same file removes every temporary of that file that
//! nobody holds, and leaves those of writers still at work alone.

use super::error::{FileAction, FileError};
use super::identity::{parent_dir, still_at};
use std::ffi::OsStr;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Attempts at a temporary file that another process keeps removing (each one is a writer
/// that took ours for a dead run's leftover in the moment before we locked it).
const ATTEMPTS: usize = 8;

/// Writes `bytes` to `path` atomically: a temporary sibling, flushed and synced, then renamed
/// over `path`. Temporaries of `path` left by killed writers are removed first. On failure
/// the temporary file is removed and `path` is as it was.
pub fn write_atomic(path: impl AsRef<Path>, bytes: &[u8]) -> Result<(), FileError> {
    let path = path.as_ref();
    let fail = |e: io::Error| FileError::new(path, FileAction::Write, &e);
    let dir = parent_dir(path);
    let name = path.file_name().ok_or_else(|| {
        fail(io::Error::new(
            io::ErrorKind::InvalidInput,
            "not a file name",
        ))
    })?;
    remove_abandoned(dir, name);
    let tmp = dir.join(format!("{}{}", prefix(name), std::process::id()));
    let result = (|| {
        let mut file = create_locked(&tmp)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result.map_err(fail)
}

/// The start of the name of every temporary of the file `name`; the writer's process id
/// follows.
fn prefix(name: &OsStr) -> String {
    format!(".{}.tmp-", name.to_string_lossy())
}

/// Creates (or truncates: a leftover of an earlier process with our id is replaced) and locks
/// the temporary `tmp`.
fn create_locked(tmp: &Path) -> io::Result<File> {
    for _ in 0..ATTEMPTS {
        let file = File::create(tmp)?;
        // Where the file system has no locks, write unlocked: nobody can take it for
        // abandoned, since that needs the lock too.
        if file.lock().is_err() || still_at(&file, tmp) {
            return Ok(file);
        }
    }
    Err(io::Error::other(format!(
        "{}: removed by another process {ATTEMPTS} times while being created",
        tmp.display()
    )))
}

/// Removes the temporaries of `name` in `dir` that no writer holds: what killed runs left.
/// Best effort: whatever cannot be examined or removed is left for a later write.
fn remove_abandoned(dir: &Path, name: &OsStr) {
    let prefix = prefix(name);
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let abandoned = entries.flatten().filter(|entry| {
        let entry_name = entry.file_name();
        entry_name
            .to_str()
            .and_then(|n| n.strip_prefix(&prefix))
            .is_some_and(|pid| !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()))
    });
    for entry in abandoned {
        let path: PathBuf = entry.path();
        let Ok(file) = OpenOptions::new().write(true).open(&path) else {
            continue;
        };
        // Held: a writer at work. Free: its writer is gone (the lock went with it).
        if file.try_lock().is_ok() && still_at(&file, &path) {
            let _ = fs::remove_file(&path);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{read::read, scratch::scratch};
    use super::*;

    #[test]
    fn writes_replace_whole_files_and_failures_name_the_file() {
        let dir = scratch("atomic");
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

    #[test]
    fn temporaries_of_killed_writers_go_and_those_of_live_ones_stay() {
        let dir = scratch("abandoned");
        let path = dir.join("report.json");
        // What a writer killed mid-write leaves: its temporary, no longer locked.
        let killed = dir.join(".report.json.tmp-4000001");
        fs::write(&killed, b"half a rep").unwrap();
        // A writer at work holds its temporary's lock.
        let working = dir.join(".report.json.tmp-4000002");
        let held = File::create(&working).unwrap();
        held.lock().unwrap();
        // Not temporaries of this file: left alone.
        let others = [
            ".other.json.tmp-4000003",
            ".report.json.tmp-x",
            "report.json.tmp-7",
        ];
        for other in others {
            fs::write(dir.join(other), b"x").unwrap();
        }
        write_atomic(&path, b"{}").unwrap();
        assert!(!killed.exists(), "a dead writer's temporary is removed");
        assert!(working.exists(), "a live writer's temporary stays");
        assert!(others.iter().all(|o| dir.join(o).exists()));
        assert_eq!(read(&path).unwrap(), b"{}");
        drop(held);
        write_atomic(&path, b"[]").unwrap();
        assert!(!working.exists(), "released, it is abandoned too");
        fs::remove_dir_all(&dir).unwrap();
    }
}
