//! One module per subcommand whose run is a library function: its request, its run and its
//! outcome.

pub mod bench_rl;
pub mod fit;
pub mod maze;
pub mod paper;
pub mod perception;
pub mod predict;
pub mod sequences;
pub mod sim;
pub mod sweep;
