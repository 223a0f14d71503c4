//! Every reading of Ring's Reber protocol (`tth_sequences::reading`), each over the
//! same seeds: 101-110 to choose by, 1-10 to report. Prints a Markdown table:
//! strings to the criterion counting the 100-string streak and without it, runs that reached
//! it, fresh strings right, units.
//!
//! Run: `cargo run --release --example reber_readings` (add `--one-factor` for only the
//! readings that differ from Ring's stated one, the default, or from `legal-set`, a different
//! task, in one answer).

use tth_sequences::benchmark::{self, RunRecord};
use tth_sequences::reading::ReberReading;
use tth_sequences::report::Summary;

/// Strings a run may take before it counts as failed.
const BUDGET: u64 = 5_000;
const SELECTION_SEEDS: std::ops::RangeInclusive<u64> = 101..=110;
const REPORT_SEEDS: std::ops::RangeInclusive<u64> = 1..=10;

fn runs(reading: &ReberReading, seeds: std::ops::RangeInclusive<u64>) -> Vec<RunRecord> {
    seeds
        .map(|seed| {
            benchmark::reber_tth(
                &reading.setup(seed),
                seed,
                &reading.protocol(BUDGET),
                &mut |_| {},
            )
            .expect("a Reber run does not diverge")
        })
        .collect()
}

/// Differs from `base` in at most one answer.
fn one_factor(r: &ReberReading, base: &ReberReading) -> bool {
    let differences = [
        r.targets != base.targets,
        r.criterion != base.criterion,
        r.units_per_step != base.units_per_step,
        r.test != base.test,
        r.initial != base.initial,
    ];
    differences.iter().filter(|&&d| d).count() <= 1
}

fn mean_cell(s: &Summary, runs: usize, minus: f64) -> String {
    match (s.mean_presentations, s.sd_presentations) {
        (Some(m), Some(sd)) if s.solved_runs == runs => format!("{:.1} (sd {sd:.1})", m - minus),
        (Some(m), _) => format!("{:.1} ({} of {runs} solved)", m - minus, s.solved_runs),
        _ => format!("none within {BUDGET}"),
    }
}

fn main() {
    let only_one_factor = std::env::args().any(|a| a == "--one-factor");
    let stated = ReberReading::ring_stated();
    let legal = ReberReading::legal_set();
    println!(
        "| reading (targets/criterion/units per step/test/initial weights) | seeds 101-110: mean strings | \
         seeds 1-10: mean strings, streak included | streak excluded | best | solved | fresh strings right | units |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for reading in ReberReading::all() {
        if only_one_factor && !one_factor(&reading, &stated) && !one_factor(&reading, &legal) {
            continue;
        }
        let select = Summary::of(&runs(&reading, SELECTION_SEEDS));
        let report_runs = runs(&reading, REPORT_SEEDS);
        let report = Summary::of(&report_runs);
        let n = report_runs.len();
        let best = report
            .best_presentations
            .map_or("-".to_string(), |b| b.to_string());
        let test: usize = report_runs
            .iter()
            .map(|r| (r.test_accuracy * 128.0).round() as usize)
            .sum();
        println!(
            "| {} | {} | {} | {} | {best} | {}/{n} | {test}/{} | {:.1} |",
            reading.name(),
            mean_cell(&select, SELECTION_SEEDS.count(), 0.0),
            mean_cell(&report, n, 0.0),
            mean_cell(&report, n, 100.0),
            report.solved_runs,
            128 * n,
            report.mean_units
        );
    }
}
