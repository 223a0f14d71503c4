//! `tth predict --model FILE --data FILE`: runs a saved network over sequences (each from reset
//! activations, or as one stream if the model was trained so) and prints its outputs per step.
//! Targets in the data are optional; where present the outputs are judged as `tth fit` does.
//! Small enough for one file: [`PredictRequest`], [`run_predict`] and [`render_predict`].

use super::{CliError, Format};
use crate::limits::LimitArgs;
use clap::Args;
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;
use tth::ckptfile::load_model;
use tth::fsio::{Files, write_atomic};
use tth::run::fit::load_dataset;
use tth_core::{Dataset, Evaluation, SupervisedTrainer, TrainerConfig};
use tth_input::Limits;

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

/// A model to run over data, judged with a tolerance (or its own).
struct PredictRequest {
    model: PathBuf,
    data: PathBuf,
    tolerance: Option<f64>,
    json: Option<PathBuf>,
    limits: Limits,
}

impl PredictRequest {
    fn new(args: PredictArgs) -> Result<Self, CliError> {
        Files::default()
            .read("--model", Some(&args.model))
            .read("--data", Some(&args.data))
            .write("--json", args.json.as_deref())
            .check()?;
        Ok(PredictRequest {
            limits: args.limits.limits(),
            model: args.model,
            data: args.data,
            tolerance: args.tolerance,
            json: args.json,
        })
    }
}

/// The outputs of every step, judged where the data has targets.
struct PredictOutcome {
    data: Dataset,
    eval: Evaluation,
    tolerance: f64,
    high_level_units: usize,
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

/// Loads the model and the data (checked to fit each other) and runs one over the other.
fn run_predict(request: &PredictRequest) -> Result<PredictOutcome, CliError> {
    let limits = &request.limits;
    let (net, trainer) = load_model(&request.model, limits)?;
    let data = load_dataset(&request.data, limits)?;
    let (model, shown) = (request.model.display(), request.data.display());
    tth_core::input::data::check_fits(&shown.to_string(), &data, &model.to_string(), &net)
        .map_err(|e| CliError::BadInput(e.to_string()))?;
    let judge = SupervisedTrainer::new(TrainerConfig {
        tolerance: request.tolerance.unwrap_or(trainer.tolerance),
        ..trainer
    });
    let eval = judge.evaluate(&net, &data).map_err(|e| match e {
        tth_core::TthError::Divergence { .. } => {
            CliError::Failure(format!("{model} on {shown}: {e}"))
        }
        other => CliError::BadInput(format!("{shown}: {other}")),
    })?;
    Ok(PredictOutcome {
        data,
        eval,
        tolerance: judge.config.tolerance,
        high_level_units: net.high_level_units(),
    })
}

/// The outputs per step and the verdict (text), or the `--json` report.
fn render_predict(o: &PredictOutcome, format: Format) -> Result<String, CliError> {
    let targeted_steps = o
        .data
        .sequences
        .iter()
        .flatten()
        .filter(|s| s.target.is_some())
        .count();
    match format {
        Format::Text => Ok(text(o, targeted_steps)),
        Format::Json => {
            let report = PredictReport {
                outputs: &o.eval.outputs,
                targeted_steps,
                wrong_steps: o.eval.wrong_steps,
                sse: o.eval.sse,
                high_level_units: o.high_level_units,
            };
            let mut text = serde_json::to_string_pretty(&report)
                .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
            text.push('\n');
            Ok(text)
        }
        Format::Svg => Err(CliError::Failure("predictions have no picture".into())),
    }
}

fn text(o: &PredictOutcome, targeted_steps: usize) -> String {
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:7.4}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut s = String::new();
    for (k, (seq, outs)) in o.data.sequences.iter().zip(&o.eval.outputs).enumerate() {
        let _ = writeln!(s, "sequence {}", k + 1);
        for (t, (step, out)) in seq.iter().zip(outs).enumerate() {
            let _ = writeln!(s, "  t={:<3} In  {}", t + 1, fmt(&step.input));
            let _ = writeln!(s, "        Out {}", fmt(out));
        }
    }
    if targeted_steps > 0 {
        let _ = writeln!(
            s,
            "wrong steps {} of {} targeted (tolerance {})",
            o.eval.wrong_steps, targeted_steps, o.tolerance
        );
    }
    s
}

pub fn run(args: PredictArgs) -> Result<(), CliError> {
    let request = PredictRequest::new(args)?;
    let outcome = run_predict(&request)?;
    out!("{}", render_predict(&outcome, Format::Text)?);
    if let Some(path) = &request.json {
        write_atomic(path, render_predict(&outcome, Format::Json)?.as_bytes())?;
    }
    Ok(())
}
