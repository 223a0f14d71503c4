//! Which file a path names: whether two paths name one file, whether an open file is still the
//! one at its path, and the directory a path is in.

use std::fs;
use std::path::{Path, PathBuf};

/// Whether `a` and `b` name the same file: the same canonical path (symbolic links and `..`
/// resolved; a path that does not exist yet through its canonical parent directory) or, on
/// Unix, the same device and inode (hard links). Paths that cannot be resolved at all (their
/// directory does not exist) are compared as written.
pub fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(x), Ok(y)) = (fs::metadata(a), fs::metadata(b)) {
            return (x.dev(), x.ino()) == (y.dev(), y.ino());
        }
    }
    match (resolved(a), resolved(b)) {
        (Some(x), Some(y)) => x == y,
        _ => a == b,
    }
}

/// The canonical form of `path`, or for a path that does not exist yet, its canonical parent
/// joined with its name.
fn resolved(path: &Path) -> Option<PathBuf> {
    if let Ok(canonical) = fs::canonicalize(path) {
        return Some(canonical);
    }
    let name = path.file_name()?;
    fs::canonicalize(parent_dir(path))
        .ok()
        .map(|p| p.join(name))
}

/// The directory `path` is in (`.` for a bare name).
pub(super) fn parent_dir(path: &Path) -> &Path {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// Whether the open `file` is still the file at `path` (another process may have removed or
/// replaced it since it was opened).
pub(super) fn still_at(file: &fs::File, path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (file.metadata(), fs::metadata(path)) {
            (Ok(x), Ok(y)) => (x.dev(), x.ino()) == (y.dev(), y.ino()),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        // Elsewhere an open file cannot be removed from under its reader.
        let _ = file;
        path.exists()
    }
}

#[cfg(test)]
mod tests {
    use super::super::scratch::scratch;
    use super::*;

    #[test]
    fn same_file_sees_through_links_and_missing_files() {
        let dir = scratch("same");
        let file = dir.join("data.json");
        fs::write(&file, b"{}").unwrap();
        let sub = dir.join("sub");
        fs::create_dir(&sub).unwrap();
        assert!(same_file(&file, &sub.join("..").join("data.json")));
        assert!(!same_file(&file, &dir.join("other.json")));
        // Not there yet: through the canonical parent.
        let later = dir.join("later.json");
        assert!(same_file(&later, &sub.join("../later.json")));
        assert!(!same_file(&later, &file));
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(&file, dir.join("link.json")).unwrap();
            assert!(same_file(&file, &dir.join("link.json")));
            fs::hard_link(&file, dir.join("hard.json")).unwrap();
            assert!(same_file(&dir.join("hard.json"), &file));
        }
        fs::remove_dir_all(&dir).unwrap();
    }
}
