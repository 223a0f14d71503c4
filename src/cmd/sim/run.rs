//! `tth sim`'s work: the teacher drives the maze's optimal path and the learner follows with
//! its trained senses.

use super::request::SimRequest;
use crate::cmd::CliError;
use crate::fsio::read_input;
use crate::khepera_run::load_senses;
use tth_khepera::SimConfig;
use tth_khepera::imitation::{ImitationConfig, ImitationRun, Sensing, run_imitation};
use tth_khepera::senses::SavedSenses;
use tth_maze::Maze;

/// What the run found: the maze, the senses it used and the imitation run.
pub struct SimOutcome {
    pub maze: Maze,
    pub seed: u64,
    pub noise: bool,
    pub senses: SavedSenses,
    pub run: ImitationRun,
}

/// Reads the maze and the senses and runs the imitation.
pub fn run_sim(request: &SimRequest) -> Result<SimOutcome, CliError> {
    let limits = &request.limits;
    let shown = request.maze.display().to_string();
    let bytes = read_input(&request.maze, limits.max_file_bytes)?;
    let (maze, _) = tth_maze::input::load(&shown, &bytes, limits)
        .map_err(|e| CliError::BadInput(e.to_string()))?;
    let sim = SimConfig::with_noise(request.noise);
    let senses = load_senses(request.perception.as_deref(), limits)?;
    let run = run_imitation(
        &maze,
        &sim,
        &ImitationConfig::default(),
        Sensing::Trained(&senses.senses),
        request.seed,
        false,
    )
    .ok_or_else(|| CliError::Failure(format!("{shown}: the imitation run could not start")))?;
    Ok(SimOutcome {
        maze,
        seed: request.seed,
        noise: request.noise,
        senses,
        run,
    })
}
