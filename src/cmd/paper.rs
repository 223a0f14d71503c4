//! `tth paper`: not wired yet; see the issue that builds it.

use super::CliError;
use clap::Args;

#[derive(Debug, Args)]
pub struct PaperArgs {}

pub fn run(_args: PaperArgs) -> Result<(), CliError> {
    Err(CliError::Failure(
        "tth paper is not available in this build yet".into(),
    ))
}
