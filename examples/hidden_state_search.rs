//! The search that chose the hidden-state learners' settings, on seeds 101-110 only (the
//! docs/hidden-state-benchmarks.md reports seeds 1-10). Every setting of each grid runs ten seeds; the chosen one (`*`)
//! is, among the settings whose ten runs all reached the optimum and whose learning rate
//! diverged for no other setting of the grid, the one whose slowest run took the fewest
//! steps. For the T-maze a setting must pass at every length searched (2, 8, 16) and is
//! judged by its slowest run over all of them; each setting is tried with Ring's clock and
//! ties broken at every step, and with the clock on input changes and ties broken per trial.
//!
//! Run: `cargo run --release --example hidden_state_search` (about an hour on one core; add
//! `-- cheese`, `-- tmaze` or `-- tiger` for one task).

use tth_core::Clock;
use tth_hidden::report::Summary;
use tth_hidden::run::run_with;
use tth_hidden::ties::Ties;
use tth_hidden::{LearnerSpec, Task, TthSettings};

const SEEDS: std::ops::Range<u64> = 101..111;

/// One setting's runs on each task it is judged on.
struct Row {
    label: String,
    /// The TTH's learning rate, for the divergence rule (none for a table, which cannot
    /// diverge).
    rate: Option<f64>,
    summaries: Vec<Summary>,
}

impl Row {
    fn passes(&self) -> bool {
        self.summaries.iter().all(|s| s.solved_runs == s.runs)
    }
    fn diverged(&self) -> bool {
        self.summaries.iter().any(|s| s.failed_runs > 0)
    }
    fn slowest(&self) -> u64 {
        self.summaries
            .iter()
            .map(|s| s.max_steps.unwrap_or(u64::MAX))
            .max()
            .unwrap_or(u64::MAX)
    }
}

fn summarise(spec: &LearnerSpec, tasks: &[Task], budget: u64) -> Vec<Summary> {
    tasks
        .iter()
        .map(|task| {
            let oracle = task.oracle().expect("the exact optimum");
            let runs: Vec<_> = SEEDS
                .map(|seed| run_with(task, &oracle, spec, seed, budget).expect("a run"))
                .collect();
            Summary::of(&runs)
        })
        .collect()
}

/// Prints the grid with the chosen row marked.
fn grid(title: &str, tasks: &[Task], budget: u64, rows: Rows) {
    println!("\n{title} (seeds 101-110, budget {budget} steps a run)\n");
    let rows: Vec<Row> = rows
        .into_iter()
        .map(|(label, rate, spec)| Row {
            label,
            rate,
            summaries: summarise(&spec, tasks, budget),
        })
        .collect();
    let unstable: Vec<f64> = rows
        .iter()
        .filter(|r| r.diverged())
        .filter_map(|r| r.rate)
        .collect();
    let chosen = rows
        .iter()
        .enumerate()
        .filter(|(_, r)| r.passes() && r.rate.is_none_or(|x| !unstable.contains(&x)))
        .min_by_key(|(_, r)| r.slowest())
        .map(|(i, _)| i);
    let names: Vec<String> = tasks.iter().map(Task::name).collect();
    println!("| setting | {} |", names.join(" | "));
    println!("|---|{}", "---|".repeat(tasks.len()));
    for (i, r) in rows.iter().enumerate() {
        let cells: Vec<String> = r
            .summaries
            .iter()
            .map(|s| {
                let diverged = match s.failed_runs {
                    0 => String::new(),
                    n => format!(", {n} diverged"),
                };
                format!(
                    "{}/{}{diverged}, {}",
                    s.solved_runs,
                    s.runs,
                    s.steps_cell(budget)
                )
            })
            .collect();
        let mark = if Some(i) == chosen { " *" } else { "" };
        println!("| {}{mark} | {} |", r.label, cells.join(" | "));
    }
}

fn tth_row(s: TthSettings) -> (String, Option<f64>, LearnerSpec) {
    let stats = if s.active_only {
        "active-only"
    } else {
        "every step"
    };
    let clock = match s.clock {
        Clock::EveryStep => "",
        Clock::InputChanges => ", clock on input changes",
    };
    let ties = match s.ties {
        Ties::EachStep => "",
        Ties::EachTrial => ", ties per trial",
    };
    (
        format!(
            "eta {} Theta {} sigma {} {stats} epsilon {}{clock}{ties}",
            s.eta, s.theta, s.sigma, s.epsilon
        ),
        Some(s.eta),
        s.spec(),
    )
}

