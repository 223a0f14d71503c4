//! One folder per subcommand (one file for the smallest): its flags make a typed request
//! (`request.rs`), the library's `tth::run::*` runs the request and returns an outcome, and
//! the outcome is rendered as text, JSON or SVG (`render.rs`); the command's `mod.rs` joins
//! them, prints the outcome's notes, writes the files and prints. This module holds what they share: the error that
//! decides the exit code (the one mapping, [`exit_code`]) and the formats a rendering takes.

pub mod bench_rl;
pub mod fit;
pub mod maze;
pub mod paper;
pub mod perception;
pub mod predict;
mod runs_table;
pub mod sequences;
pub mod sim;
pub mod sweep;

/// What a command's outcome is rendered as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// For the person at the terminal (standard output, `tables.txt`).
    Text,
    /// For programs (`--json` and the reports docs/reference/reports.md describes).
    Json,
    /// A picture.
    Svg,
}

/// Why a command failed, and so which exit code it ends with: the library's [`RunError`]
/// (bad input or another failure), which the binary's commands return too.
pub use tth::RunError as CliError;

/// The exit code of a failure: 2 for bad input (a file, a flag, a parameter), 1 for anything
/// else. The one mapping from errors to exit codes.
pub fn exit_code(err: &CliError) -> u8 {
    match err {
        CliError::BadInput(_) => 2,
        CliError::Failure(_) => 1,
    }
}

/// Runs use the seeds `seed, seed + 1, ..., seed + runs - 1` (`runs` at least 1): past the
/// largest seed the range would wrap and report 0 of 0 runs, so it is refused.
pub(crate) fn check_seed_range(seed: u64, runs: u64) -> Result<(), CliError> {
    if seed.checked_add(runs.saturating_sub(1)).is_none() {
        return Err(CliError::BadInput(format!(
            "--seed {seed} with --runs {runs}: the last run's seed would pass {} (the largest seed)",
            u64::MAX
        )));
    }
    Ok(())
}
