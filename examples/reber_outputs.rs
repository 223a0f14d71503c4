//! Ring's Reber benchmark on his stated reading (the target is the one-hot symbol that came),
//! with the engine's two output layers: Ring's linear outputs with squared error, and a
//! softmax with cross-entropy. The softmax's learning rate is chosen on seeds 101-130 (the
//! mean strings to the criterion, every run solved and 128 of 128 fresh strings right), then
//! both outputs are reported on seeds 1-10 and 11-20, with the engine's cost per step
//! (observe + learn, the protocol's CPU time divided by its steps).
//!
//! Run: `cargo run --release --example reber_outputs` (add `--report-only` to skip the
//! selection and report the default settings).

#[path = "support/reber.rs"]
mod reber;

use reber::{cell, keep_best, measure, report};
use tth_sequences::benchmark::TthSetup;
use tth_sequences::reading::GrowthTest;

/// Strings a run may take before it counts as failed.
const BUDGET: u64 = 20_000;
const SELECTION: std::ops::RangeInclusive<u64> = 101..=130;
const ETAS: [f64; 8] = [0.04, 0.1, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0];
/// Theta 2 is measured at one learning rate only: growth nearly stops and no run solves.
const THETAS: [(f64, &[f64]); 2] = [(1.0, &ETAS), (2.0, &[0.4])];

fn main() {
    let report_only = reber::report_only("reber_outputs");
    let softmax = TthSetup::reber_softmax();
    let mut chosen = softmax.config.learning_rate;
    if !report_only {
        println!("Selection, softmax output, seeds 101-130:\n");
        println!("| eta | Theta | mean strings | units |");
        println!("|---|---|---|---|");
        let mut best: Option<(f64, f64)> = None;
        for (theta, etas) in THETAS {
            for &eta in etas {
                let mut s = softmax.clone();
                s.config.learning_rate = eta;
                s.config.growth.rule = GrowthTest::Ratio { theta }.rule();
                let m = measure(&s, SELECTION, BUDGET);
                println!(
                    "| {eta} | {theta} | {} | {:.1} |",
                    cell(&m),
                    m.summary.mean_units
                );
                if theta == 1.0 {
                    keep_best(&mut best, &m, eta);
                }
            }
        }
        if let Some((eta, _)) = best {
            chosen = eta;
        }
        println!(
            "\nchosen eta {chosen} (the library's default is {})\n",
            softmax.config.learning_rate
        );
    }
    let mut soft = softmax;
    soft.config.learning_rate = chosen;
    let rows = [("linear (Ring's)", TthSetup::reber()), ("softmax", soft)];
    report(&rows, &[1..=10, 11..=20], BUDGET);
}
