//! `tth paper --env abstract --add-sense`: the paper's three phases on the maze grids, with a
//! sensation added before adaptation where the two mazes' demonstrations conflict
//! (`tth_path::sensed`).

use super::inputs::{paper_grids, phases_config};
use super::render::{preset_header, rule_header};
use super::request::PaperRequest;
use crate::cmd::CliError;
use crate::out_dir::lock_dir;
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::AddedSense;

/// Runs the paper on the grids with `sense` added at a conflict, and prints and writes it.
pub fn run_and_publish(request: &PaperRequest, sense: AddedSense) -> Result<(), CliError> {
    let limits = &request.limits;
    let config = phases_config(request.preset, limits)?;
    let (original, changed) = paper_grids(request)?;
    let lock = request.out.as_deref().map(lock_dir).transpose()?;
    let timing = grid_timing(&KheperaSetup::default().sim, original.cell_mm);
    let seed = request.seed.unwrap_or(super::DEFAULT_SEED);
    let mut run = tth_path::sensed::run_paper_with_sense(
        &original,
        &changed,
        sense,
        (request.rule, timing),
        &config,
        seed,
    )
    .map_err(|e| CliError::Failure(format!("the run failed: {e}")))?
    .ok_or_else(|| CliError::BadInput("a maze has no way from the start to a goal".into()))?;
    run.report.preset = Some(request.preset.name().to_string());
    let text = rule_header(request.rule) + &preset_header(request.preset) + &run.text();
    let json = run
        .json()
        .map_err(|e| CliError::Failure(format!("cannot encode the report: {e}")))?;
    super::publish(request, &run.report, &text, &json)?;
    drop(lock);
    Ok(())
}
