//! Where a plan's mistakes are placed: the plan file's text and name, so that every error
//! reads `FILE:LINE:COL: what is wrong`, and the one way its files are read.

use std::ops::Range;
use std::path::Path;
use tth_input::{InputError, Limits, text};

/// What is wrong with a plan: the input loaders' error, placed in the plan or in a maze file.
pub type PlanError = InputError;

/// The plan file's text and name, for placing errors.
pub(super) struct Placer<'a> {
    pub(super) file: &'a str,
    pub(super) text: &'a str,
}

impl Placer<'_> {
    pub(super) fn at(&self, span: Range<usize>, message: impl AsRef<str>) -> PlanError {
        InputError::at(
            self.file,
            text::line_col(self.text.as_bytes(), span.start),
            message,
        )
    }

    pub(super) fn file(&self, message: impl AsRef<str>) -> PlanError {
        InputError::file(self.file, message)
    }
}

/// The bytes of a regular file within the size limit (FIFOs, devices and directories refused
/// by name).
pub(super) fn read(path: &Path, limits: &Limits) -> Result<Vec<u8>, PlanError> {
    tth_input::file::read_file(path, limits.max_file_bytes)
}
