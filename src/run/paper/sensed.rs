//! `tth paper --add-sense`: the paper's three phases with a sensation added before adaptation
//! where the two mazes' demonstrations conflict, on the maze grids (`--env abstract`,
//! `tth_path::sensed`) or in the simulator (`--env khepera`, `tth_khepera::sensed`, read from
//! the robot's odometry; not resumable, no checkpoints).

use super::inputs::{paper_grids, paper_maze_texts, phases_config};
use super::request::{DEFAULT_SEED, EnvKind, PaperRequest};
use crate::error::RunError;
use crate::khepera_run::{cli_error, load_senses};
use crate::out_dir::{HeldDir, lock_dir};
use tth_khepera::env::EnvConfig;
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::{AddedSense, TrialRule};
use tth_path::sensed::PaperWithSense;
use tth_rl::preset::Preset;

/// A finished run with a sensation added: the paper's outcome with the sense's part, the rule
/// and preset it ran under, and the output directory it holds until its files are written.
#[derive(Debug)]
pub struct SensedOutcome {
    pub run: PaperWithSense,
    pub rule: TrialRule,
    pub preset: Preset,
    pub lock: Option<HeldDir>,
}

/// Runs the paper with `sense` added at a conflict, on the grids or in the simulator as the
/// request asks.
pub fn run_sensed(request: &PaperRequest, sense: AddedSense) -> Result<SensedOutcome, RunError> {
    let (mut run, lock) = match request.env {
        EnvKind::Abstract => on_grids(request, sense)?,
        EnvKind::Khepera => simulated(request, sense)?,
    };
    run.report.preset = Some(request.preset.name().to_string());
    Ok(SensedOutcome {
        run,
        rule: request.rule,
        preset: request.preset,
        lock,
    })
}

/// The run and the output directory, held once the inputs are read and before the run.
type Held = (PaperWithSense, Option<HeldDir>);

fn on_grids(request: &PaperRequest, sense: AddedSense) -> Result<Held, RunError> {
    let config = phases_config(request.preset, &request.limits)?;
    let (original, changed) = paper_grids(request)?;
    let lock = request.out.as_deref().map(lock_dir).transpose()?;
    let timing = grid_timing(&KheperaSetup::default().sim, original.cell_mm);
    let seed = request.seed.unwrap_or(DEFAULT_SEED);
    let run = tth_path::sensed::run_paper_with_sense(
        &original,
        &changed,
        sense,
        (request.rule, timing),
        &config,
        seed,
    )
    .map_err(|e| RunError::Failure(format!("the run failed: {e}")))?
    .ok_or_else(|| RunError::BadInput("a maze has no way from the start to a goal".into()))?;
    Ok((run, lock))
}

fn simulated(request: &PaperRequest, sense: AddedSense) -> Result<Held, RunError> {
    let limits = &request.limits;
    let config = phases_config(request.preset, limits)?;
    let (maze, changed) = paper_maze_texts(request)?;
    let saved = load_senses(request.perception.as_deref(), limits)?;
    let lock = request.out.as_deref().map(lock_dir).transpose()?;
    let setup = KheperaSetup {
        env: EnvConfig::for_rule(request.rule),
        ..KheperaSetup::default()
    };
    let seed = request.seed.unwrap_or(DEFAULT_SEED);
    let names = tth_path::paper::vocabulary();
    let mazes = (&maze, &changed);
    let run = tth_khepera::sensed::run_paper_with_sense(
        mazes,
        &setup,
        &config,
        (saved, sense),
        &names,
        seed,
    )
    .map_err(cli_error)?;
    Ok((run, lock))
}
