//! `tth maze`'s work: a maze (or a lifelong sequence) generated, or maze files read and their
//! facts and aliasing found.

use crate::cmd::CliError;
use std::path::{Path, PathBuf};
use tth::fsio::read_input;
use tth_input::Limits;
use tth_maze::family::{GenError, GenSpec, Lifelong, generate, generate_sequence};
use tth_maze::{Aliasing, Maze, MazeFacts, PathEvent, facts, path_events};

use super::request::GenerateArgs;

fn gen_error(e: GenError) -> CliError {
    match e {
        GenError::EventsOutOfRange(_) => CliError::BadInput(format!("--events: {e}")),
        GenError::NoLayout { .. } => CliError::Failure(e.to_string()),
    }
}

/// The maze the flags describe (its changed version with `--changed`).
pub fn run_generate(args: &GenerateArgs) -> Result<Maze, CliError> {
    let spec = GenSpec {
        kind: args.kind,
        events: args.events,
        seed: args.seed,
        change: args.changed,
    };
    generate(&spec).map_err(gen_error)
}

/// A lifelong sequence of `tasks` tasks, every one generated and checked.
pub fn run_lifelong(args: &GenerateArgs, tasks: usize) -> Result<Lifelong, CliError> {
    generate_sequence(args.kind, args.events, args.seed, tasks, args.observable).map_err(gen_error)
}

/// The facts of maze files, and whether one network on the events can solve them all.
pub struct CheckOutcome {
    pub files: Vec<PathBuf>,
    pub facts: Vec<MazeFacts>,
    pub aliasing: Aliasing,
}

/// Reads a maze file through the one maze loader; errors read `FILE:LINE:COL: what is
/// wrong`.
fn read_maze(path: &Path, limits: &Limits) -> Result<Maze, CliError> {
    let bytes = read_input(path, limits.max_file_bytes)?;
    tth_maze::input::load(&path.display().to_string(), &bytes, limits)
        .map(|(maze, _)| maze)
        .map_err(|e| CliError::BadInput(e.to_string()))
}

/// Reads every file and finds its facts and the events' aliasing across them.
pub fn run_check(files: &[PathBuf], limits: &Limits) -> Result<CheckOutcome, CliError> {
    let mazes = files
        .iter()
        .map(|f| read_maze(f, limits))
        .collect::<Result<Vec<Maze>, CliError>>()?;
    // The loader refuses a maze without a way to a goal, so every path is there.
    let paths: Vec<Vec<PathEvent>> = mazes.iter().filter_map(path_events).collect();
    Ok(CheckOutcome {
        files: files.to_vec(),
        facts: mazes.iter().map(facts).collect(),
        aliasing: Aliasing::of_paths(&paths),
    })
}
