//! What a paper run reads: the mazes or task files (checked before the long work starts), or
//! the built-in ones, and the preset's parameters under the limit flags.

use super::request::PaperRequest;
use crate::error::RunError;
use crate::fsio::read_input;
use crate::khepera_run::{FIG1_MAZE, FIG5_MAZE};
use std::path::Path;
use tth_input::Limits;
use tth_khepera::paper::MazeText;
use tth_maze::Maze;
use tth_maze::vocab::{Action, Sensation};
use tth_path::PathTask;
use tth_rl::phases::PhasesConfig;
use tth_rl::preset::Preset;

/// Reads a decision-level task: a task file (JSON, as data/tasks/fig1.json), or a maze grid
/// whose optimal path's significant events make the task.
pub fn read_task(path: &Path, limits: &Limits) -> Result<(PathTask, Option<Maze>), RunError> {
    let bytes = read_input(path, limits.max_file_bytes)?;
    tth_path::input::load_with_maze(&path.display().to_string(), &bytes, limits)
        .map_err(|e| RunError::BadInput(e.to_string()))
}

/// The maze of `path` for the grid environment, or the built-in one; a task file is refused
/// (it has only the right path's decisions, not the corridors a wrong turn leads into).
pub fn read_grid(
    path: Option<&Path>,
    flag: &str,
    name: &str,
    builtin: &str,
    limits: &Limits,
) -> Result<Maze, RunError> {
    match path {
        Some(p) => match read_task(p, limits)? {
            (_, Some(maze)) => Ok(maze),
            (_, None) => Err(RunError::BadInput(format!(
                "{}: {flag} is a task file, which has only the right path's decisions; the \
                 paper's trial rule, --add-action and --add-sense need the maze grid (or use \
                 --trial-rule no-progress without them)",
                p.display()
            ))),
        },
        None => tth_maze::input::parse(name, builtin).map_err(|e| RunError::Failure(e.to_string())),
    }
}

/// The grids of `--maze` and `--changed`, or the shipped Figs. 1 and 5.
pub fn paper_grids(request: &PaperRequest) -> Result<(Maze, Maze), RunError> {
    let limits = &request.limits;
    let maze = request.maze.as_deref();
    let original = read_grid(maze, "--maze", "mazes/fig1.maze", FIG1_MAZE, limits)?;
    let changed = request.changed.as_deref();
    let changed = read_grid(changed, "--changed", "mazes/fig5.maze", FIG5_MAZE, limits)?;
    Ok((original, changed))
}

/// The simulated run's two mazes as text (`--maze` and `--changed`, or the paper's Fig. 1 and
/// Fig. 5), for a new run in the simulator with or without a sense added.
pub fn paper_maze_texts(request: &PaperRequest) -> Result<(MazeText, MazeText), RunError> {
    let limits = &request.limits;
    let maze = request.maze.as_deref();
    let original = maze_text(maze, "mazes/fig1.maze", FIG1_MAZE, limits)?;
    let changed = request.changed.as_deref();
    let changed = maze_text(changed, "mazes/fig5.maze", FIG5_MAZE, limits)?;
    Ok((original, changed))
}

/// The maze file the user named (checked), or the built-in one.
pub fn maze_text(
    path: Option<&Path>,
    name: &str,
    builtin: &str,
    limits: &Limits,
) -> Result<MazeText, RunError> {
    Ok(match path {
        Some(p) => {
            let shown = p.display().to_string();
            let bytes = read_input(p, limits.max_file_bytes)?;
            let (_, text) = tth_maze::input::load(&shown, &bytes, limits)
                .map_err(|e| RunError::BadInput(e.to_string()))?;
            MazeText::new(shown, text)
        }
        None => MazeText::new(name, builtin),
    })
}

/// The preset's configuration with the unit cap applied to both networks' growth.
/// Checked by tth-rl's one validation of the settings (the one plans and the Python package
/// use), against the task's four sensations and four actions: a limit flag can take a
/// setting out of range (`--max-units` past the engine's cap).
pub fn phases_config(preset: Preset, limits: &Limits) -> Result<PhasesConfig, RunError> {
    let mut config = preset.config();
    config.network.growth = limits.cap_growth(config.network.growth);
    config.utilities_growth = limits.cap_growth(config.utilities_growth);
    config
        .validate_for(Sensation::ALL.len(), Action::ALL.len())
        .map_err(|e| RunError::BadInput(format!("the {} preset: {e}", preset.name())))?;
    Ok(config)
}
