//! `tth fit`'s outcome for people (the report and the outputs per step), for programs (the
//! `--json` report, the network's record) and as a picture (the network diagram).

use crate::cmd::{CliError, Format};
use crate::render::network_svg::network_svg;
use serde::Serialize;
use std::fmt::Write;
use tth::run::fit::{FitOutcome, Pruning};
use tth_core::{CreatedUnit, EpochRecord};
use tth_maze::{Action, Sensation};

/// The `--json` report (docs/reference/reports.md): the documented fields first, details after.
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
    /// The cap on high-level units this run had, and whether it was reached.
    unit_cap: Option<usize>,
    unit_cap_reached: bool,
    created: &'a [CreatedUnit],
    history: &'a [EpochRecord],
    #[serde(skip_serializing_if = "Option::is_none")]
    pruned: Option<&'a Pruning>,
}

/// The report in `format`: text for the terminal, the `--json` report, the network diagram.
pub fn render_fit(o: &FitOutcome, format: Format, paper_names: bool) -> Result<String, CliError> {
    match format {
        Format::Text => Ok(text(o)),
        Format::Json => json(&report(o)),
        Format::Svg => Ok(svg(o, paper_names)),
    }
}

/// The trained network as a plain record (`--export-json`).
pub fn network_json(o: &FitOutcome) -> Result<String, CliError> {
    json(&o.net().export())
}

/// What the person at the terminal should know besides: the unit cap reached, no convergence.
pub fn notes(o: &FitOutcome) -> Vec<String> {
    let report = &o.report;
    let mut notes = Vec::new();
    if report.refused_growth > 0 {
        let cap = o
            .net()
            .config()
            .growth
            .max_units
            .map_or(String::new(), |c| format!(" of {c} units"));
        notes.push(format!(
            "the unit cap{cap} was reached and refused {} creations; the network may be too \
             small (raise it with --max-units or the configuration's growth.max_units)",
            report.refused_growth
        ));
    }
    if !report.converged {
        notes.push(format!(
            "not converged after {} epochs (raise --epochs or check the data)",
            report.epochs
        ));
    }
    notes
}

fn report(o: &FitOutcome) -> FitReport<'_> {
    let report = &o.report;
    FitReport {
        epochs: report.epochs,
        converged: report.converged,
        high_level_units: report.high_level_units,
        max_height: report.max_height,
        outputs: &report.final_evaluation.outputs,
        converged_at: report.converged_at,
        sse: report.final_evaluation.sse,
        refused_growth: report.refused_growth,
        unit_cap: o.net().config().growth.max_units,
        unit_cap_reached: report.refused_growth > 0,
        created: &report.created,
        history: &o.checkpoint.train_state.history,
        pruned: o.pruned.as_ref(),
    }
}

fn json(value: &impl Serialize) -> Result<String, CliError> {
    let mut text = serde_json::to_string_pretty(value)
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
    text.push('\n');
    Ok(text)
}

/// The paper's names for a network of four inputs and outputs, or none.
fn svg(o: &FitOutcome, paper_names: bool) -> String {
    let (inputs, outputs): (Vec<String>, Vec<String>) = if paper_names {
        (
            Sensation::ALL
                .iter()
                .map(|s| s.name().to_string())
                .collect(),
            Action::ALL.iter().map(|a| a.name().to_string()).collect(),
        )
    } else {
        (Vec::new(), Vec::new())
    };
    network_svg(&o.net().export(), &inputs, &outputs)
}

/// The units created (numbered as the paper does, after the input width) and every
/// sequence's inputs and outputs, then what pruning did.
fn text(o: &FitOutcome) -> String {
    let report = &o.report;
    let width = o.net().input_width();
    let mut s = format!(
        "epochs {}  converged {}  high-level units {}  max height {}\n",
        report.epochs,
        if report.converged { "yes" } else { "no" },
        report.high_level_units,
        report.max_height
    );
    for unit in &report.created {
        let _ = writeln!(
            s,
            "  epoch {:>3}: unit {} on {} (height {})",
            unit.epoch,
            unit.event.node.unit_number(width),
            unit.event.link.numbered(width),
            unit.event.height
        );
    }
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:5.2}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let outputs = &report.final_evaluation.outputs;
    for (k, (seq, outs)) in o.data.sequences.iter().zip(outputs).enumerate() {
        let _ = writeln!(s, "sequence {}", k + 1);
        for (t, (step, out)) in seq.iter().zip(outs).enumerate() {
            let _ = writeln!(s, "  t={:<3} In  {}", t + 1, fmt(&step.input));
            let _ = writeln!(s, "        Out {}", fmt(out));
        }
    }
    if let Some(p) = &o.pruned {
        pruning(&mut s, p);
    }
    s
}

fn pruning(s: &mut String, p: &Pruning) {
    let _ = writeln!(
        s,
        "pruned: high-level units {} -> {}, wrong steps {} -> {}, sse {:.4} -> {:.4}",
        p.report.units_before,
        p.report.units_after,
        p.wrong_steps_before,
        p.wrong_steps_after,
        p.sse_before,
        p.sse_after
    );
    for unit in &p.report.removed {
        let above = if unit.with_units_above.is_empty() {
            String::new()
        } else {
            format!(" with the units above it {:?}", unit.with_units_above)
        };
        let _ = writeln!(
            s,
            "  removed unit {} on weight {} <- input {}{above}: {:?}",
            unit.number, unit.modified.0, unit.modified.1, unit.reason
        );
    }
}
