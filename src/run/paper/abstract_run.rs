//! `tth paper --env abstract`: the three phases on the decision-level path tasks, task files
//! or maze grids reduced to their optimal path's events (the paper's Fig. 1 and Fig. 5 tasks
//! by default).

use super::inputs::{paper_grids, phases_config, read_task};
use super::request::{DEFAULT_SEED, PaperRequest};
use crate::error::RunError;
use crate::out_dir::{HeldDir, lock_dir};
use tth_khepera::paper::KheperaSetup;
use tth_khepera::run::grid_timing;
use tth_maze::fewest::demonstration;
use tth_maze::path_events;
use tth_maze::{Maze, TrialRule};
use tth_path::PathTask;
use tth_path::paper::{run_paper, run_paper_on_grid};
use tth_rl::phases::PhasesOutcome;
use tth_rl::preset::Preset;
use tth_rl::report::{PaperFewest, PaperReport};

/// A finished abstract run: its outcome and report, the rule and preset it ran under, and the
/// output directory it holds until its files are written.
#[derive(Debug)]
pub struct AbstractOutcome {
    pub outcome: PhasesOutcome,
    pub report: PaperReport,
    pub rule: TrialRule,
    pub preset: Preset,
    pub lock: Option<HeldDir>,
}

/// The two tasks of a run: task files for the rule without progress, grids for the paper's.
enum Inputs {
    Tasks(PathTask, PathTask),
    Grids(Maze, Maze),
}

/// The tasks the request names (or the paper's), read and checked before the run starts.
fn inputs(request: &PaperRequest) -> Result<Inputs, RunError> {
    let limits = &request.limits;
    if request.rule == TrialRule::NoProgress {
        // The decision-level task, as before the grid: any wrong action ends the trial.
        let original = match &request.maze {
            Some(p) => read_task(p, limits)?.0,
            None => PathTask::fig1(),
        };
        let changed = match &request.changed {
            Some(p) => read_task(p, limits)?.0,
            None => PathTask::fig5(),
        };
        return Ok(Inputs::Tasks(original, changed));
    }
    let (original, changed) = paper_grids(request)?;
    Ok(Inputs::Grids(original, changed))
}

/// The fewest units for the two tasks' taught paths (the grids' planner paths: a grid without a
/// way to a goal has stopped the run before).
fn fewest(inputs: &Inputs) -> PaperFewest {
    let demos = match inputs {
        Inputs::Tasks(original, changed) => [original.demonstration(), changed.demonstration()],
        Inputs::Grids(original, changed) => {
            [original, changed].map(|m| demonstration(&path_events(m).unwrap_or_default()))
        }
    };
    PaperFewest::of(&demos[0], &demos[1])
}

/// Runs the three phases on the decision-level tasks.
pub fn run_abstract(request: &PaperRequest) -> Result<AbstractOutcome, RunError> {
    let rule = request.rule;
    let config = phases_config(request.preset, &request.limits)?;
    let seed = request.seed.unwrap_or(DEFAULT_SEED);
    let inputs = inputs(request)?;
    let lock = request.out.as_deref().map(lock_dir).transpose()?;
    let run = match &inputs {
        Inputs::Tasks(original, changed) => run_paper(original, changed, &config, seed).map(Some),
        Inputs::Grids(original, changed) => {
            let timing = grid_timing(&KheperaSetup::default().sim, original.cell_mm);
            run_paper_on_grid(original, changed, rule, timing, &config, seed)
        }
    };
    let (outcome, mut report) = run
        .map_err(|e| RunError::Failure(format!("the run failed: {e}")))?
        .ok_or_else(|| RunError::BadInput("the maze has no way from the start to a goal".into()))?;
    report.trial_rule = Some(rule.name().to_string());
    report.preset = Some(request.preset.name().to_string());
    report.fewest = Some(fewest(&inputs));
    Ok(AbstractOutcome {
        outcome,
        report,
        rule,
        preset: request.preset,
        lock,
    })
}
