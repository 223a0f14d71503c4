//! A fresh directory for one test of these modules.

use std::fs;
use std::path::PathBuf;

/// An empty directory named for the test and this process, created anew.
pub(super) fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tth-io-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}
