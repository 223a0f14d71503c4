//! The user's files, decoded from bytes: the part every loader shares, [`InputError`] (what is
//! wrong, placed at `FILE:LINE:COL`), [`Limits`], [`text`] (the one place that turns bytes into
//! text: UTF-8, a byte-order mark accepted and skipped, messages made safe to print) and
//! [`json`] (places in JSON); and the loaders of the engine's own formats, beside the types
//! they load: [`data`] (sequence data, JSON, [`crate::Dataset`]), [`config`] (engine
//! configuration, TOML, [`crate::TthConfig`]) and [`checkpoint`] (saved training runs and
//! networks, [`crate::Checkpoint`] and [`crate::Tth`]).
//!
//! The loaders of the tasks' formats live with the format they load and build on this module:
//! maze grids in `tth-maze`, decision-level tasks in `tth-path`, trained senses and `tth paper`
//! phase checkpoints in `tth-khepera`. Each loader takes the file's name and bytes and returns
//! the value or one [`InputError`] reading `FILE:LINE:COL: what is wrong` (columns count
//! characters) or, for a checkpoint, `FILE: damaged: what is inconsistent`. Reading the file
//! from disk is the caller's (`tth-input`'s `file`), so the loaders can be fed any bytes by the
//! tests and the fuzz campaign, and the engine touches no disk to decode.

pub mod checkpoint;
pub mod config;
pub mod data;
pub mod json;
pub mod text;

use std::fmt;

/// Limits on what a user's file may ask for. They protect by default (a file that declares
/// 30,000 inputs is refused instead of allocating gigabytes) and can be raised by whoever
/// runs the program (the `tth` flags `--max-file-mib`, `--max-width`, `--max-steps` and
/// `--max-units` set them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// The largest file read, in bytes.
    pub max_file_bytes: u64,
    /// The most inputs, and the most outputs, of a network or a data file.
    pub max_width: usize,
    /// The most time steps of a data file, all sequences together.
    pub max_steps: usize,
    /// The most high-level units a network may grow (a configuration's own cap, if lower,
    /// stays).
    pub max_units: usize,
}

impl Limits {
    /// 64 MiB files, 1,024 inputs and outputs, a million steps, 1,000 units: far above
    /// anything the paper or Ring's benchmarks need (at most 5 units in the paper, 40 under
    /// Ring's Reber cap, about 52 for gap 24, under 100 on the embedded Reber grammar).
    pub const DEFAULT: Limits = Limits {
        max_file_bytes: 64 << 20,
        max_width: 1024,
        max_steps: 1_000_000,
        max_units: 1000,
    };

    /// The growth configuration with the unit cap applied: the lower of its own and ours.
    pub fn cap_growth(&self, mut growth: crate::GrowthConfig) -> crate::GrowthConfig {
        growth.max_units = Some(
            growth
                .max_units
                .map_or(self.max_units, |own| own.min(self.max_units)),
        );
        growth
    }

    /// Refuses a file over the size limit before anything is decoded from it.
    pub fn check_size(&self, file: &str, len: u64) -> Result<(), InputError> {
        if len > self.max_file_bytes {
            return Err(InputError::file(
                file,
                format!(
                    "the file has {len} bytes, over the limit of {} (raise it with --max-file-mib)",
                    self.max_file_bytes
                ),
            ));
        }
        Ok(())
    }
}

impl Default for Limits {
    fn default() -> Self {
        Limits::DEFAULT
    }
}

/// What is wrong with a user's file, and where. Control characters in the message and the
/// name are escaped when it is built, so that a file cannot write to the terminal through it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputError {
    /// The file's name as the user gave it, control characters escaped.
    pub file: String,
    /// 1-based line and column (in characters), where the problem has a place.
    pub place: Option<(usize, usize)>,
    /// What is wrong, control characters escaped.
    pub message: String,
}

impl InputError {
    /// A problem at `line`, `col` of `file`.
    pub fn at(file: &str, (line, col): (usize, usize), message: impl AsRef<str>) -> Self {
        InputError {
            file: text::escape_controls(file),
            place: Some((line, col)),
            message: text::escape_controls(message.as_ref()),
        }
    }

    /// A problem of the file as a whole.
    pub fn file(file: &str, message: impl AsRef<str>) -> Self {
        InputError {
            file: text::escape_controls(file),
            place: None,
            message: text::escape_controls(message.as_ref()),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.place {
            Some((line, col)) => write!(f, "{}:{line}:{col}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for InputError {}
