//! The networks the step-rule tests share (`step_size.rs`, `stable_steps.rs`): one
//! output and a chain of units stacked on its weight from input 0, so that every unit of the
//! chain is active on an input with component 0 set and the chain's depth sets the gradient.

use tth_core::StepSize;
use tth_core::prelude::*;

/// A network of `inputs` and `outputs` taking `step_size` steps that never grows a unit of
/// its own: the units a test adds are the only ones.
pub fn no_growth(inputs: usize, outputs: usize, step_size: StepSize) -> Tth {
    TthConfig {
        inputs,
        outputs,
        step_size,
        growth: tth_core::GrowthConfig {
            rule: GrowthRule::Never,
            ..Default::default()
        },
        ..TthConfig::default()
    }
    .build()
    .unwrap()
}

/// `inputs` inputs, one output, no growth, and a chain of `depth` units on the output's
/// weight from input 0, each unit's own weight from input 0 again.
pub fn chain(inputs: usize, depth: usize, step_size: StepSize) -> Tth {
    let mut net = no_growth(inputs, 1, step_size);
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

/// The weight from input 0 of every row (the output, then the chain).
pub fn chain_weights(net: &Tth) -> Vec<f64> {
    (0..net.node_count())
        .map(|r| {
            net.weight(Link {
                to: NodeId(r as u32),
                from: InputId(0),
            })
        })
        .collect()
}
