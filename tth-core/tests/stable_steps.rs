//! Stable steps and the refreshed last step. `Tth::refresh` gives the outputs a replay of the
//! whole sequence on the current weights gives; `StepSize::Stable` keeps the fixed step
//! unless the update is coupled to the newest step (then `k = 1`) or `k` would reach 2.

#[path = "common/chain.rs"]
mod chain_net;

use chain_net::chain_weights;
use tth_core::StepSize;
use tth_core::prelude::*;

/// Two inputs, one output, and a chain of `depth` units on the weight from input 0.
fn chain(depth: usize, step_size: StepSize) -> Tth {
    chain_net::chain(2, depth, step_size)
}

const A: [f64; 2] = [1.0, 0.0];
const B: [f64; 2] = [0.0, 1.0];

/// Four steps on `A` (the whole chain active at the fourth), then `next`, then the fourth step
/// learned late (`lag = 1`) with error 0.3: the weights afterwards.
fn learned_late(depth: usize, step_size: StepSize, next: [f64; 2]) -> Vec<f64> {
    let mut net = chain(depth, step_size);
    for _ in 0..4 {
        net.step(&A).unwrap();
    }
    net.step(&next).unwrap();
    net.learn_errors(&[0.3], 1).unwrap();
    chain_weights(&net)
}

fn assert_all(weights: &[f64], each: f64, what: &str) {
    for (r, w) in weights.iter().enumerate() {
        assert!((w - each).abs() < 1e-15, "{what}, row {r}: {w}, not {each}");
    }
}

#[test]
fn an_uncoupled_update_below_k_2_takes_the_fixed_step() {
    // Two units active: `G = 3`, `k = 0.5 * 3 = 1.5`. The newest input is `B`: no weight of the
    // update serves the newest step, so every weight moves by `eta * error`, as fixed steps.
    let stable = learned_late(2, StepSize::Stable, B);
    assert_all(&stable, 0.5 * 0.3, "stable, uncoupled");
    assert_eq!(stable, learned_late(2, StepSize::Fixed, B));
    // Bounded steps cut the same update to `k = 1` (`0.3 / 3` each).
    assert_all(&learned_late(2, StepSize::Bounded, B), 0.1, "bounded");
}

#[test]
fn a_coupled_update_is_held_at_k_1() {
    // The newest input is `A` again: the update moves the newest step's output too (a
    // bootstrapped target reads it). `G = 3`: each weight moves by `error / 3`, so the output
    // moves by exactly the error.
    assert_all(
        &learned_late(2, StepSize::Stable, A),
        0.1,
        "stable, coupled",
    );
    // At `k <= 1` (one unit, `G = 2`, `k = 1`) even a coupled update keeps the fixed step.
    assert_all(&learned_late(1, StepSize::Stable, A), 0.15, "stable, k = 1");
}

#[test]
fn an_uncoupled_update_at_k_2_is_held_at_k_1() {
    // Three units: `G = 4`, `k = 2`, where one update alone no longer shrinks its error.
    assert_all(
        &learned_late(3, StepSize::Stable, B),
        0.3 / 4.0,
        "stable, k = 2",
    );
}

#[test]
fn refresh_gives_what_a_replay_on_the_current_weights_gives() {
    // A grown network, a sequence of one-hot inputs, a delayed learn after every step (as
    // Q-learning does): after each, the refreshed outputs equal those of a replay of the whole
    // sequence from its start on the weights as they now stand.
    let mut net = chain(3, StepSize::Fixed);
    let second = net
        .add_unit(Link {
            to: net.output_node(0),
            from: InputId(1),
        })
        .unwrap();
    net.add_unit(Link {
        to: second,
        from: InputId(0),
    })
    .unwrap();
    let inputs: Vec<[f64; 2]> = [0, 0, 1, 0, 0, 0, 1, 1, 0, 0]
        .iter()
        .map(|&i| if i == 0 { A } else { B })
        .collect();
    net.step(&inputs[0]).unwrap();
    let mut moved = 0;
    for t in 1..inputs.len() {
        let stale = net.step(&inputs[t]).unwrap()[0];
        net.learn_errors(&[0.7 - 0.1 * t as f64], 1).unwrap();
        let refreshed = net.refresh()[0];
        let mut state = net.forward_state();
        let mut replayed = 0.0;
        for x in &inputs[..=t] {
            replayed = net.step_forward(&mut state, x).unwrap()[0];
        }
        assert!(
            (refreshed - replayed).abs() < 1e-12,
            "t {t}: {refreshed} {replayed}"
        );
        moved += usize::from((stale - replayed).abs() > 1e-9);
    }
    // Not vacuous: some delayed updates did move the newest output (the stale one differs).
    assert!(moved > 0, "{moved} of {}", inputs.len() - 1);
}
