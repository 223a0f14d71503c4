//! `tth paper --env abstract --add-sense`: the paper's three phases on the maze grids, with a
//! sensation added before adaptation where the two mazes' demonstrations conflict
//! (`tth_path::sensed`).

use super::inputs::{paper_grids, phases_config};
use super::request::{DEFAULT_SEED, PaperRequest};
use crate::error::RunError;
use crate::out_dir::{HeldDir, lock_dir};
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::{AddedSense, TrialRule};
use tth_path::sensed::PaperWithSense;
use tth_rl::phases::Preset;

/// A finished run with a sensation added: the paper's outcome with the sense's part, the rule
/// and preset it ran under, and the output directory it holds until its files are written.
#[derive(Debug)]
pub struct SensedOutcome {
    pub run: PaperWithSense,
    pub rule: TrialRule,
    pub preset: Preset,
    pub lock: Option<HeldDir>,
}

/// Runs the paper on the grids with `sense` added at a conflict.
pub fn run_sensed(request: &PaperRequest, sense: AddedSense) -> Result<SensedOutcome, RunError> {
    let limits = &request.limits;
    let config = phases_config(request.preset, limits)?;
    let (original, changed) = paper_grids(request)?;
    let lock = request.out.as_deref().map(lock_dir).transpose()?;
    let timing = grid_timing(&KheperaSetup::default().sim, original.cell_mm);
    let seed = request.seed.unwrap_or(DEFAULT_SEED);
    let mut run = tth_path::sensed::run_paper_with_sense(
        &original,
        &changed,
        sense,
        (request.rule, timing),
        &config,
        seed,
    )
    .map_err(|e| RunError::Failure(format!("the run failed: {e}")))?
    .ok_or_else(|| RunError::BadInput("a maze has no way from the start to a goal".into()))?;
    run.report.preset = Some(request.preset.name().to_string());
    Ok(SensedOutcome {
        run,
        rule: request.rule,
        preset: request.preset,
        lock,
    })
}
