//! Ring's learning rule is the exact gradient of the summed squared error: on a frozen network
//! (weights fixed through the sequence, no growth) the accumulated changes `sum_t dw(t)` equal
//! `-dE/dw` for `E = sum_t 1/2 |T(t) - O(t)|^2`, for every weight, at every height. With the
//! softmax output layer they equal `-dE/dw` for the cross-entropy `E = -sum_t sum_k T_k ln O_k`.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use tth_core::prelude::*;

/// The random draws here: stream 0 of each seed (`tth_core::rng::stream`), the draws of the
/// seed alone.
const DRAWS: u64 = 0;

const INPUTS: usize = 3;
const OUTPUTS: usize = 2;
const STEPS: usize = 14;

/// A network with a chain of height 4 and a side unit, random weights, no growth.
fn stacked_network(rng: &mut ChaCha8Rng, output: OutputLayer) -> Tth {
    let config = TthConfig {
        inputs: INPUTS,
        outputs: OUTPUTS,
        output,
        learning_rate: 1.0,
        growth: tth_core::GrowthConfig {
            rule: GrowthRule::Never,
            ..Default::default()
        },
        ..TthConfig::default()
    };
    let mut net = config.build().unwrap();
    let link = |to: u32, from: u32| Link {
        to: NodeId(to),
        from: InputId(from),
    };
    let a = net.add_unit(link(0, 0)).unwrap(); // height 1, on output 0
    let b = net.add_unit(link(a.0, 1)).unwrap(); // height 2
    let c = net.add_unit(link(b.0, 2)).unwrap(); // height 3
    net.add_unit(link(c.0, 0)).unwrap(); // height 4
    net.add_unit(link(1, 2)).unwrap(); // height 1, on output 1
    assert_eq!(net.max_height(), 4);
    for to in 0..net.node_count() as u32 {
        for from in 0..INPUTS as u32 {
            net.set_weight(link(to, from), rng.random_range(-0.6..0.6))
                .unwrap();
        }
    }
    net
}

/// Random inputs; random targets in [-1, 1] for linear outputs, random probabilities (summing
/// to 1, as cross-entropy wants) for the softmax.
fn sequence(rng: &mut ChaCha8Rng, output: OutputLayer) -> Vec<(Vec<f64>, Vec<f64>)> {
    (0..STEPS)
        .map(|_| {
            let input = (0..INPUTS).map(|_| rng.random_range(0.2..1.0)).collect();
            let mut target: Vec<f64> = match output {
                OutputLayer::Linear => (0..OUTPUTS).map(|_| rng.random_range(-1.0..1.0)).collect(),
                OutputLayer::Softmax => (0..OUTPUTS).map(|_| rng.random_range(0.0..1.0)).collect(),
            };
            if output == OutputLayer::Softmax {
                let total: f64 = target.iter().sum();
                target.iter_mut().for_each(|t| *t /= total);
            }
            (input, target)
        })
        .collect()
}

/// The loss the rule descends: squared error for linear outputs, cross-entropy for the softmax.
fn summed_error(net: &Tth, seq: &[(Vec<f64>, Vec<f64>)]) -> f64 {
    let mut net = net.clone();
    net.reset();
    let output = net.config().output;
    seq.iter()
        .map(|(input, target)| {
            let out = net.step(input).unwrap();
            let terms = out.iter().zip(target);
            match output {
                OutputLayer::Linear => 0.5 * terms.map(|(o, t)| (t - o).powi(2)).sum::<f64>(),
                OutputLayer::Softmax => -terms.map(|(o, t)| t * o.ln()).sum::<f64>(),
            }
        })
        .sum()
}

#[test]
fn accumulated_changes_equal_finite_differences_for_every_weight() {
    changes_equal_finite_differences(OutputLayer::Linear);
}

#[test]
fn softmax_changes_equal_finite_differences_of_the_cross_entropy() {
    changes_equal_finite_differences(OutputLayer::Softmax);
}

fn changes_equal_finite_differences(output: OutputLayer) {
    let mut rng = tth_core::rng::stream(11, DRAWS);
    let net = stacked_network(&mut rng, output);
    let seq = sequence(&mut rng, output);

    // Accumulate Ring's changes with the weights frozen (eta = 1, applied at the end).
    let mut learner = net.clone();
    learner.reset();
    learner.defer_updates();
    for (input, target) in &seq {
        learner.step(input).unwrap();
        learner.learn_targets(target).unwrap();
    }
    learner.learn_online().unwrap();

    let h = 1e-5;
    let mut checked = 0;
    for to in 0..net.node_count() as u32 {
        for from in 0..INPUTS as u32 {
            let link = Link {
                to: NodeId(to),
                from: InputId(from),
            };
            let rule = learner.weight(link) - net.weight(link);
            let w = net.weight(link);
            let mut plus = net.clone();
            plus.set_weight(link, w + h).unwrap();
            let mut minus = net.clone();
            minus.set_weight(link, w - h).unwrap();
            let numeric = -(summed_error(&plus, &seq) - summed_error(&minus, &seq)) / (2.0 * h);
            let scale = rule.abs().max(numeric.abs());
            assert!(
                scale > 1e-6,
                "{link:?}: gradient {numeric} too small to compare"
            );
            assert!(
                (rule - numeric).abs() <= 1e-6 * scale,
                "{link:?} (height {}): rule {rule}, finite difference {numeric}",
                net.nodes()[to as usize].height
            );
            checked += 1;
        }
    }
    assert_eq!(checked, (OUTPUTS + 5) * INPUTS);
}

#[test]
fn delayed_learn_equals_learning_at_the_step() {
    // Learning the step-t error one step later (lag 1) gives the same weights as learning it
    // at t, as long as nothing was learned in between.
    let mut rng = tth_core::rng::stream(5, DRAWS);
    let net = stacked_network(&mut rng, OutputLayer::Linear);
    let seq = sequence(&mut rng, OutputLayer::Linear);
    let mut now = net.clone();
    let mut later = net.clone();
    now.defer_updates();
    later.defer_updates();
    let mut pending: Option<Vec<f64>> = None;
    for (input, target) in &seq {
        let out = now.step(input).unwrap().to_vec();
        now.learn_targets(target).unwrap();
        later.step(input).unwrap();
        if let Some(err) = pending.take() {
            later.learn_errors(&err, 1).unwrap();
        }
        pending = Some(target.iter().zip(&out).map(|(t, o)| t - o).collect());
    }
    // The last step's error is learned at that step itself: lag 0.
    later.learn_errors(&pending.unwrap(), 0).unwrap();
    now.learn_online().unwrap();
    later.learn_online().unwrap();
    for to in 0..net.node_count() as u32 {
        for from in 0..INPUTS as u32 {
            let link = Link {
                to: NodeId(to),
                from: InputId(from),
            };
            let (a, b) = (now.weight(link), later.weight(link));
            assert!((a - b).abs() <= 1e-12, "{link:?}: {a} vs {b}");
        }
    }
}
