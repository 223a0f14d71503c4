//! The files of a run: reading the user's inputs with errors that name them, writing outputs
//! so that a crash never leaves a half-written file (the engine's
//! [`tth_core::io::write_atomic`]), and refusing before anything runs a command whose outputs
//! would land on its own inputs ([`Files`]). (Holding an output directory against a second run
//! is `out_dir::lock_dir`, which returns a note when it takes over a killed run's lock.)

use crate::error::RunError;
use std::io::ErrorKind;
use std::path::{Path, PathBuf};
use tth_core::io::{FileAction, FileError, LockError, same_file};

/// A file error as a run reports it: a file the user named that cannot be read, or a
/// path that names no file, is bad input; a write that fails is a failure.
impl From<FileError> for RunError {
    fn from(e: FileError) -> Self {
        if e.action == FileAction::Read || e.kind == ErrorKind::InvalidInput {
            RunError::BadInput(e.to_string())
        } else {
            RunError::Failure(e.to_string())
        }
    }
}

/// A directory another run holds is the user's to choose again: bad input.
impl From<LockError> for RunError {
    fn from(e: LockError) -> Self {
        match e {
            LockError::Held { .. } => RunError::BadInput(e.to_string()),
            LockError::File(file) => file.into(),
        }
    }
}

/// Reads a whole input file of at most `limit` bytes, or says which file could not be read:
/// regular files only (a FIFO, a device or a directory is refused by name), the size checked
/// before and while reading (`tth_input::file`, the one reader of users' files).
pub fn read_input(path: &Path, limit: u64) -> Result<Vec<u8>, RunError> {
    tth_input::file::read_file(path, limit).map_err(|e| RunError::BadInput(e.to_string()))
}

/// Writes `bytes` to `path` atomically (the engine's [`tth_core::io::write_atomic`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), RunError> {
    Ok(tth_core::io::write_atomic(path, bytes)?)
}

/// The files a command reads and writes, each with the flag that named it, checked before
/// anything runs: no output may be one of the inputs (or another output), however the paths
/// are spelled (links, `..`, files not there yet; see [`same_file`]).
#[derive(Debug, Default)]
pub struct Files {
    inputs: Vec<(String, PathBuf)>,
    outputs: Vec<(String, PathBuf)>,
    /// (output flag, input flag): an output that may replace that input (a checkpoint
    /// continued in place).
    replaces: Option<(&'static str, &'static str)>,
}

impl Files {
    /// An input the command reads, if the flag was given.
    pub fn read(mut self, flag: &str, path: Option<&Path>) -> Self {
        if let Some(path) = path {
            self.inputs.push((flag.to_string(), path.to_path_buf()));
        }
        self
    }

    /// An output the command writes, if the flag was given.
    pub fn write(mut self, flag: &str, path: Option<&Path>) -> Self {
        if let Some(path) = path {
            self.outputs.push((flag.to_string(), path.to_path_buf()));
        }
        self
    }

    /// Files named `names` the command reads in the directory `dir`, if the flag was given.
    pub fn read_in(mut self, flag: &str, dir: Option<&Path>, names: &[String]) -> Self {
        if let Some(dir) = dir {
            self.inputs
                .extend(names.iter().map(|n| (flag.to_string(), dir.join(n))));
        }
        self
    }

    /// Files named `names` the command writes into the directory `dir`, if the flag was given.
    pub fn write_in(mut self, flag: &str, dir: Option<&Path>, names: &[String]) -> Self {
        if let Some(dir) = dir {
            self.outputs
                .extend(names.iter().map(|n| (flag.to_string(), dir.join(n))));
        }
        self
    }

    /// Lets the output of `output` replace the input of `input` (both flags given the same
    /// file on purpose: `tth fit --resume run.ckpt --save run.ckpt` continues a checkpoint in
    /// place; the input is read whole before the output is written).
    pub fn may_replace(mut self, output: &'static str, input: &'static str) -> Self {
        self.replaces = Some((output, input));
        self
    }

    /// Refuses an output that is an input or another output.
    pub fn check(&self) -> Result<(), RunError> {
        let shown = |(flag, path): &(String, PathBuf)| format!("{flag} ({})", path.display());
        for (i, out) in self.outputs.iter().enumerate() {
            for input in &self.inputs {
                if self
                    .replaces
                    .is_some_and(|(o, r)| o == out.0 && r == input.0)
                {
                    continue;
                }
                if same_file(&out.1, &input.1) {
                    return Err(RunError::BadInput(format!(
                        "{} is the same file as {}: a run never writes over its own input (give \
                         another path)",
                        shown(out),
                        shown(input)
                    )));
                }
            }
            for other in &self.outputs[..i] {
                if same_file(&out.1, &other.1) {
                    return Err(RunError::BadInput(format!(
                        "{} is the same file as {}: one output would overwrite the other (give \
                         another path)",
                        shown(out),
                        shown(other)
                    )));
                }
            }
        }
        Ok(())
    }
}
