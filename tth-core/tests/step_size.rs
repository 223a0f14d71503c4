//! Step rules. Normalised steps: an output's step is divided by the squared length of its
//! gradient where that exceeds 1, so a deep chain of units cannot overshoot; where it is at
//! most 1 (one-hot inputs, no units) the step is the fixed one, to the bit. Bounded steps: the
//! fixed step unless the effective step `eta * G` would pass 1, then `1 / G`.

#[path = "common/chain.rs"]
mod chain_net;

use chain_net::{chain_weights, no_growth};
use tth_core::StepSize;
use tth_core::prelude::*;

/// One input, one output, and a chain of `depth` units stacked on its only weight.
fn chain(depth: usize, step_size: StepSize) -> Tth {
    chain_net::chain(1, depth, step_size)
}

#[test]
fn a_chain_of_three_units_takes_a_quarter_step_each() {
    for (step_size, each) in [(StepSize::Fixed, 0.5 * 0.4), (StepSize::Normalised, 0.05)] {
        let mut net = chain(3, step_size);
        for _ in 0..5 {
            net.step(&[1.0]).unwrap();
        }
        net.learn_errors(&[0.4], 0).unwrap();
        for (r, w) in chain_weights(&net).iter().enumerate() {
            assert!((w - each).abs() < 1e-15, "{step_size:?}, unit {r}: {w}");
        }
    }
}

#[test]
fn normalised_steps_keep_a_deep_chain_stable_where_fixed_steps_diverge() {
    // Eight units all active: a fixed step moves the output by 0.5 * 9 = 4.5 times its error,
    // and within 1000 steps the output is far beyond any target.
    let run = |step_size| {
        let mut net = chain(8, step_size);
        let mut result = Ok(());
        for _ in 0..1000 {
            let out = net.step(&[1.0]).unwrap()[0];
            if let Err(e) = net.learn_errors(&[1.0 - out], 0) {
                result = Err(e);
                break;
            }
        }
        (result, net.output_values()[0])
    };
    let (fixed, out_fixed) = run(StepSize::Fixed);
    assert!(
        fixed.is_err() || out_fixed.abs() > 1e30,
        "{fixed:?} {out_fixed}"
    );
    let (normalised, out) = run(StepSize::Normalised);
    assert!(normalised.is_ok());
    assert!((out - 1.0).abs() < 1e-3, "normalised: {out}");
}

#[test]
fn without_units_and_with_one_hot_inputs_the_steps_are_the_fixed_ones() {
    let mut nets: Vec<Tth> = [StepSize::Fixed, StepSize::Normalised]
        .map(|step_size| no_growth(4, 4, step_size))
        .into();
    for t in 0..20 {
        let mut input = [0.0; 4];
        input[t % 4] = 1.0;
        let target = [(t % 3) as f64 * 0.5, 1.0, 0.0, -0.25];
        for net in &mut nets {
            net.step(&input).unwrap();
            net.learn_targets(&target).unwrap();
        }
    }
    let bits = |net: &Tth| -> Vec<u64> {
        let w = net.weights();
        (0..w.nrows())
            .flat_map(|i| (0..w.ncols()).map(move |j| w.get(i, j).to_bits()))
            .collect()
    };
    assert_eq!(bits(&nets[0]), bits(&nets[1]));
}

/// The effective step of one update on output 0 of `net` with constant input `x`, measured as
/// docs/long-trials.md measures it: how far the update moved the output, over its error. A
/// unit's activation reaches what it feeds a step later, so the output is read once the
/// network has `settle` steps on the new weights (more than its height). With constant inputs
/// an output is a sum of weights times input products, linear in the weights: a step moves it
/// by its step times the squared length of its gradient, exactly.
fn effective_step(net: &mut Tth, x: &[f64], error: f64, settle: usize) -> f64 {
    let mut errors = vec![0.0; net.outputs()];
    errors[0] = error;
    let before = net.step(x).unwrap()[0];
    net.learn_errors(&errors, 0).unwrap();
    (settled(net, x, settle) - before) / error
}

/// Output 0 after `settle` steps of constant input `x`.
fn settled(net: &mut Tth, x: &[f64], settle: usize) -> f64 {
    for _ in 1..settle {
        net.step(x).unwrap();
    }
    net.step(x).unwrap()[0]
}

