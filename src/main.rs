//! `tth`: temporal transition hierarchies for continual robot learning.
//!
//! The command line only parses flags, calls the libraries (this package's own `tth` library
//! for the runs of the subcommands, `src/lib.rs`) and writes what they return; every piece of
//! substance lives in `tth-core`, `tth-rl` or the task crates of `adapters/`.

// Standard output goes through `out!`/`outln!` (console.rs): a plain `print!` panics when the
// reader closes the pipe early (`tth ... | head -1`).
#![deny(clippy::print_stdout)]

#[macro_use]
mod console;
mod bar;
mod cmd;
mod flags;
mod limits;
mod render;

use clap::{Parser, Subcommand};
use std::io::Write;
use std::process::ExitCode;

/// Temporal transition hierarchies: Ring's constructive networks, reinforcement, imitation and
/// continual learning, and the simulated Khepera robot of Grossmann and Poli.
#[derive(Debug, Parser)]
#[command(name = "tth", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// The whole paper in the simulator: imitation, bootstrapping, continual adaptation.
    Paper(cmd::paper::PaperArgs),
    /// The teacher drives the optimal path; print the events the learner perceived.
    Sim(cmd::sim::SimArgs),
    /// Train the learner's senses on simulated readings and save them.
    Perception(cmd::perception::PerceptionArgs),
    /// Maze files: generate one of a kind and a number of events; check one's events.
    Maze(cmd::maze::MazeArgs),
    /// Hidden-state RL benchmarks: steps until the greedy policy is optimal, TTH and tables.
    BenchRl(cmd::bench_rl::BenchRlArgs),
    /// Train a TTH on sequences from a JSON file.
    Fit(cmd::fit::FitArgs),
    /// Run a saved network over sequences and print its outputs.
    Predict(cmd::predict::PredictArgs),
    /// Ring's benchmark sequences: the Reber grammars and the variable-gap tasks.
    Sequences(cmd::sequences::SequencesArgs),
    /// A plan of many runs across cores, resumable and shardable; `merge`; `report`.
    Sweep(cmd::sweep::SweepArgs),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(err) => {
            // clap prints help and version to stdout with success; real mistakes are bad input.
            let code = if err.use_stderr() { 2 } else { 0 };
            let _ = err.print();
            return ExitCode::from(code);
        }
    };
    let result = match cli.command {
        Command::Paper(args) => cmd::paper::run(args),
        Command::Sim(args) => cmd::sim::run(args),
        Command::Perception(args) => cmd::perception::run(args),
        Command::Maze(args) => cmd::maze::run(args),
        Command::BenchRl(args) => cmd::bench_rl::run(args),
        Command::Fit(args) => cmd::fit::run(args),
        Command::Predict(args) => cmd::predict::run(args),
        Command::Sequences(args) => cmd::sequences::run(args),
        Command::Sweep(args) => cmd::sweep::run(args),
    };
    let result = result.and_then(|()| console::finish().map_err(cmd::CliError::Failure));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            // Messages quote file names and contents: control characters are escaped.
            let message = tth_input::text::escape_controls(&err.to_string());
            let _ = writeln!(std::io::stderr(), "tth: {message}");
            ExitCode::from(cmd::exit_code(&err))
        }
    }
}
