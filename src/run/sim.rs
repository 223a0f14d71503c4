//! `tth sim`'s work: the teacher drives the maze's optimal path and the learner follows with
//! its trained senses.

use crate::error::RunError;
use crate::fsio::read_input;
use crate::khepera_run::load_senses;
use crate::progress::Progress;
use std::path::PathBuf;
use tth_input::Limits;
use tth_khepera::SimConfig;
use tth_khepera::imitation::{ImitationConfig, ImitationRun, Sensing, run_imitation};
use tth_khepera::senses::SavedSenses;
use tth_maze::Maze;

/// One imitation run to make: the maze file, the senses (a file written by `tth perception`,
/// or the built-in ones), the seed and the noise, and the limits the files are read under.
#[derive(Debug, Clone)]
pub struct SimRequest {
    pub maze: PathBuf,
    pub perception: Option<PathBuf>,
    pub seed: u64,
    pub noise: bool,
    pub limits: Limits,
}

/// What the run found: the maze, the senses it used and the imitation run.
#[derive(Debug)]
pub struct SimOutcome {
    pub maze: Maze,
    pub seed: u64,
    pub noise: bool,
    pub senses: SavedSenses,
    pub run: ImitationRun,
}

/// Reads the maze and the senses and runs the imitation; `progress` hears of its start and
/// its end (one step: the run is one imitation).
pub fn run_sim(
    request: &SimRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<SimOutcome, RunError> {
    let limits = &request.limits;
    let shown = request.maze.display().to_string();
    let bytes = read_input(&request.maze, limits.max_file_bytes)?;
    let (maze, _) = tth_maze::input::load(&shown, &bytes, limits)
        .map_err(|e| RunError::BadInput(e.to_string()))?;
    let sim = SimConfig::with_noise(request.noise);
    progress(Progress::new(0, 1, "imitation"));
    let senses = load_senses(request.perception.as_deref(), limits)?;
    let run = run_imitation(
        &maze,
        &sim,
        &ImitationConfig::default(),
        Sensing::Trained(&senses.senses),
        request.seed,
        false,
    )
    .ok_or_else(|| RunError::Failure(format!("{shown}: the imitation run could not start")))?;
    progress(Progress::new(1, 1, "imitation"));
    Ok(SimOutcome {
        maze,
        seed: request.seed,
        noise: request.noise,
        senses,
        run,
    })
}
