//! `tth predict --model FILE --data FILE`: runs a saved network over sequences (each from reset
//! activations, or as one stream if the model was trained so) and prints its outputs per step.
//! Targets in the data are optional; where present the outputs are judged as `tth fit` does.
//! The flags make a [`PredictRequest`], the library's [`run_predict`] does the work,
//! [`render_predict`] shows it.

use super::{CliError, Format};
use crate::limits::LimitArgs;
use clap::Args;
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;
use tth::fsio::{Files, write_atomic};
use tth::run::predict::{PredictOutcome, PredictRequest, run_predict};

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

/// The request of the flags and the JSON file to write, checked (no output on an input).
fn request(args: PredictArgs) -> Result<(PredictRequest, Option<PathBuf>), CliError> {
    Files::default()
        .read("--model", Some(&args.model))
        .read("--data", Some(&args.data))
        .write("--json", args.json.as_deref())
        .check()?;
    let request = PredictRequest {
        limits: args.limits.limits(),
        model: args.model,
        data: args.data,
        tolerance: args.tolerance,
    };
    Ok((request, args.json))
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

/// The outputs per step and the verdict (text), or the `--json` report.
fn render_predict(o: &PredictOutcome, format: Format) -> Result<String, CliError> {
    let targeted_steps = o.targeted_steps();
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
    let (request, json) = request(args)?;
    let outcome = run_predict(&request, &mut |_| {})?;
    out!("{}", render_predict(&outcome, Format::Text)?);
    if let Some(path) = &json {
        write_atomic(path, render_predict(&outcome, Format::Json)?.as_bytes())?;
    }
    Ok(())
}
