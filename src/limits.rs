//! The limits every command takes on what its input files may ask for (see
//! `tth_input::Limits`): they protect by default and can be raised. The file limits
//! ([`FileLimitArgs`]) are every command's; the unit cap joins them ([`LimitArgs`]) for the
//! commands that build their networks from the command line. `tth sweep` takes the file
//! limits only: a sweep's networks are its plan's, and a cap is part of a run (the run id
//! hashes the learner's growth settings), so a plan says it in its learners' growth tables.

use clap::Args;
use tth_input::Limits;

const DEFAULT: Limits = Limits::DEFAULT;

/// The limits on the files a command reads.
#[derive(Debug, Args)]
pub struct FileLimitArgs {
    /// Refuse input files larger than this many MiB.
    #[arg(long, value_name = "MIB", default_value_t = DEFAULT.max_file_bytes >> 20)]
    pub max_file_mib: u64,
    /// Refuse data and networks with more inputs or outputs than this.
    #[arg(long, value_name = "N", default_value_t = DEFAULT.max_width)]
    pub max_width: usize,
    /// Refuse data files with more time steps than this (all sequences together).
    #[arg(long, value_name = "N", default_value_t = DEFAULT.max_steps)]
    pub max_steps: usize,
}

impl FileLimitArgs {
    /// The file limits, with the default unit cap (which the command does not apply).
    pub fn limits(&self) -> Limits {
        Limits {
            max_file_bytes: self.max_file_mib.saturating_mul(1 << 20),
            max_width: self.max_width,
            max_steps: self.max_steps,
            max_units: DEFAULT.max_units,
        }
    }
}

/// The file limits and the unit cap.
#[derive(Debug, Args)]
pub struct LimitArgs {
    #[command(flatten)]
    pub files: FileLimitArgs,
    /// Grow at most this many high-level units (a configuration's lower cap stays); reaching
    /// the cap is reported.
    #[arg(long, value_name = "N", default_value_t = DEFAULT.max_units)]
    pub max_units: usize,
}

impl LimitArgs {
    pub fn limits(&self) -> Limits {
        Limits {
            max_units: self.max_units,
            ..self.files.limits()
        }
    }
}
