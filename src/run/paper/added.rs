//! `tth paper --env abstract --add-action`: the paper's three phases on the maze grids, then
//! a behaviour added in mid-life (`tth_path::added`) and the maze of `--then` learned with it.

use super::inputs::{paper_grids, phases_config, read_grid};
use super::request::{DEFAULT_SEED, PaperRequest};
use crate::error::RunError;
use crate::out_dir::{HeldDir, lock_dir};
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::{AddedAction, TrialRule};
use tth_path::added::PaperThenAdded;
use tth_rl::preset::Preset;

/// The built-in maze learned after `--add-action`: Fig. 1 started facing its dead end.
const FIG1_BACK_MAZE: &str = include_str!("../../../mazes/fig1-back.maze");

/// A finished run with a behaviour added: the paper's outcome and the mid-life part, the rule
/// and preset it ran under, and the output directory it holds until its files are written.
#[derive(Debug)]
pub struct AddedOutcome {
    pub run: PaperThenAdded,
    pub rule: TrialRule,
    pub preset: Preset,
    pub lock: Option<HeldDir>,
}

/// Runs the paper on the grids under the request's rule, adds `action` and learns `--then`.
pub fn run_added_action(
    request: &PaperRequest,
    action: AddedAction,
) -> Result<AddedOutcome, RunError> {
    let limits = &request.limits;
    let config = phases_config(request.preset, limits)?;
    let (original, changed) = paper_grids(request)?;
    let then = read_grid(
        request.then.as_deref(),
        "--then",
        "mazes/fig1-back.maze",
        FIG1_BACK_MAZE,
        limits,
    )?;
    let lock = request.out.as_deref().map(lock_dir).transpose()?;
    let timing = grid_timing(&KheperaSetup::default().sim, original.cell_mm);
    let seed = request.seed.unwrap_or(DEFAULT_SEED);
    let mut run = tth_path::added::run_paper_then_add_action(
        &original,
        &changed,
        &then,
        action,
        request.rule,
        timing,
        &config,
        seed,
    )
    .map_err(|e| RunError::Failure(format!("the run failed: {e}")))?
    .ok_or_else(|| RunError::BadInput("the maze has no way from the start to a goal".into()))?;
    run.report.preset = Some(request.preset.name().to_string());
    Ok(AddedOutcome {
        run,
        rule: request.rule,
        preset: request.preset,
        lock,
    })
}
