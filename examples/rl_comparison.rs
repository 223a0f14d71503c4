//! The comparison the paper did not make, over 20 seeds, every learner and setting in one
//! table: Fig. 1 from scratch (plain Q-learning, Q-learning with experience replay, the
//! paper's and the robust continual learner, the tabular baseline) against after imitation,
//! and Fig. 5 after Fig. 1 (the continual learner with the paper's and the robust preset,
//! plain Q-learning and Q-learning with replay). It is the plan `plans/rl_comparison.toml`
//! run by the sweep runner in memory; with `--sim`, `plans/rl_comparison_sim.toml` too (the
//! robust continual learner in the simulator).
//!
//!     cargo run --release --example rl_comparison [-- --sim]
//!
//! prints the reports that `tth sweep PLAN --out DIR` and `tth sweep report DIR` give.

fn main() {
    let mut plans = vec!["plans/rl_comparison.toml"];
    if std::env::args().any(|a| a == "--sim") {
        plans.push("plans/rl_comparison_sim.toml");
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    for plan in plans {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(plan);
        match tth_sweep::runner::report_of_plan(&path, threads) {
            Ok(report) => print!("{}", report.markdown()),
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(1);
            }
        }
    }
}
