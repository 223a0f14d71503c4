//! The comparison the paper did not make, over 20 seeds, on the decision-level tasks (Fig. 1
//! from scratch against after imitation; Fig. 5 with the continual learner against plain
//! Q-learning): the plan `plans/rl_comparison.toml` run by the sweep runner in memory.
//!
//!     cargo run --release --example rl_comparison
//!
//! prints the report that `tth sweep plans/rl_comparison.toml --out DIR` and `tth sweep report DIR` give.

fn main() {
    let plan = concat!(env!("CARGO_MANIFEST_DIR"), "/plans/rl_comparison.toml");
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    match tth_sweep::runner::report_of_plan(std::path::Path::new(plan), threads) {
        Ok(report) => print!("{}", report.markdown()),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
