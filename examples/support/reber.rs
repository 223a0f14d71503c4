//! What the Reber examples that choose a setting on selection seeds and report it on held-out
//! ones share (`reber_outputs`, `reber_surprise`): their one flag, a learner that counts its
//! steps and remembers when it last grew, the measure of a setting over seeds, its table cell,
//! the choice of the best qualifying setting, and the report's rows.

use std::ops::RangeInclusive;
use std::time::Instant;
use tth_sequences::benchmark::{self, TthSetup};
use tth_sequences::reading::ReberReading;
use tth_sequences::report::Summary;
use tth_sequences::{SequenceError, SequenceLearner, TthLearner};

/// The examples' flags: `--report-only` skips the selection and reports the defaults; any
/// other argument is refused (exit 2), so that a mistyped flag does not run the long
/// selection.
pub fn report_only(example: &str) -> bool {
    let mut report_only = false;
    for arg in std::env::args().skip(1) {
        match arg.as_str() {
            "--report-only" => report_only = true,
            other => {
                eprintln!(
                    "error: {example}: unknown argument `{other}` (the only flag is --report-only)"
                );
                std::process::exit(2);
            }
        }
    }
    report_only
}

/// A TTH learner that counts its steps and remembers the string of its last new unit.
struct Traced {
    inner: TthLearner,
    steps: u64,
    strings: u64,
    units: usize,
    last_unit: u64,
}

impl SequenceLearner for Traced {
    fn reset(&mut self) {
        self.inner.reset();
    }
    fn observe(&mut self, symbol: usize) -> Result<&[f64], SequenceError> {
        self.steps += 1;
        self.inner.observe(symbol)
    }
    fn learn(&mut self, next: usize) -> Result<(), SequenceError> {
        self.inner.learn(next)
    }
    fn end_sequence(&mut self) -> Result<(), SequenceError> {
        self.strings += 1;
        if self.inner.units() != self.units {
            self.units = self.inner.units();
            self.last_unit = self.strings;
        }
        self.inner.end_sequence()
    }
    fn units(&self) -> usize {
        self.inner.units()
    }
    fn height(&self) -> usize {
        self.inner.height()
    }
    fn refused_units(&self) -> u64 {
        self.inner.refused_units()
    }
}

/// The CPU time this thread has run, in seconds, where Linux tells it
/// (`/proc/thread-self/schedstat`, nanoseconds on the CPU): on a shared machine a wall clock
/// counts the other processes' turns too.
fn thread_cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Seconds by the thread's CPU time if it can be read, else by the wall clock.
fn clock() -> (Instant, Option<f64>) {
    (Instant::now(), thread_cpu_seconds())
}

fn since((wall, cpu): (Instant, Option<f64>)) -> f64 {
    match (cpu, thread_cpu_seconds()) {
        (Some(a), Some(b)) => b - a,
        _ => wall.elapsed().as_secs_f64(),
    }
}

/// A setting's runs over some seeds.
pub struct Measured {
    pub summary: Summary,
    pub all_fresh: bool,
    pub runs: usize,
    pub ns_per_step: f64,
    pub mean_height: f64,
    pub mean_last_unit: f64,
}

impl Measured {
    /// Every run solved, and 128 of 128 fresh strings right in every run.
    pub fn qualifies(&self) -> bool {
        self.summary.solved_runs == self.runs && self.all_fresh
    }
}

/// `setup` on Ring's stated reading, one run per seed, each within `budget` strings (the
/// reading's initial weights for each seed).
pub fn measure(setup: &TthSetup, seeds: RangeInclusive<u64>, budget: u64) -> Measured {
    let reading = ReberReading::ring_stated();
    let (mut records, mut steps, mut seconds, mut last) = (Vec::new(), 0u64, 0.0, 0.0);
    for seed in seeds {
        let mut s = setup.clone();
        s.config.initial_weights = reading.initial_weights(seed);
        let net = s.config.build().expect("a valid configuration");
        let mut learner = Traced {
            inner: TthLearner::with_targets(net, s.update, s.targets).with_gate(s.gate),
            steps: 0,
            strings: 0,
            units: 0,
            last_unit: 0,
        };
        let start = clock();
        let r = benchmark::reber_run(&mut learner, seed, &reading.protocol(budget), &mut |_| {})
            .expect("a Reber run does not diverge");
        seconds += since(start);
        steps += learner.steps;
        last += learner.last_unit as f64;
        records.push(r);
    }
    let n = records.len() as f64;
    Measured {
        summary: Summary::of(&records),
        all_fresh: records.iter().all(|r| r.test_accuracy == 1.0),
        runs: records.len(),
        ns_per_step: 1e9 * seconds / steps as f64,
        mean_height: records.iter().map(|r| r.max_height as f64).sum::<f64>() / n,
        mean_last_unit: last / n,
    }
}

/// The strings to the criterion (mean, sd, best), runs solved and fresh strings right.
pub fn cell(m: &Measured) -> String {
    let s = &m.summary;
    match (
        s.mean_presentations,
        s.sd_presentations,
        s.best_presentations,
    ) {
        (Some(mean), Some(sd), Some(best)) => format!(
            "{mean:.1} (sd {sd:.1}, best {best}), {}/{} solved, 128/128 in {}",
            s.solved_runs,
            m.runs,
            if m.all_fresh {
                "every run"
            } else {
                "NOT every run"
            }
        ),
        _ => "none solved".to_string(),
    }
}

/// Keeps `setting` in `best` if `m` qualifies with a lower mean than the one kept.
pub fn keep_best<P>(best: &mut Option<(P, f64)>, m: &Measured, setting: P) {
    if let (true, Some(mean)) = (m.qualifies(), m.summary.mean_presentations)
        && best.as_ref().is_none_or(|(_, b)| mean < *b)
    {
        *best = Some((setting, mean));
    }
}

/// The report: every setting of `rows` on every range of `seeds` within `budget` strings,
/// one Markdown row each.
pub fn report(rows: &[(&str, TthSetup)], seeds: &[RangeInclusive<u64>], budget: u64) {
    println!(
        "| output | seeds | strings to criterion, mean | units | height | string of the last unit | ns of CPU per step |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (name, setup) in rows {
        for range in seeds {
            let label = format!("{}-{}", range.start(), range.end());
            let m = measure(setup, range.clone(), budget);
            println!(
                "| {name}, eta {} | {label} | {} | {:.1} | {:.1} | {:.1} | {:.0} |",
                setup.config.learning_rate,
                cell(&m),
                m.summary.mean_units,
                m.mean_height,
                m.mean_last_unit,
                m.ns_per_step
            );
        }
    }
}
