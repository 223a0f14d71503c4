//! `tth fit --data FILE`: trains a TTH on the user's sequences and reports what happened.
//! `--save`/`--resume` checkpoint the whole run, so that training k epochs, saving, resuming
//! and training N-k more gives the same network and report as N epochs straight; `--prune`
//! removes negligible units after training; `--export-json` and `--svg` describe the network.

use super::CliError;
use crate::ckptfile::{load_checkpoint, save_checkpoint};
use crate::fsio::{Files, read_input, write_atomic};
use crate::limits::LimitArgs;
use crate::render::network_svg::network_svg;
use clap::{Args, ValueEnum};
use serde::Serialize;
use std::path::{Path, PathBuf};
use tth_core::prune::replay_of;
use tth_core::{
    Checkpoint, CreatedUnit, Dataset, EpochRecord, PruneReport, PruneRule, StreamMode,
    SupervisedTrainer, TrainReport, TrainState, TrainerConfig, Tth, TthError, UpdateMode,
};
use tth_input::Limits;
use tth_maze::{Action, Sensation};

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

/// What `--prune` did, and the network's behaviour on the data before and after.
#[derive(Debug, Serialize)]
struct Pruning {
    #[serde(flatten)]
    report: PruneReport,
    wrong_steps_before: usize,
    wrong_steps_after: usize,
    sse_before: f64,
    sse_after: f64,
}

pub fn run(args: FitArgs) -> Result<(), CliError> {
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
    let limits = args.limits.limits();
    let data = load_dataset(&args.data, &limits)?;
    let Checkpoint {
        network: mut net,
        trainer: saved_trainer,
        train_state: mut state,
        rngs,
    } = match &args.resume {
        Some(path) => resumed(path, &args.data, &data, &limits)?,
        None => {
            let file = match &args.config {
                Some(path) => Some((
                    path.display().to_string(),
                    read_input(path, limits.max_file_bytes)?,
                )),
                None => None,
            };
            let config = tth_input::config::load(
                file.as_ref()
                    .map(|(name, bytes)| (name.as_str(), bytes.as_slice())),
                &limits,
                (data.inputs, data.outputs),
            )
            .map_err(|e| CliError::BadInput(e.to_string()))?;
            let network = config
                .build()
                .map_err(|e| CliError::BadInput(e.to_string()))?;
            Checkpoint {
                network,
                trainer: TrainerConfig::default(),
                train_state: TrainState::default(),
                rngs: Vec::new(),
            }
        }
    };
    if args.paper_names && (net.inputs() != 4 || net.outputs() != 4) {
        return Err(CliError::BadInput(format!(
            "--paper-names needs 4 inputs and 4 outputs; the network has {} and {}",
            net.inputs(),
            net.outputs()
        )));
    }
    let trainer = SupervisedTrainer::new(TrainerConfig {
        max_epochs: args.epochs,
        tolerance: args.tolerance.unwrap_or(saved_trainer.tolerance),
        stream: match args.stream {
            Some(Stream::Reset) => StreamMode::ResetPerSequence,
            Some(Stream::Continuous) => StreamMode::Continuous,
            None => saved_trainer.stream,
        },
        update: match args.update {
            Some(Update::Online) => UpdateMode::Online,
            Some(Update::PerSequence) => UpdateMode::PerSequence,
            Some(Update::PerSequenceMean) => UpdateMode::PerSequenceMean,
            None => saved_trainer.update,
        },
        stop_when_converged: true,
    });
    let mut report = trainer
        .train(&mut net, &data, &mut state, |_| {})
        .map_err(|e| match e.error {
            TthError::Diverged { .. } | TthError::Divergence { .. } => {
                CliError::Failure(format!("{}: {e}", args.data.display()))
            }
            other => CliError::BadInput(format!("{}: {other}", args.data.display())),
        })?;
    let pruned = match args.prune {
        Some(tolerance) => Some(prune(&mut net, &trainer, &data, tolerance, &mut report)?),
        None => None,
    };
    let unit_cap = net.config().growth.max_units;
    let unit_cap_reached = report.refused_growth > 0;
    print_report(&report, &data, net.input_width(), unit_cap);
    if let Some(p) = &pruned {
        print_pruning(p);
    }
    if let Some(path) = &args.save {
        let checkpoint = Checkpoint {
            network: net.clone(),
            trainer: trainer.config.clone(),
            train_state: state.clone(),
            rngs,
        };
        save_checkpoint(path, &checkpoint)?;
    }
    export(&net, &args)?;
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
            unit_cap,
            unit_cap_reached,
            created: &report.created,
            history: &state.history,
            pruned: pruned.as_ref(),
        };
        write_json(path, &json)?;
    }
    Ok(())
}

