//! `tth fit`: not wired yet; see the issue that builds it.

use super::CliError;
use clap::Args;

#[derive(Debug, Args)]
pub struct FitArgs {}

pub fn run(_args: FitArgs) -> Result<(), CliError> {
    Err(CliError::Failure(
        "tth fit is not available in this build yet".into(),
    ))
}
