//! Ring's Reber benchmark on his stated reading (the target is the one-hot symbol that came)
//! with softmax outputs whose growth is gated by the learner's own surprise: a unit may be
//! added only at a step where the symbol that came was not among the `rank` most active
//! outputs (`GrowthGate::Surprised`). The gate's rank, the learning rate, sigma and the ratio
//! test's Theta are chosen together on seeds 101-140 (the lowest mean strings to the criterion
//! with all 40 runs solved and 128 of 128 fresh strings in every run); the ungated softmax is
//! searched over the same grid as the control. Then Ring's linear outputs, the softmax of
//! `reber_outputs`, the best ungated control and the chosen gated softmax are reported on seeds 1-10 and 11-20, with the
//! engine's cost per step (observe + learn, the protocol's CPU time divided by its steps: the
//! thread's own time where Linux gives it, so other processes do not count) and where
//! the strings go (the string of the last unit created; the streak is the last 100). Every
//! output is reported on the selection seeds too: the lowest mean there is the default output
//! of `tth sequences reber` on the stated reading.
//!
//! Run: `cargo run --release --example reber_surprise` (add `--report-only` to skip the
//! selection and report the library's [`SURPRISE_REBER`]).

use std::time::Instant;
use tth_sequences::benchmark::{self, SURPRISE_REBER, SurpriseParameters, TthSetup};
use tth_sequences::learner::GrowthGate;
use tth_sequences::reading::ReberReading;
use tth_sequences::report::Summary;
use tth_sequences::{SequenceError, SequenceLearner, TthLearner};

/// Strings a reported run may take before it counts as failed.
const BUDGET: u64 = 20_000;
/// The selection's budget: a setting with a run unsolved by then is not chosen anyway (it
/// must solve every run), and the runs that never solve would otherwise take most of the time.
const SELECTION_BUDGET: u64 = 3_000;
const SELECTION: std::ops::RangeInclusive<u64> = 101..=140;
const RANKS: [usize; 3] = [1, 2, 3];
const SIGMAS: [f64; 3] = [0.08, 0.16, 0.24];
const THETAS: [f64; 4] = [0.6, 0.75, 0.9, 1.0];
const ETAS: [f64; 3] = [0.2, 0.3, 0.4];
/// The ungated control's parameters chosen by the same selection (the `rank` is unused), for
/// `--report-only`.
const UNGATED: SurpriseParameters = SurpriseParameters {
    eta: 0.2,
    sigma: 0.16,
    theta: 0.75,
    rank: 0,
};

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

struct Measured {
    summary: Summary,
    all_fresh: bool,
    runs: usize,
    ns_per_step: f64,
    mean_height: f64,
    mean_last_unit: f64,
}

impl Measured {
    fn qualifies(&self) -> bool {
        self.summary.solved_runs == self.runs && self.all_fresh
    }
}

fn measure(setup: &TthSetup, seeds: std::ops::RangeInclusive<u64>, budget: u64) -> Measured {
    let reading = ReberReading::ring_stated();
    let (mut records, mut steps, mut seconds, mut last) = (Vec::new(), 0u64, 0.0, 0.0);
    for seed in seeds {
        let net = setup.config.build().expect("a valid configuration");
        let mut learner = Traced {
            inner: TthLearner::with_targets(net, setup.update, setup.targets).with_gate(setup.gate),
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

fn cell(m: &Measured) -> String {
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

fn gated(gate: Option<usize>, sigma: f64, theta: f64, eta: f64) -> TthSetup {
    let p = SurpriseParameters {
        eta,
        sigma,
        theta,
        rank: gate.unwrap_or(0),
    };
    let mut setup = TthSetup::reber_surprise_with(p);
    if gate.is_none() {
        setup.gate = GrowthGate::Always;
    }
    setup
}

fn main() {
    let report_only = std::env::args().any(|a| a == "--report-only");
    let (mut chosen, mut control) = (SURPRISE_REBER, UNGATED);
    if !report_only {
        println!("Selection, softmax outputs, seeds 101-140:\n");
        println!(
            "| growth | sigma | Theta | eta | mean strings | units | string of the last unit |"
        );
        println!("|---|---|---|---|---|---|---|");
        let mut best: Option<(SurpriseParameters, f64)> = None;
        let mut best_control: Option<(SurpriseParameters, f64)> = None;
        let gates = std::iter::once(None).chain(RANKS.iter().map(|&r| Some(r)));
        for gate in gates {
            for sigma in SIGMAS {
                for theta in THETAS {
                    for eta in ETAS {
                        let m =
                            measure(&gated(gate, sigma, theta, eta), SELECTION, SELECTION_BUDGET);
                        let name =
                            gate.map_or("always".to_string(), |r| format!("surprised, rank {r}"));
                        println!(
                            "| {name} | {sigma} | {theta} | {eta} | {} | {:.1} | {:.1} |",
                            cell(&m),
                            m.summary.mean_units,
                            m.mean_last_unit
                        );
                        let slot = if gate.is_some() {
                            &mut best
                        } else {
                            &mut best_control
                        };
                        let rank = gate.unwrap_or(0);
                        if let (true, Some(mean)) = (m.qualifies(), m.summary.mean_presentations)
                            && slot.is_none_or(|(_, b)| mean < b)
                        {
                            *slot = Some((
                                SurpriseParameters {
                                    eta,
                                    sigma,
                                    theta,
                                    rank,
                                },
                                mean,
                            ));
                        }
                    }
                }
            }
        }
        if let Some((p, _)) = best {
            chosen = p;
        }
        if let Some((p, _)) = best_control {
            control = p;
        }
        println!("\nchosen {chosen:?} (the library's SURPRISE_REBER is {SURPRISE_REBER:?})");
        println!("ungated control {control:?} (this example's UNGATED is {UNGATED:?})\n");
    }
    println!(
        "| output | seeds | strings to criterion, mean | units | height | string of the last unit | ns of CPU per step |"
    );
    println!("|---|---|---|---|---|---|---|");
    let rows = [
        ("linear (Ring's)", TthSetup::reber()),
        ("softmax", TthSetup::reber_softmax()),
        (
            "softmax, ungated, sigma and Theta re-chosen",
            gated(None, control.sigma, control.theta, control.eta),
        ),
        (
            "softmax, surprise-gated growth",
            TthSetup::reber_surprise_with(chosen),
        ),
    ];
    // The selection seeds first: the default output of `tth sequences reber` on Ring's stated
    // reading is the lowest mean there; the held-out seeds follow.
    for (name, setup) in rows {
        for seeds in [SELECTION, 1..=10, 11..=20] {
            let label = format!("{}-{}", seeds.start(), seeds.end());
            let m = measure(&setup, seeds, BUDGET);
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