/// Reads and checks a data file.
pub fn load_dataset(path: &Path, limits: &Limits) -> Result<Dataset, CliError> {
    let bytes = read_input(path, limits.max_file_bytes)?;
    tth_input::data::load(&path.display().to_string(), &bytes, limits)
        .map_err(|e| CliError::BadInput(e.to_string()))
}

/// The run saved in `path`, checked against the data it is to continue on; the unit cap of
/// this run applies from here on.
fn resumed(
    path: &Path,
    data_path: &Path,
    data: &Dataset,
    limits: &Limits,
) -> Result<Checkpoint, CliError> {
    let mut checkpoint = load_checkpoint(path, limits)?;
    let growth = limits.cap_growth(checkpoint.network.config().growth.clone());
    checkpoint
        .network
        .set_growth(growth)
        .map_err(|e| CliError::BadInput(format!("{}: {e}", path.display())))?;
    tth_input::data::check_fits(
        &data_path.display().to_string(),
        data,
        &path.display().to_string(),
        &checkpoint.network,
    )
    .map_err(|e| CliError::BadInput(e.to_string()))?;
    Ok(checkpoint)
}

/// Prunes on the data's inputs and re-judges the pruned network, so that the report's
/// outputs and verdict are those of the network that is saved and exported.
fn prune(
    net: &mut Tth,
    trainer: &SupervisedTrainer,
    data: &Dataset,
    tolerance: f64,
    report: &mut TrainReport,
) -> Result<Pruning, CliError> {
    let rule = PruneRule::OutputEffect { tolerance };
    let pruned = net
        .prune(&rule, &replay_of(data))
        .map_err(|e| CliError::Failure(format!("pruning failed: {e}")))?;
    let before = std::mem::replace(
        &mut report.final_evaluation,
        trainer
            .evaluate(net, data)
            .map_err(|e| CliError::Failure(e.to_string()))?,
    );
    report.converged = report.final_evaluation.converged;
    report.high_level_units = net.high_level_units();
    report.max_height = net.max_height();
    Ok(Pruning {
        report: pruned,
        wrong_steps_before: before.wrong_steps,
        wrong_steps_after: report.final_evaluation.wrong_steps,
        sse_before: before.sse,
        sse_after: report.final_evaluation.sse,
    })
}

fn print_pruning(p: &Pruning) {
    outln!(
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
        outln!(
            "  removed unit {} on weight {} <- input {}{above}: {:?}",
            unit.number,
            unit.modified.0,
            unit.modified.1,
            unit.reason
        );
    }
}

/// The network for people: JSON and the SVG diagram.
fn export(net: &Tth, args: &FitArgs) -> Result<(), CliError> {
    let record = net.export();
    if let Some(path) = &args.export_json {
        write_json(path, &record)?;
    }
    if let Some(path) = &args.svg {
        let (inputs, outputs): (Vec<String>, Vec<String>) = if args.paper_names {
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
        write_atomic(path, network_svg(&record, &inputs, &outputs).as_bytes())?;
    }
    Ok(())
}

fn write_json(path: &Path, value: &impl Serialize) -> Result<(), CliError> {
    let mut text = serde_json::to_string_pretty(value)
        .map_err(|e| CliError::Failure(format!("cannot encode {}: {e}", path.display())))?;
    text.push('\n');
    write_atomic(path, text.as_bytes())
}

/// `width` is the network's input width (inputs and bias): the paper numbers units after it.
fn print_report(report: &TrainReport, data: &tth_core::Dataset, width: usize, cap: Option<usize>) {
    outln!(
        "epochs {}  converged {}  high-level units {}  max height {}",
        report.epochs,
        if report.converged { "yes" } else { "no" },
        report.high_level_units,
        report.max_height
    );
    for unit in &report.created {
        outln!(
            "  epoch {:>3}: unit {} on {} (height {})",
            unit.epoch,
            unit.event.node.unit_number(width),
            unit.event.link.numbered(width),
            unit.event.height
        );
    }
    if report.refused_growth > 0 {
        let cap = cap.map_or(String::new(), |c| format!(" of {c} units"));
        note!(
            "the unit cap{cap} was reached and refused {} creations; the network may be too \
             small (raise it with --max-units or the configuration's growth.max_units)",
            report.refused_growth
        );
    }
    for (s, (seq, outs)) in data
        .sequences
        .iter()
        .zip(&report.final_evaluation.outputs)
        .enumerate()
    {
        outln!("sequence {}", s + 1);
        for (t, (step, out)) in seq.iter().zip(outs).enumerate() {
            let fmt = |v: &[f64]| {
                v.iter()
                    .map(|x| format!("{x:5.2}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            };
            outln!("  t={:<3} In  {}", t + 1, fmt(&step.input));
            outln!("        Out {}", fmt(out));
        }
    }
    if !report.converged {
        note!(
            "not converged after {} epochs (raise --epochs or check the data)",
            report.epochs
        );
    }
}
