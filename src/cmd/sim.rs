//! `tth sim`: not wired yet; see the issue that builds it.

use super::CliError;
use clap::Args;

#[derive(Debug, Args)]
pub struct SimArgs {}

pub fn run(_args: SimArgs) -> Result<(), CliError> {
    Err(CliError::Failure(
        "tth sim is not available in this build yet".into(),
    ))
}
