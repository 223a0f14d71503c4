//! The flags of `tth maze` (`generate`, `check`) and the requests they make.

use crate::cmd::CliError;
use crate::limits::LimitArgs;
use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Args, Subcommand};
use std::path::PathBuf;
use tth::fsio::Files;
use tth::run::maze::{CheckRequest, GenerateRequest};
use tth_maze::family::{Change, Kind};
use tth_sweep::plan::load::MAX_LIFELONG;

#[derive(Debug, Args)]
pub struct MazeArgs {
    #[command(subcommand)]
    pub command: MazeCommand,
}

#[derive(Debug, Subcommand)]
pub enum MazeCommand {
    /// Writes a generated maze whose optimal path has the number of events asked for.
    Generate(GenerateArgs),
    /// Prints a maze file's basic facts and the significant events of its optimal path; of
    /// several files, whether one network that sees the events can solve every one.
    Check(CheckArgs),
}

#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// What the decision points are like.
    #[arg(long, value_parser = PossibleValuesParser::new(Kind::ALL.map(Kind::name))
        .map(|s| Kind::from_name(&s).expect("a listed kind")))]
    pub kind: Kind,
    /// Significant events on the optimal path, the start's and the final stop included: 4
    /// to 24.
    #[arg(long)]
    pub events: usize,
    /// Seeds every random choice: the same kind, events, seed and change give the same file.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The changed version of the same maze instead: the goal, a wall or the start moved.
    #[arg(long, value_parser = PossibleValuesParser::new(Change::ALL.map(Change::name))
        .map(|s| Change::from_name(&s).expect("a listed change")))]
    pub changed: Option<Change>,
    /// A lifelong sequence of this many tasks instead (the original, then the goal, a wall,
    /// the start moved in turn, each change made to the maze before it), written into the
    /// directory `--out` as `<name>.maze`, one file per task.
    #[arg(long, value_name = "K", conflicts_with = "changed")]
    pub lifelong: Option<usize>,
    /// With `--lifelong`: every pair of tasks solvable by one network on the events (a lamp
    /// changed where two paths part). `false`: the changes as they are drawn, aliased or not.
    #[arg(long, value_name = "BOOL", default_value_t = true, action = clap::ArgAction::Set,
        requires = "lifelong")]
    pub observable: bool,
    /// Writes the maze to this file instead of standard output (with `--lifelong`: the
    /// directory the sequence's files go into, created if missing).
    #[arg(long, value_name = "PATH")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The maze files (several: also whether one network on the events can solve them all,
    /// and if not the first decision two of them take otherwise after the same events).
    #[arg(required = true, num_args = 1..)]
    pub files: Vec<PathBuf>,
    /// Writes the facts and events as JSON to this file (several files: `{"mazes": [facts
    /// ...], "files": [...], "aliasing": {...}}`).
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    #[command(flatten)]
    pub limits: LimitArgs,
}

/// What `tth maze` is asked to do.
pub enum MazeRequest {
    /// One maze (or its changed version) of a kind and a number of events, into `out` or
    /// onto standard output.
    Generate {
        request: GenerateRequest,
        out: Option<PathBuf>,
    },
    /// A lifelong sequence of `tasks` tasks, one file each into `dir`.
    Lifelong {
        request: GenerateRequest,
        tasks: usize,
        dir: PathBuf,
    },
    /// The facts of maze files.
    Check {
        request: CheckRequest,
        json: Option<PathBuf>,
    },
}

/// The generation the flags ask for.
fn generate_request(args: &GenerateArgs) -> GenerateRequest {
    GenerateRequest {
        kind: args.kind,
        events: args.events,
        seed: args.seed,
        changed: args.changed,
        observable: args.observable,
    }
}

/// The request of the flags: a lifelong sequence's length and folder checked, a check's
/// files (no output on an input).
pub fn request(args: MazeArgs) -> Result<MazeRequest, CliError> {
    match args.command {
        MazeCommand::Generate(args) => match args.lifelong {
            Some(tasks) => lifelong(args, tasks),
            None => Ok(MazeRequest::Generate {
                request: generate_request(&args),
                out: args.out,
            }),
        },
        MazeCommand::Check(args) => {
            let mut files = Files::default();
            for f in &args.files {
                files = files.read("FILE", Some(f));
            }
            files.write("--json", args.json.as_deref()).check()?;
            Ok(MazeRequest::Check {
                request: CheckRequest {
                    limits: args.limits.limits(),
                    files: args.files,
                },
                json: args.json,
            })
        }
    }
}

/// `--lifelong K`: from 2 to the plans' largest number of tasks, into a directory.
fn lifelong(args: GenerateArgs, tasks: usize) -> Result<MazeRequest, CliError> {
    if !(2..=MAX_LIFELONG).contains(&tasks) {
        return Err(CliError::BadInput(format!(
            "--lifelong: a lifelong sequence has from 2 to {MAX_LIFELONG} tasks, not {tasks}"
        )));
    }
    let Some(dir) = args.out.clone() else {
        return Err(CliError::BadInput(
            "--lifelong writes one file per task: give the directory with --out DIR".into(),
        ));
    };
    if dir.is_file() {
        return Err(CliError::BadInput(format!(
            "--out {}: a file; --lifelong needs a directory",
            dir.display()
        )));
    }
    Ok(MazeRequest::Lifelong {
        request: generate_request(&args),
        tasks,
        dir,
    })
}
