//! `Tth::moved_newest`: whether a delayed learn moved an output's value at the newest step,
//! the test by which the learners with stable steps read the next decision's utilities again
//! (`Tth::refresh`) after a coupled update only. Hand-computed on a one-unit network.

use tth_core::prelude::*;

const A: [f64; 2] = [1.0, 0.0];
const B: [f64; 2] = [0.0, 1.0];

/// Two inputs, one output, one unit on the output's weight from `A`, the unit's weights from
/// both inputs; fixed steps at the paper's `eta = 0.5`, no growth.
fn net() -> Tth {
    let mut net = TthConfig {
        inputs: 2,
        outputs: 1,
        growth: tth_core::GrowthConfig {
            rule: GrowthRule::Never,
            ..Default::default()
        },
        ..TthConfig::default()
    }
    .build()
    .unwrap();
    net.add_unit(Link {
        to: net.output_node(0),
        from: InputId(0),
    })
    .unwrap();
    net
}

/// Steps on `inputs`, then the step before the newest learned late with error 0.4: whether it
/// moved the newest output, the output the network holds and the refreshed one.
fn learned_late(inputs: &[[f64; 2]]) -> (bool, f64, f64) {
    let mut net = net();
    for x in inputs {
        net.step(x).unwrap();
    }
    net.learn_errors(&[0.4], 1).unwrap();
    let moved = net.moved_newest(1);
    let held = net.output_values()[0];
    (moved, held, net.refresh()[0])
}

#[test]
fn a_different_sensation_next_is_not_moved() {
    // A, A, then B: the update learns step 2 (`A` after `A`: the output's weight from A and
    // the unit's weight from A, each by 0.5 * 0.4 = 0.2). The newest output reads the weight
    // from B only: unchanged, 0 before and after.
    let (moved, held, fresh) = learned_late(&[A, A, B]);
    assert!(!moved);
    assert_eq!((held, fresh), (0.0, 0.0));
}

#[test]
fn the_same_sensation_next_is_moved_by_both_weights() {
    // A, A, A: the newest output is `w_A + unit`, the unit reading A at the step before: both
    // weights the update moved, so the refreshed output is 0.2 + 0.2 = 0.4 (`k = 1`), where the
    // network holds 0 (computed before the update).
    let (moved, held, fresh) = learned_late(&[A, A, A]);
    assert!(moved);
    assert_eq!(held, 0.0);
    assert!((fresh - 0.4).abs() < 1e-15, "{fresh}");
}

#[test]
fn the_same_sensation_after_another_is_moved_by_the_output_weight_alone() {
    // A, A, then B, A: the learned step is the third (B, the unit's context A: the output's
    // weight from B moves), and the newest (A after B) reads the output's weight from A and the
    // unit's weight from B: neither moved.
    let (moved, _, fresh) = learned_late(&[A, A, B, A]);
    assert!(!moved);
    assert_eq!(fresh, 0.0);
    // B, A, then A: the learned step is A after B (the output's weight from A, the unit's
    // weight from B, 0.2 each); the newest is A after A: the output's weight from A only, so
    // it moves by 0.2 (`k = 0.5` at the newest step, from an update with `k = 1` at its own).
    let (moved, held, fresh) = learned_late(&[B, A, A]);
    assert!(moved);
    assert_eq!(held, 0.0);
    assert!((fresh - 0.2).abs() < 1e-15, "{fresh}");
}

#[test]
fn an_immediate_learn_is_never_coupled() {
    let mut net = net();
    net.step(&A).unwrap();
    net.step(&A).unwrap();
    net.learn_errors(&[0.4], 0).unwrap();
    assert!(!net.moved_newest(0));
}
