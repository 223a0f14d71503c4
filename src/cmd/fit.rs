//! `tth fit --data FILE`: trains a TTH on the user's sequences and reports what happened.

use super::CliError;
use crate::datafile::{load_config, load_dataset};
use crate::fsio::write_atomic;
use clap::{Args, ValueEnum};
use serde::Serialize;
use std::path::PathBuf;
use tth_core::{
    CreatedUnit, EpochRecord, StreamMode, SupervisedTrainer, TrainReport, TrainState,
    TrainerConfig, TthError, UpdateMode,
};

#[derive(Debug, Args)]
pub struct FitArgs {
    /// The sequences to learn (JSON: {"inputs", "outputs", "sequences": [[{"input", "target"}]]}).
    #[arg(long)]
    pub data: PathBuf,
    /// The most epochs to run; training stops early once converged.
    #[arg(long, default_value_t = 100)]
    pub epochs: u64,
    /// Engine parameters (TOML); without it, the paper's imitation parameters.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Converged when every targeted output is within this distance of its target.
    #[arg(long, default_value_t = 0.1)]
    pub tolerance: f64,
    /// Reset activations per sequence, or run each epoch as one stream.
    #[arg(long, value_enum, default_value_t = Stream::Reset)]
    pub stream: Stream,
    /// Apply weight changes after every step, or once per sequence.
    #[arg(long, value_enum, default_value_t = Update::Online)]
    pub update: Update,
    /// Write the report as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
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

/// The `--json` report (interfaces.md): the documented fields first, details after.
#[derive(Debug, Serialize)]
struct FitReport<'a> {
    epochs: u64,
    converged: bool,
    high_level_units: usize,
    max_height: usize,
    outputs: &'a [Vec<Vec<f64>>],
    converged_at: Option<u64>,
    sse: f64,
    refused_growth: u64,
    created: &'a [CreatedUnit],
    history: &'a [EpochRecord],
}

pub fn run(args: FitArgs) -> Result<(), CliError> {
    if !(args.tolerance.is_finite() && args.tolerance > 0.0) {
        return Err(CliError::BadInput(format!(
            "--tolerance must be a positive number, got {}",
            args.tolerance
        )));
    }
    let data = load_dataset(&args.data)?;
    let config = load_config(args.config.as_deref(), &data)?;
    let mut net = config
        .build()
        .map_err(|e| CliError::BadInput(e.to_string()))?;
    let trainer = SupervisedTrainer::new(TrainerConfig {
        max_epochs: args.epochs,
        tolerance: args.tolerance,
        stream: match args.stream {
            Stream::Reset => StreamMode::ResetPerSequence,
            Stream::Continuous => StreamMode::Continuous,
        },
        update: match args.update {
            Update::Online => UpdateMode::Online,
            Update::PerSequence => UpdateMode::PerSequence,
            Update::PerSequenceMean => UpdateMode::PerSequenceMean,
        },
        stop_when_converged: true,
    });
    let mut state = TrainState::default();
    let report = trainer
        .train(&mut net, &data, &mut state, |_| {})
        .map_err(|e| match e {
            TthError::Diverged { .. } => CliError::Failure(e.to_string()),
            other => CliError::BadInput(format!("{}: {other}", args.data.display())),
        })?;
    print_report(&report, &data);
    if let Some(path) = &args.json {
        let json = FitReport {
            epochs: report.epochs,
            converged: report.converged,
            high_level_units: report.high_level_units,
            max_height: report.max_height,
            outputs: &report.final_evaluation.outputs,
            converged_at: report.converged_at,
            sse: report.final_evaluation.sse,
            refused_growth: report.refused_growth,
            created: &report.created,
            history: &state.history,
        };
        let text = serde_json::to_string_pretty(&json)
            .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
        write_atomic(path, text.as_bytes())?;
    }
    Ok(())
}

fn print_report(report: &TrainReport, data: &tth_core::Dataset) {
    println!(
        "epochs {}  converged {}  high-level units {}  max height {}",
        report.epochs,
        if report.converged { "yes" } else { "no" },
        report.high_level_units,
        report.max_height
    );
    for unit in &report.created {
        println!(
            "  epoch {:>3}: unit {} on weight {} <- input {} (height {})",
            unit.epoch,
            data.inputs + unit.event.node as usize,
            data.inputs + unit.event.link.to.0 as usize,
            unit.event.link.from.0,
            unit.event.height
        );
    }
    if report.refused_growth > 0 {
        eprintln!(
            "tth: note: a unit cap refused {} creations; the network may be too small",
            report.refused_growth
        );
    }
    for (s, (seq, outs)) in data
        .sequences
        .iter()
        .zip(&report.final_evaluation.outputs)
        .enumerate()
    {
        println!("sequence {}", s + 1);
        for (t, (step, out)) in seq.iter().zip(outs).enumerate() {
            let fmt = |v: &[f64]| {
                v.iter()
                    .map(|x| format!("{x:5.2}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            };
            println!("  t={:<3} In  {}", t + 1, fmt(&step.input));
            println!("        Out {}", fmt(out));
        }
    }
    if !report.converged {
        eprintln!(
            "tth: note: not converged after {} epochs (raise --epochs or check the data)",
            report.epochs
        );
    }
}
