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

#[path = "support/reber.rs"]
mod reber;

use reber::{cell, keep_best, measure, report};
use tth_sequences::benchmark::{SURPRISE_REBER, SurpriseParameters, TthSetup};
use tth_sequences::learner::GrowthGate;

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
    let report_only = reber::report_only("reber_surprise");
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
                        keep_best(
                            slot,
                            &m,
                            SurpriseParameters {
                                eta,
                                sigma,
                                theta,
                                rank,
                            },
                        );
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
    report(&rows, &[SELECTION, 1..=10, 11..=20], BUDGET);
}
