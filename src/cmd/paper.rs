//! `tth paper`: the paper's three phases (imitation, bootstrapping by Q-learning, continual
//! adaptation to a changed task), printed as the paper's tables (Figs. 2, 3 and 6).
//!
//! `--env abstract` runs them on the decision-level path tasks (`data/tasks/*.json`, the
//! paper's Fig. 1 and Fig. 5 tasks by default); `--env khepera` needs the simulator.

use super::CliError;
use crate::fsio::{read_text, write_atomic};
use clap::{Args, ValueEnum};
use std::path::{Path, PathBuf};
use tth_adapters::path::PathTask;
use tth_adapters::path::paper::run_paper;
use tth_rl::phases::PhasesConfig;
use tth_rl::report::PaperReport;

/// Where the learner lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EnvKind {
    /// The simulated Khepera robot in a maze.
    Khepera,
    /// The decision-level task: the maze reduced to its decision points.
    Abstract,
}

#[derive(Debug, Args)]
pub struct PaperArgs {
    /// The original task (with --env abstract: a task file, as data/tasks/fig1.json).
    #[arg(long, value_name = "FILE")]
    maze: Option<PathBuf>,
    /// The changed task adapted to in the last phase (default: the paper's Fig. 5).
    #[arg(long, value_name = "FILE")]
    changed: Option<PathBuf>,
    /// The simulator or the decision-level abstraction.
    #[arg(long, value_enum, default_value = "khepera")]
    env: EnvKind,
    /// Seeds every random choice.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Writes report.json and tables.txt into this directory.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Writes the JSON report to this file.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// Resumes a run from its checkpoints.
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,
}

/// Reads a task file; grid mazes need the simulator's reader, which this command does not
/// have yet.
fn read_task(path: &Path) -> Result<PathTask, CliError> {
    let text = read_text(path)?;
    if !text.trim_start().starts_with('{') {
        return Err(CliError::BadInput(format!(
            "{}:1:1: not a task file (JSON, as data/tasks/fig1.json); maze grids need \
             --env khepera",
            path.display()
        )));
    }
    PathTask::parse(&text, &path.display().to_string())
        .map_err(|e| CliError::BadInput(e.to_string()))
}

pub fn run(args: PaperArgs) -> Result<(), CliError> {
    if args.env == EnvKind::Khepera {
        return Err(CliError::Failure(
            "tth paper --env khepera is not available yet (the simulator is not in this \
             build); use --env abstract"
                .into(),
        ));
    }
    if args.resume.is_some() {
        return Err(CliError::BadInput(
            "--resume is not supported with --env abstract (a run takes well under a second)"
                .into(),
        ));
    }
    let original = match &args.maze {
        Some(p) => read_task(p)?,
        None => PathTask::fig1(),
    };
    let changed = match &args.changed {
        Some(p) => read_task(p)?,
        None => PathTask::fig5(),
    };
    let config = PhasesConfig::default();
    let (outcome, report) = run_paper(&original, &changed, &config, args.seed)
        .map_err(|e| CliError::Failure(format!("the run failed: {e}")))?;
    let text = PaperReport::text(&outcome, &report);
    let json = serde_json::to_string_pretty(&report)
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
    if let Some(path) = &args.json {
        write_atomic(path, json.as_bytes())?;
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).map_err(|e| {
            CliError::Failure(format!(
                "{}: cannot create the directory: {e}",
                dir.display()
            ))
        })?;
        write_atomic(&dir.join("report.json"), json.as_bytes())?;
        write_atomic(&dir.join("tables.txt"), text.as_bytes())?;
    }
    print!("{text}");
    Ok(())
}
