//! `tth predict --model FILE --data FILE`: runs a saved network over sequences (each from reset
//! activations, or as one stream if the model was trained so) and prints its outputs per step.
//! Targets in the data are optional; where present the outputs are judged as `tth fit` does.

use super::CliError;
use super::fit::load_dataset;
use crate::ckptfile::load_model;
use crate::fsio::{Files, write_atomic};
use crate::limits::LimitArgs;
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;
use tth_core::{SupervisedTrainer, TrainerConfig};

#[derive(Debug, Args)]
pub struct PredictArgs {
    /// A checkpoint written by `tth fit --save`, or a network saved alone by the library.
    #[arg(long)]
    pub model: PathBuf,
    /// The sequences to run (the `tth fit` format; targets may be null).
    #[arg(long)]
    pub data: PathBuf,
    /// Judge outputs against targets with this tolerance [default: the model's].
    #[arg(long, value_parser = crate::flags::positive)]
    pub tolerance: Option<f64>,
    /// Write the outputs as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    #[command(flatten)]
    pub limits: LimitArgs,
}

/// The `--json` report: the outputs of every step of every sequence, and the verdict on the
/// steps that have targets.
#[derive(Debug, Serialize)]
struct PredictReport<'a> {
    outputs: &'a [Vec<Vec<f64>>],
    targeted_steps: usize,
    wrong_steps: usize,
    sse: f64,
    high_level_units: usize,
}

pub fn run(args: PredictArgs) -> Result<(), CliError> {
    Files::default()
        .read("--model", Some(&args.model))
        .read("--data", Some(&args.data))
        .write("--json", args.json.as_deref())
        .check()?;
    let limits = args.limits.limits();
    let (net, trainer) = load_model(&args.model, &limits)?;
    let data = load_dataset(&args.data, &limits)?;
    let net = &net;
    tth_input::data::check_fits(
        &args.data.display().to_string(),
        &data,
        &args.model.display().to_string(),
        net,
    )
    .map_err(|e| CliError::BadInput(e.to_string()))?;
    let judge = SupervisedTrainer::new(TrainerConfig {
        tolerance: args.tolerance.unwrap_or(trainer.tolerance),
        ..trainer
    });
    let eval = judge.evaluate(net, &data).map_err(|e| match e {
        tth_core::TthError::Divergence { .. } => CliError::Failure(format!(
            "{} on {}: {e}",
            args.model.display(),
            args.data.display()
        )),
        other => CliError::BadInput(format!("{}: {other}", args.data.display())),
    })?;
    let targeted_steps = data
        .sequences
        .iter()
        .flatten()
        .filter(|s| s.target.is_some())
        .count();
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:7.4}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    for (s, (seq, outs)) in data.sequences.iter().zip(&eval.outputs).enumerate() {
        outln!("sequence {}", s + 1);
        for (t, (step, out)) in seq.iter().zip(outs).enumerate() {
            outln!("  t={:<3} In  {}", t + 1, fmt(&step.input));
            outln!("        Out {}", fmt(out));
        }
    }
    if targeted_steps > 0 {
        outln!(
            "wrong steps {} of {} targeted (tolerance {})",
            eval.wrong_steps,
            targeted_steps,
            judge.config.tolerance
        );
    }
    if let Some(path) = &args.json {
        let report = PredictReport {
            outputs: &eval.outputs,
            targeted_steps,
            wrong_steps: eval.wrong_steps,
            sse: eval.sse,
            high_level_units: net.high_level_units(),
        };
        let mut text = serde_json::to_string_pretty(&report)
            .map_err(|e| CliError::Failure(format!("cannot encode {}: {e}", path.display())))?;
        text.push('\n');
        write_atomic(path, text.as_bytes())?;
    }
    Ok(())
}
