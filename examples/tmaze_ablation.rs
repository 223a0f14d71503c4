//! What carries the TTH Q-learner across Bakker's T-maze: its chosen settings (the hierarchy's
//! clock moving only when the observation changes, ties broken by one order per trial) beside
//! each of the two changes alone (same rates) and beside neither (Ring's clock, ties broken at
//! every step, with the rates chosen for those rules), over ten seeds and a budget of 500,000
//! steps a run.
//!
//! Run: `cargo run --release --example tmaze_ablation` (seeds 1-10, the reported ones; add
//! `-- --seeds 101` for the seeds the settings were chosen on, `-- --lengths 10,40` for other
//! corridors; 40 and 70 by default). Most of its time is Ring's clock, whose chain of units
//! grows with the corridor.

#[path = "support/hidden.rs"]
mod hidden;

use hidden::{Flags, RUNS, flags, seed_runs};
use tth_core::Clock;
use tth_hidden::report::Summary;
use tth_hidden::ties::Ties;
use tth_hidden::{Task, TthSettings};

const BUDGET: u64 = 500_000;

/// The four learners of the table, named.
fn variants(chosen: TthSettings) -> [(&'static str, TthSettings); 4] {
    [
        ("clock on changes, ties per trial (chosen)", chosen),
        (
            "clock on changes, ties at every step",
            chosen.with_ties(Ties::EachStep),
        ),
        (
            "Ring's clock, ties per trial",
            chosen.with_clock(Clock::EveryStep),
        ),
        (
            "Ring's clock, ties at every step (Ring's rules; their own chosen setting)",
            TthSettings::ring_tmaze(),
        ),
    ]
}

fn main() {
    let Flags {
        first_seed,
        lengths,
    } = flags("tmaze_ablation", &[40, 70]);
    println!(
        "T-maze, seeds {first_seed}-{}, budget {BUDGET} steps a run.\n",
        first_seed + RUNS - 1
    );
    println!(
        "| N | learner | optimal | steps: median (range) | units: median (range) | height: most | diverged |"
    );
    println!("|---|---|---|---|---|---|---|");
    for &length in &lengths {
        let task = Task::TMaze { length };
        let oracle = task.oracle().expect("the exact optimum");
        for (name, settings) in variants(TthSettings::chosen(&task)) {
            let spec = settings.spec();
            let runs = seed_runs(&task, &oracle, &spec, first_seed, BUDGET);
            let s = Summary::of(&runs);
            println!(
                "| {length} | {name} | {} | {} | {} | {} | {} |",
                s.solved_cell(),
                s.steps_cell(BUDGET),
                s.units_cell(),
                runs.iter().map(|r| r.height).max().unwrap_or(0),
                s.failed_runs
            );
        }
    }
}