type Rows = Vec<(String, Option<f64>, LearnerSpec)>;

fn windowed_rows(windows: &[usize], epsilons: &[f64], rates: &[f64]) -> Vec<Rows> {
    windows
        .iter()
        .map(|&k| {
            let mut rows = Vec::new();
            for &e in epsilons {
                for &a in rates {
                    rows.push((
                        format!("window {k}, learning rate {a}, epsilon {e}"),
                        None,
                        LearnerSpec::windowed(k, a, e),
                    ));
                }
            }
            rows
        })
        .collect()
}

fn cheese() {
    let mut rows = Vec::new();
    for epsilon in [0.05, 0.1, 0.2] {
        for eta in [0.3, 0.5, 0.7] {
            for theta in [0.01, 0.05, 0.1] {
                rows.push(tth_row(TthSettings::new(eta, theta, 0.3, false, epsilon)));
            }
        }
    }
    grid("Cheese maze, TTH", &[Task::Cheese], 100_000, rows);
    for rows in windowed_rows(&[1, 2, 3], &[0.05, 0.1, 0.2], &[0.1, 0.3, 0.5, 1.0]) {
        grid("Cheese maze, windowed", &[Task::Cheese], 200_000, rows);
    }
}

fn tmaze() {
    let lengths = [2, 8, 16, 40, 70].map(|length| Task::TMaze { length });
    let candidates = [
        TthSettings::new(0.01, 0.02, 0.3, false, 0.2),
        TthSettings::new(0.03, 0.02, 0.3, false, 0.2),
        TthSettings::new(0.03, 0.1, 0.3, true, 0.2),
        TthSettings::new(0.02, 0.03, 0.1, true, 0.1),
        TthSettings::new(0.02, 0.06, 0.1, true, 0.1),
        TthSettings::new(0.02, 0.03, 0.05, true, 0.1),
        TthSettings::new(0.02, 0.06, 0.05, true, 0.1),
        TthSettings::new(0.05, 0.03, 0.1, true, 0.1),
    ];
    // Each setting with Ring's clock and ties broken at every step (the engine's), and with
    // the clock on input changes and ties broken per trial (the variant); the first setting
    // with one of the two changes alone, to see what each does.
    let both = |s: TthSettings| s.with_clock(Clock::InputChanges).with_ties(Ties::EachTrial);
    let alone = [
        candidates[5].with_clock(Clock::InputChanges),
        candidates[5].with_ties(Ties::EachTrial),
    ];
    let rows = candidates
        .into_iter()
        .chain(candidates.map(both))
        .chain(alone)
        .map(tth_row)
        .collect();
    grid("T-maze, TTH", &lengths, 500_000, rows);
    // A window of k remembers k - 1 moves: only length 2 is within reach of window 3.
    for rows in windowed_rows(&[3], &[0.1, 0.2], &[0.3, 1.0]) {
        grid(
            "T-maze, windowed",
            &[Task::TMaze { length: 2 }],
            100_000,
            rows,
        );
    }
}

fn tiger() {
    let mut rows = Vec::new();
    for eta in [0.03, 0.1, 0.3] {
        for theta in [0.05, 0.2, 0.5] {
            rows.push(tth_row(TthSettings::new(eta, theta, 0.3, false, 0.2)));
        }
    }
    grid("Tiger, TTH", &[Task::Tiger { depth: 4 }], 200_000, rows);
    // Windows of at most 3 cannot be optimal to depth 4: they are chosen at depth 2.
    for rows in windowed_rows(&[1, 2, 3], &[0.2], &[0.03, 0.1, 0.3, 1.0]) {
        grid(
            "Tiger, windowed",
            &[Task::Tiger { depth: 2 }],
            200_000,
            rows,
        );
    }
}

fn main() {
    let only: Option<String> = std::env::args().nth(1);
    let wants = |task: &str| only.as_deref().is_none_or(|o| o == task);
    if wants("cheese") {
        cheese();
    }
    if wants("tmaze") {
        tmaze();
    }
    if wants("tiger") {
        tiger();
    }
}
