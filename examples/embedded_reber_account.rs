//! What blocks the TTH on the embedded Reber grammar, measured pass by pass.
//!
//! The one long dependency of `B T <inner> T E` / `B P <inner> P E` is the symbol after the
//! inner string's `E`: it must be the second symbol again. A TTH whose highest unit has height
//! `h` sees the last `h + 1` symbols, so at the inner `E` (position `k = n - 3`) it can know
//! the second symbol only when `k - h <= 1`. This prints, for each seed, after chosen passes
//! of the same protocol as `tth sequences embedded-reber` (256 training strings shuffled each
//! pass, online learning, reset before each string; the same seeded sets and order): the
//! units and height grown, the test strings right, and on the test strings the prediction at
//! that branch, split into strings whose inner string fits in the window and those whose does
//! not, beside every other judged prediction.
//!
//! `cargo run --release --example embedded_reber_account -- [FIRST_SEED LAST_SEED [PASSES]]
//! [--surprise]` (default seeds 1-5, 200 passes; `--surprise` runs the surprise-gated softmax
//! of the Reber benchmark instead of Ring's linear outputs and growth, without the unit cap).

use rand::seq::SliceRandom;
use tth_sequences::benchmark::{TthSetup, embedded_reber_sets, streams};
use tth_sequences::epochs::accuracy;
use tth_sequences::stream::present;
use tth_sequences::{Criterion, LabelledSequence, SequenceLearner, TthLearner};

/// Right and judged counts of the three kinds of prediction.
#[derive(Default)]
struct Branches {
    near: (usize, usize),
    far: (usize, usize),
    other: (usize, usize),
}

fn share((right, all): (usize, usize)) -> String {
    if all == 0 {
        "-".into()
    } else {
        format!("{:.1} % of {all}", 100.0 * right as f64 / all as f64)
    }
}

fn measure(learner: &mut TthLearner, test: &[LabelledSequence]) -> Branches {
    let h = learner.height();
    let mut b = Branches::default();
    for s in test {
        learner.reset();
        let n = s.len();
        for k in 0..n {
            let out = learner.observe(s.symbols[k]).expect("finite outputs");
            if s.legal[k].is_empty() {
                continue;
            }
            let right = usize::from(Criterion::TopK.judge(out, s.legal[k]));
            let count = if k == n - 3 {
                if k <= h + 1 { &mut b.near } else { &mut b.far }
            } else {
                &mut b.other
            };
            count.0 += right;
            count.1 += 1;
        }
    }
    b
}

fn main() {
    // `--surprise`: the surprise-gated softmax of Ring's stated Reber reading
    // (`TthSetup::reber_surprise`, without the unit cap), to see whether growth that waits for
    // a surprise reaches the long dependency where Ring's growth does not.
    let surprise = std::env::args().any(|a| a == "--surprise");
    let args: Vec<u64> = std::env::args()
        .skip(1)
        .filter(|a| a != "--surprise")
        .map(|a| {
            a.parse().unwrap_or_else(|_| {
                eprintln!("embedded_reber_account: `{a}` is not a whole number");
                std::process::exit(2)
            })
        })
        .collect();
    let (first, last) = match args[..] {
        [] => (1, 5),
        [a, b] | [a, b, _] if a <= b => (a, b),
        _ => {
            eprintln!("usage: embedded_reber_account [FIRST_SEED LAST_SEED [PASSES]] [--surprise]");
            std::process::exit(2)
        }
    };
    let passes = args.get(2).copied().unwrap_or(200);
    let report_at = [1, 2, 5, 10, 20, 50, 100, 150, 200, 400, 1000];
    println!(
        "seed | pass | units | height | test strings right | branch, inner string within the window | branch, beyond it | other predictions"
    );
    println!("---|---|---|---|---|---|---|---");
    for seed in first..=last {
        let (train, test) = embedded_reber_sets(seed);
        let setup = if surprise {
            let mut s = TthSetup::reber_surprise();
            s.config.growth.max_units = TthSetup::embedded_reber().config.growth.max_units;
            s
        } else {
            TthSetup::embedded_reber()
        };
        let net = setup.config.build().expect("valid preset");
        let mut learner =
            TthLearner::with_targets(net, setup.update, setup.targets).with_gate(setup.gate);
        // The benchmark's own order stream, so these passes are the benchmark's.
        let mut order_rng = tth_core::rng::stream(seed, streams::ORDER);
        let mut order: Vec<usize> = (0..train.len()).collect();
        for pass in 1..=passes {
            order.shuffle(&mut order_rng);
            for &i in &order {
                learner.reset();
                present(&mut learner, &train[i], true).expect("no divergence");
            }
            let last_pass = pass == passes;
            let train_right = accuracy(&mut learner, &train).expect("finite");
            let test_right = accuracy(&mut learner, &test).expect("finite");
            let solved = train_right == 1.0 && test_right == 1.0;
            if report_at.contains(&pass) || last_pass || solved {
                let b = measure(&mut learner, &test);
                println!(
                    "{seed} | {pass} | {} | {} | {:.1} % | {} | {} | {}",
                    learner.units(),
                    learner.height(),
                    100.0 * test_right,
                    share(b.near),
                    share(b.far),
                    share(b.other),
                );
            }
            if solved {
                println!(
                    "{seed} | solved after {} strings",
                    pass * train.len() as u64
                );
                break;
            }
        }
    }
}
