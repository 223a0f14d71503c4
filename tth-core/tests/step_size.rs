//! Normalised steps: an output's step is divided by the squared length of its gradient where
//! that exceeds 1, so a deep chain of units cannot overshoot; where it is at most 1 (one-hot
//! inputs, no units) the step is the fixed one, to the bit.

use tth_core::StepSize;
use tth_core::prelude::*;

/// One input, one output, and a chain of `depth` units stacked on its only weight.
fn chain(depth: usize, step_size: StepSize) -> Tth {
    let mut net = TthConfig {
        inputs: 1,
        outputs: 1,
        step_size,
        growth: tth_core::GrowthConfig {
            rule: GrowthRule::Never,
            ..Default::default()
        },
        ..TthConfig::default()
    }
    .build()
    .unwrap();
    let mut to = net.output_node(0);
    for _ in 0..depth {
        to = net
            .add_unit(Link {
                to,
                from: InputId(0),
            })
            .unwrap();
    }
    net
}

fn weights(net: &Tth) -> Vec<f64> {
    (0..net.node_count())
        .map(|r| {
            net.weight(Link {
                to: NodeId(r as u32),
                from: InputId(0),
            })
        })
        .collect()
}

#[test]
fn a_chain_of_three_units_takes_a_quarter_step_each() {
    for (step_size, each) in [(StepSize::Fixed, 0.5 * 0.4), (StepSize::Normalised, 0.05)] {
        let mut net = chain(3, step_size);
        for _ in 0..5 {
            net.step(&[1.0]).unwrap();
        }
        net.learn_errors(&[0.4], 0).unwrap();
        for (r, w) in weights(&net).iter().enumerate() {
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
        .map(|step_size| {
            TthConfig {
                step_size,
                growth: tth_core::GrowthConfig {
                    rule: GrowthRule::Never,
                    ..Default::default()
                },
                ..TthConfig::default()
            }
            .build()
            .unwrap()
        })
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
