//! `tth` as a library: the runs behind the command line's subcommands, for a program that
//! wants a command's outcome without its terminal. Each run takes a typed request (a plain
//! struct, filled by the binary from its flags or by the caller), reports [`Progress`]
//! through a callback where it is long, and returns an outcome (a typed value: nothing is
//! printed, no exit code is chosen) or a [`RunError`]. The binary (`src/main.rs`, `src/cmd/`)
//! keeps the flags, the rendering as text, JSON or SVG, and the exit codes.
//!
//! This library sits above the task crates and the sweeps (`tth` -> `tth-sweep` ->
//! `adapters/*` -> `tth-rl` -> `tth-core`): a run joins several of them (a file loader, a
//! task crate's experiment, checkpoint files), so no single task crate could hold it without
//! depending on its siblings.

pub mod ckptfile;
pub mod error;
pub mod fsio;
pub mod khepera_run;
pub mod out_dir;
pub mod progress;
pub mod run;

pub use error::RunError;
pub use progress::Progress;
