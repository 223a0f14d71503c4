//! Ring's Reber benchmark on his stated reading (the target is the one-hot symbol that came),
//! with the engine's two output layers: Ring's linear outputs with squared error, and a
//! softmax with cross-entropy. The softmax's learning rate is chosen on seeds 101-130 (the
//! mean strings to the criterion, every run solved and 128 of 128 fresh strings right), then
//! both outputs are reported on seeds 1-10 and 11-20, with the engine's cost per step
//! (observe + learn, the whole protocol's time divided by its steps).
//!
//! Run: `cargo run --release --example reber_outputs` (add `--report-only` to skip the
//! selection and report the default settings).

use std::time::Instant;
use tth_sequences::benchmark::{self, TthSetup};
use tth_sequences::reading::{GrowthTest, ReberReading};
use tth_sequences::report::Summary;
use tth_sequences::{SequenceError, SequenceLearner, TthLearner};

/// Strings a run may take before it counts as failed.
const BUDGET: u64 = 20_000;
const SELECTION: std::ops::RangeInclusive<u64> = 101..=130;
const ETAS: [f64; 8] = [0.04, 0.1, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0];
/// Theta 2 is measured at one learning rate only: growth nearly stops and no run solves.
const THETAS: [(f64, &[f64]); 2] = [(1.0, &ETAS), (2.0, &[0.4])];

/// A TTH learner that counts its steps, for the cost per step.
struct Counted {
    inner: TthLearner,
    steps: u64,
}

impl SequenceLearner for Counted {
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

struct Measured {
    summary: Summary,
    all_fresh: bool,
    runs: usize,
    ns_per_step: f64,
    mean_height: f64,
}

fn measure(setup: &TthSetup, seeds: std::ops::RangeInclusive<u64>) -> Measured {
    let reading = ReberReading::ring_stated();
    let (mut records, mut steps, mut seconds) = (Vec::new(), 0u64, 0.0);
    for seed in seeds {
        let mut s = setup.clone();
        s.config.initial_weights = reading.initial_weights(seed);
        let net = s.config.build().expect("a valid configuration");
        let mut learner = Counted {
            inner: TthLearner::with_targets(net, s.update, s.targets),
            steps: 0,
        };
        let start = Instant::now();
        let r = benchmark::reber_run(&mut learner, seed, &reading.protocol(BUDGET), &mut |_| {})
            .expect("a Reber run does not diverge");
        seconds += start.elapsed().as_secs_f64();
        steps += learner.steps;
        records.push(r);
    }
    Measured {
        summary: Summary::of(&records),
        all_fresh: records.iter().all(|r| r.test_accuracy == 1.0),
        runs: records.len(),
        ns_per_step: 1e9 * seconds / steps as f64,
        mean_height: records.iter().map(|r| r.max_height as f64).sum::<f64>()
            / records.len() as f64,
    }
}

fn cell(m: &Measured) -> String {
    let s = &m.summary;
    match (
        s.mean_presentations,
        s.sd_presentations,
        s.best_presentations,
    ) {
        (Some(mean), Some(sd), Some(best)) => format!(
            "{mean:.1} (sd {sd:.1}, best {best}), {} of {} solved, 128/128 in {}",
            s.solved_runs,
            m.runs,
            if m.all_fresh {
                "every run"
            } else {
                "NOT every run"
            }
        ),
        _ => format!("none solved within {BUDGET}"),
    }
}

fn main() {
    let report_only = std::env::args().any(|a| a == "--report-only");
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
                let m = measure(&s, SELECTION);
                println!(
                    "| {eta} | {theta} | {} | {:.1} |",
                    cell(&m),
                    m.summary.mean_units
                );
                let ok = m.summary.solved_runs == m.runs && m.all_fresh;
                if let (true, Some(mean), 1.0) = (ok, m.summary.mean_presentations, theta)
                    && best.is_none_or(|(_, b)| mean < b)
                {
                    best = Some((eta, mean));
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
    println!("| output | seeds | strings to criterion, mean | units | height | ns per step |");
    println!("|---|---|---|---|---|---|");
    let mut soft = softmax;
    soft.config.learning_rate = chosen;
    for (name, setup) in [("linear (Ring's)", TthSetup::reber()), ("softmax", soft)] {
        for seeds in [1..=10, 11..=20] {
            let label = format!("{}-{}", seeds.start(), seeds.end());
            let m = measure(&setup, seeds);
            println!(
                "| {name}, eta {} | {label} | {} | {:.1} | {:.1} | {:.0} |",
                setup.config.learning_rate,
                cell(&m),
                m.summary.mean_units,
                m.mean_height,
                m.ns_per_step
            );
        }
    }
}
