//! One module per subcommand whose run is a library function: its request, its run and its
//! outcome.

pub mod bench_rl;
pub mod fit;
pub mod maze;
pub mod sequences;
pub mod sim;
