//! `tth maze`'s work: a maze (or a lifelong sequence) generated, or maze files read and their
//! facts and aliasing found.

use crate::error::RunError;
use crate::fsio::read_input;
use crate::progress::Progress;
use std::path::{Path, PathBuf};
use tth_input::Limits;
use tth_maze::family::{Change, GenError, GenSpec, Kind, Lifelong, generate, generate_sequence};
use tth_maze::{Aliasing, Maze, MazeFacts, PathEvent, facts, path_events};

/// A maze to generate: its kind, its number of events and its seed, the changed version of
/// it if asked; for a lifelong sequence, whether every pair of tasks is to be solvable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GenerateRequest {
    pub kind: Kind,
    pub events: usize,
    pub seed: u64,
    pub changed: Option<Change>,
    pub observable: bool,
}

/// Maze files to read and check, under the limits.
#[derive(Debug, Clone)]
pub struct CheckRequest {
    pub files: Vec<PathBuf>,
    pub limits: Limits,
}

fn gen_error(e: GenError) -> RunError {
    match e {
        GenError::EventsOutOfRange(_) => RunError::BadInput(format!("--events: {e}")),
        GenError::NoLayout { .. } => RunError::Failure(e.to_string()),
    }
}

/// The maze the request describes (its changed version with `changed`); `progress` hears of
/// its start and its end.
pub fn run_generate(
    args: &GenerateRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<Maze, RunError> {
    progress(Progress::new(0, 1, "generating"));
    let spec = GenSpec {
        kind: args.kind,
        events: args.events,
        seed: args.seed,
        change: args.changed,
    };
    let maze = generate(&spec).map_err(gen_error)?;
    progress(Progress::new(1, 1, "generated"));
    Ok(maze)
}

/// A lifelong sequence of `tasks` tasks, every one generated and checked; `progress` hears
/// of its start and its end.
pub fn run_lifelong(
    args: &GenerateRequest,
    tasks: usize,
    progress: &mut dyn FnMut(Progress),
) -> Result<Lifelong, RunError> {
    progress(Progress::new(0, 1, "generating"));
    let seq = generate_sequence(args.kind, args.events, args.seed, tasks, args.observable)
        .map_err(gen_error)?;
    progress(Progress::new(1, 1, "generated"));
    Ok(seq)
}

/// The facts of maze files, and whether one network on the events can solve them all.
#[derive(Debug)]
pub struct CheckOutcome {
    pub files: Vec<PathBuf>,
    pub facts: Vec<MazeFacts>,
    pub aliasing: Aliasing,
}

/// Reads a maze file through the one maze loader; errors read `FILE:LINE:COL: what is
/// wrong`.
fn read_maze(path: &Path, limits: &Limits) -> Result<Maze, RunError> {
    let bytes = read_input(path, limits.max_file_bytes)?;
    tth_maze::input::load(&path.display().to_string(), &bytes, limits)
        .map(|(maze, _)| maze)
        .map_err(|e| RunError::BadInput(e.to_string()))
}

/// Reads every file and finds its facts and the events' aliasing across them; `progress`
/// hears of every file read.
pub fn run_check(
    request: &CheckRequest,
    progress: &mut dyn FnMut(Progress),
) -> Result<CheckOutcome, RunError> {
    let (files, limits) = (&request.files, &request.limits);
    let total = files.len() as u64;
    let mut mazes = Vec::new();
    for (k, f) in files.iter().enumerate() {
        progress(Progress::new(k as u64, total, f.display().to_string()));
        mazes.push(read_maze(f, limits)?);
    }
    progress(Progress::new(total, total, "read"));
    // The loader refuses a maze without a way to a goal, so every path is there.
    let paths: Vec<Vec<PathEvent>> = mazes.iter().filter_map(path_events).collect();
    Ok(CheckOutcome {
        files: files.to_vec(),
        facts: mazes.iter().map(facts).collect(),
        aliasing: Aliasing::of_paths(&paths),
    })
}
