//! The flags of `tth fit` and the request they make.

use crate::cmd::CliError;
use crate::limits::LimitArgs;
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use tth::fsio::Files;
use tth::run::fit::FitRequest;
use tth_core::{StreamMode, UpdateMode};

#[derive(Debug, Args)]
pub struct FitArgs {
    /// The sequences to learn (JSON: {"inputs", "outputs", "sequences": [[{"input", "target"}]]}).
    #[arg(long)]
    pub data: PathBuf,
    /// The most epochs to run (on a resumed run: the most epochs to add); training stops
    /// early once converged.
    #[arg(long, default_value_t = 100)]
    pub epochs: u64,
    /// Engine parameters (TOML); without it, the paper's imitation parameters. Not with
    /// `--resume`: the checkpoint holds the network's parameters.
    #[arg(long, conflicts_with = "resume")]
    pub config: Option<PathBuf>,
    /// Converged when every targeted output is within this distance of its target
    /// [default: 0.1, or the checkpoint's].
    #[arg(long, value_parser = crate::flags::positive)]
    pub tolerance: Option<f64>,
    /// Reset activations per sequence, or run each epoch as one stream [default: reset, or
    /// the checkpoint's].
    #[arg(long, value_enum)]
    pub stream: Option<Stream>,
    /// Apply weight changes after every step, or once per sequence [default: online, or the
    /// checkpoint's].
    #[arg(long, value_enum)]
    pub update: Option<Update>,
    /// Write the report as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Save the whole run (network, growth statistics, trainer state) to this checkpoint (it
    /// may be the `--resume` checkpoint, continued in place; no other input).
    #[arg(long)]
    pub save: Option<PathBuf>,
    /// Continue the run saved in this checkpoint; `--epochs` counts the epochs to add.
    #[arg(long)]
    pub resume: Option<PathBuf>,
    /// After training, remove high-level units whose removal moves no output over the data's
    /// inputs by more than this (and the units above them); the report lists them.
    #[arg(long, value_parser = crate::flags::non_negative)]
    pub prune: Option<f64>,
    /// Write the trained network as JSON: units, heights, the weight each modifies, weights.
    #[arg(long)]
    pub export_json: Option<PathBuf>,
    /// Draw the trained network as an SVG diagram in the style of the paper's Fig. 2.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Label the diagram's inputs and outputs with the paper's sensations and actions (for
    /// networks of four inputs and four outputs).
    #[arg(long)]
    pub paper_names: bool,
    #[command(flatten)]
    pub limits: LimitArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Stream {
    Reset,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Update {
    Online,
    PerSequence,
    PerSequenceMean,
}

/// The files `tth fit` writes.
#[derive(Debug)]
pub struct FitOutputs {
    pub json: Option<PathBuf>,
    pub save: Option<PathBuf>,
    pub export_json: Option<PathBuf>,
    pub svg: Option<PathBuf>,
}

/// The request of the flags and the files to write, checked (no output on an input;
/// `--save` may continue the `--resume` checkpoint in place).
pub fn request(args: FitArgs) -> Result<(FitRequest, FitOutputs), CliError> {
    Files::default()
        .read("--data", Some(&args.data))
        .read("--config", args.config.as_deref())
        .read("--resume", args.resume.as_deref())
        .write("--json", args.json.as_deref())
        .write("--save", args.save.as_deref())
        .write("--export-json", args.export_json.as_deref())
        .write("--svg", args.svg.as_deref())
        .may_replace("--save", "--resume")
        .check()?;
    let request = FitRequest {
        limits: args.limits.limits(),
        stream: args.stream.map(|s| match s {
            Stream::Reset => StreamMode::ResetPerSequence,
            Stream::Continuous => StreamMode::Continuous,
        }),
        update: args.update.map(|u| match u {
            Update::Online => UpdateMode::Online,
            Update::PerSequence => UpdateMode::PerSequence,
            Update::PerSequenceMean => UpdateMode::PerSequenceMean,
        }),
        data: args.data,
        epochs: args.epochs,
        config: args.config,
        resume: args.resume,
        tolerance: args.tolerance,
        prune: args.prune,
        paper_names: args.paper_names,
    };
    let outputs = FitOutputs {
        json: args.json,
        save: args.save,
        export_json: args.export_json,
        svg: args.svg,
    };
    Ok((request, outputs))
}