#[test]
fn bounded_steps_are_the_fixed_ones_up_to_k_1_and_hold_deeper_chains_at_1() {
    for depth in 0..=8 {
        let mut k = [0.0; 3];
        for (i, step_size) in [StepSize::Fixed, StepSize::Normalised, StepSize::Bounded]
            .into_iter()
            .enumerate()
        {
            let mut net = chain(depth, step_size);
            for _ in 0..depth + 2 {
                net.step(&[1.0]).unwrap();
            }
            k[i] = effective_step(&mut net, &[1.0], 0.4, depth + 1);
        }
        // A chain of `depth` units, all active with input 1: the output's squared gradient
        // length is `depth + 1`.
        let fixed = 0.5 * (depth + 1) as f64;
        let expected = [fixed, 0.5, fixed.min(1.0)];
        for (got, want) in k.iter().zip(expected) {
            assert!(
                (got - want).abs() < 1e-12,
                "depth {depth}: k {k:?}, want {expected:?}"
            );
        }
    }
}

/// A tree of units on two weights of output 0 (one of them a chain of two) and multi-hot,
/// non-binary input: the gradient's squared length `G` taken by finite differences over
/// every weight, against the measured effective step of each rule.
#[test]
fn the_effective_step_is_eta_g_for_fixed_and_min_of_it_and_1_for_bounded() {
    let x = [1.0, 0.6, -0.8];
    let build = |step_size| {
        let mut net = no_growth(3, 2, step_size);
        let out = net.output_node(0);
        let a = net
            .add_unit(Link {
                to: out,
                from: InputId(0),
            })
            .unwrap();
        net.add_unit(Link {
            to: out,
            from: InputId(2),
        })
        .unwrap();
        net.add_unit(Link {
            to: a,
            from: InputId(1),
        })
        .unwrap();
        // Weights other than zero, so that every unit's output matters to the one it feeds.
        for r in 0..net.node_count() {
            for j in 0..3 {
                let w = 0.1 * (r as f64 + 1.0) - 0.07 * j as f64;
                let link = Link {
                    to: NodeId(r as u32),
                    from: InputId(j as u32),
                };
                net.set_weight(link, w).unwrap();
            }
        }
        for _ in 0..4 {
            net.step(&x).unwrap();
        }
        net
    };
    let net = build(StepSize::Fixed);
    let output = |net: &Tth| settled(&mut net.clone(), &x, 4);
    let base = output(&net);
    let h = 1e-6;
    let mut g = 0.0;
    for r in 0..net.node_count() {
        for j in 0..3 {
            let link = Link {
                to: NodeId(r as u32),
                from: InputId(j as u32),
            };
            let mut moved = net.clone();
            moved.set_weight(link, net.weight(link) + h).unwrap();
            let d = (output(&moved) - base) / h;
            g += d * d;
        }
    }
    assert!(
        g > 2.5,
        "the tree's gradient is long enough to bind: G = {g}"
    );
    for (step_size, want) in [
        (StepSize::Fixed, 0.5 * g),
        (StepSize::Normalised, 0.5),
        (StepSize::Bounded, (0.5 * g).min(1.0)),
    ] {
        let k = effective_step(&mut build(step_size), &x, 0.3, 4);
        assert!(
            (k - want).abs() < 1e-6,
            "{step_size:?}: k {k}, want {want} (G {g})"
        );
    }
}

/// The same sensation learned at consecutive decisions with the lag-1 error of Q-learning:
/// the prediction in the error is the one before the previous update, the target (the same
/// sensation's utility after it) is fresh. That is `x' = (1 + k gamma) x - k x_before`, whose
/// roots have modulus `sqrt(k)`: stable only for `k < 1`. Three inputs at 1 (no units, so no
/// delay inside the network) give `G = 3`: the paper's step, `k = 1.5`, runs away; bounded
/// steps (`k = 1`) do not grow.
#[test]
fn a_stale_lag_1_error_runs_away_at_fixed_steps_and_not_at_bounded_ones() {
    let gamma = 0.91;
    let x = [1.0; 3];
    let run = |step_size| {
        let mut net = no_growth(3, 1, step_size);
        let mut predicted = net.step(&x).unwrap()[0];
        let mut errors = Vec::new();
        for _ in 0..400 {
            let now = net.step(&x).unwrap()[0];
            let error = 0.1 + gamma * now - predicted;
            errors.push(error.abs());
            if net.learn_errors(&[error], 1).is_err() || !error.is_finite() {
                break;
            }
            predicted = now;
        }
        errors
    };
    let fixed = run(StepSize::Fixed);
    assert!(fixed.len() < 400 || fixed[399] > 1e6, "{:?}", &fixed[..10]);
    let bounded = run(StepSize::Bounded);
    assert_eq!(bounded.len(), 400);
    // At `k = 1` the roots lie on the unit circle: the oscillation neither grows nor shrinks
    // (the margin: any `k` above 1 grows, any below decays by `sqrt(k)` a decision).
    let peak = |from: usize| {
        bounded[from..from + 100]
            .iter()
            .fold(0.0_f64, |m, e| m.max(*e))
    };
    let (early, late) = (peak(10), peak(300));
    assert!(
        (late / early - 1.0).abs() < 0.01,
        "early {early}, late {late}"
    );
}
