//! The flags of `tth sim` and the request they make.

use crate::cmd::CliError;
use crate::limits::LimitArgs;
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use tth::fsio::Files;
use tth::run::sim::SimRequest;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Switch {
    On,
    Off,
}

#[derive(Debug, Args)]
pub struct SimArgs {
    /// The maze file (format in the documentation: header, `---`, grid of # . S G L).
    #[arg(long)]
    pub maze: PathBuf,
    /// Seeds every random choice of the simulator.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The learner's trained senses (written by `tth perception`; default: the built-in ones,
    /// trained with seed 1).
    #[arg(long, value_name = "FILE")]
    pub perception: Option<PathBuf>,
    /// Writes the events and measurements as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Writes a picture of the maze and both robots' trajectories.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Motor and sensor noise.
    #[arg(long, value_enum, default_value_t = Switch::On)]
    pub noise: Switch,
    #[command(flatten)]
    pub limits: LimitArgs,
}

/// The files `tth sim` writes.
#[derive(Debug)]
pub struct SimOutputs {
    pub json: Option<PathBuf>,
    pub svg: Option<PathBuf>,
}

/// The request of the flags and the files to write, checked (no output on an input).
pub fn request(args: SimArgs) -> Result<(SimRequest, SimOutputs), CliError> {
    let request = SimRequest {
        limits: args.limits.limits(),
        noise: args.noise == Switch::On,
        maze: args.maze,
        perception: args.perception,
        seed: args.seed,
    };
    let outputs = SimOutputs {
        json: args.json,
        svg: args.svg,
    };
    Files::default()
        .read("--maze", Some(&request.maze))
        .read("--perception", request.perception.as_deref())
        .write("--json", outputs.json.as_deref())
        .write("--svg", outputs.svg.as_deref())
        .check()?;
    Ok((request, outputs))
}
