//! `tth predict`: not wired yet; see the issue that builds it.

use super::CliError;
use clap::Args;

#[derive(Debug, Args)]
pub struct PredictArgs {}

pub fn run(_args: PredictArgs) -> Result<(), CliError> {
    Err(CliError::Failure(
        "tth predict is not available in this build yet".into(),
    ))
}
