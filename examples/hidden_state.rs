//! The hidden-state tables of docs/hidden-state-benchmarks.md: the cheese maze, the T-maze by corridor length and the
//! Tiger problem at two depths, each with the TTH Q-learner and the windowed tabular baseline
//! (windows 1 to 3), ten seeds: environment steps until the greedy policy is optimal (tested
//! exactly after every trial), and what each learner grew.
//!
//! Run: `cargo run --release --example hidden_state` (seeds 1-10, the reported ones; add
//! `-- --seeds 101` for the seeds the settings were chosen on, `-- --lengths 2,4` for other
//! T-maze lengths). The T-maze table has the chosen TTH learner (clock on input changes, ties
//! per trial) and the same settings with Ring's clock and ties beside it. Takes about ten
//! minutes on one core, most of it Ring's clock on the long T-mazes.

#[path = "support/hidden.rs"]
mod hidden;

use hidden::{Flags, flags, seed_runs};
use tth_hidden::report::{LearnerReport, Summary};
use tth_hidden::{LearnerSpec, Task, TthSettings};

fn learners(task: &Task) -> Vec<LearnerSpec> {
    std::iter::once(LearnerSpec::tth_for(task))
        .chain((1..=3).map(|k| LearnerSpec::windowed_for(task, k)))
        .collect()
}

fn reports(task: &Task, first_seed: u64) -> Vec<LearnerReport> {
    let oracle = task.oracle().expect("the exact optimum");
    learners(task)
        .into_iter()
        .map(|spec| {
            let runs = seed_runs(task, &oracle, &spec, first_seed, task.budget());
            LearnerReport::new(spec, runs)
        })
        .collect()
}

fn failures(r: &LearnerReport) -> String {
    match r.summary.failed_runs {
        0 => String::new(),
        n => format!(", {n} diverged"),
    }
}

fn task_table(task: &Task, first_seed: u64) {
    println!(
        "\n{} (gamma {}, budget {} steps a run):\n",
        task.name(),
        task.gamma(),
        task.budget()
    );
    println!(
        "| learner | optimal | steps: median (range) | units or table entries: median (range) |"
    );
    println!("|---|---|---|---|");
    for r in reports(task, first_seed) {
        let s = &r.summary;
        println!(
            "| {} | {}{} | {} | {} |",
            r.learner,
            s.solved_cell(),
            failures(&r),
            s.steps_cell(task.budget()),
            s.units_cell()
        );
    }
}

fn tmaze_table(lengths: &[usize], first_seed: u64) {
    println!("\nT-maze by corridor length (gamma 0.98, budget 500000 steps a run):\n");
    println!(
        "| N | TTH optimal | TTH steps: median (range) | TTH units: median (range) | TTH height: median | TTH, Ring's clock and ties: optimal, steps, units | window-1 | window-2 | window-3 |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for &length in lengths {
        let task = Task::TMaze { length };
        let r = reports(&task, first_seed);
        let tth = &r[0];
        let oracle = task.oracle().expect("the exact optimum");
        let ring = TthSettings::ring_tmaze().spec();
        let ring = Summary::of(&seed_runs(&task, &oracle, &ring, first_seed, task.budget()));
        let mut heights: Vec<usize> = tth.runs.iter().map(|r| r.height).collect();
        heights.sort();
        let window = |k: usize| {
            let s = &r[k].summary;
            format!("{}, {}", s.solved_cell(), s.steps_cell(task.budget()))
        };
        println!(
            "| {length} | {}{} | {} | {} | {} | {}, {}, {} | {} | {} | {} |",
            tth.summary.solved_cell(),
            failures(tth),
            tth.summary.steps_cell(task.budget()),
            tth.summary.units_cell(),
            heights[(heights.len() - 1) / 2],
            ring.solved_cell(),
            ring.steps_cell(task.budget()),
            ring.units_cell(),
            window(1),
            window(2),
            window(3)
        );
    }
}

fn main() {
    let Flags {
        first_seed,
        lengths,
    } = flags("hidden_state", &[2, 10, 20, 40, 70, 100]);
    println!("Seeds {first_seed}-{}.", first_seed + hidden::RUNS - 1);
    task_table(&Task::Cheese, first_seed);
    tmaze_table(&lengths, first_seed);
    for depth in [2, 4] {
        task_table(&Task::Tiger { depth }, first_seed);
    }
}
