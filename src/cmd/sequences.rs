//! `tth sequences`: not wired yet; see the issue that builds it.

use super::CliError;
use clap::Args;

#[derive(Debug, Args)]
pub struct SequencesArgs {}

pub fn run(_args: SequencesArgs) -> Result<(), CliError> {
    Err(CliError::Failure(
        "tth sequences is not available in this build yet".into(),
    ))
}
