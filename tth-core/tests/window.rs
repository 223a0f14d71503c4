//! The finite window of a network's state (`Tth::memory_steps`): after a reset, a run from
//! `k - L` reaches step `k` with every activation and output of the run from the start, to the
//! bit, on random grown hierarchies and random sequences; one step fewer is not enough on a
//! chain; and where the window is not finite (the clock held on repeated inputs) it says so.

use proptest::prelude::*;
use tth_core::Clock;
use tth_core::prelude::*;

fn link(to: u32, from: u32) -> Link {
    Link {
        to: NodeId(to),
        from: InputId(from),
    }
}

/// A network of `inputs` inputs and `outputs` outputs, a unit added on each `(to, from)` of
/// `units` (taken modulo the units and inputs there are, skipping weights already taken),
/// then every weight set from `weights` in turn.
fn grown(
    inputs: usize,
    outputs: usize,
    bias: bool,
    softmax: bool,
    units: &[(usize, usize)],
    weights: &[f64],
) -> Tth {
    let output = if softmax {
        OutputLayer::Softmax
    } else {
        OutputLayer::Linear
    };
    let config = TthConfig::new(inputs, outputs)
        .with_bias(bias.then_some(1.0))
        .with_output(output);
    let mut net = config.build().unwrap();
    for &(to, from) in units {
        let l = link(
            (to % net.node_count()) as u32,
            (from % net.input_width()) as u32,
        );
        if net.modifier(l).is_none() {
            net.add_unit(l).unwrap();
        }
    }
    let mut w = weights.iter().cycle();
    for to in 0..net.node_count() {
        for from in 0..net.input_width() {
            net.set_weight(link(to as u32, from as u32), *w.next().unwrap())
                .unwrap();
        }
    }
    net
}

/// Every activation and output after stepping `inputs` from a reset, as bits.
fn state_after(net: &mut Tth, inputs: &[Vec<f64>]) -> (Vec<u64>, Vec<u64>) {
    net.reset();
    for x in inputs {
        net.step(x).unwrap();
    }
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    (bits(net.activations()), bits(net.output_values()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn a_run_from_k_minus_the_memory_reaches_k_in_the_same_state_to_the_bit(
        inputs in 1usize..4,
        outputs in 1usize..4,
        bias in any::<bool>(),
        softmax in any::<bool>(),
        units in proptest::collection::vec((0usize..16, 0usize..5), 0..14),
        weights in proptest::collection::vec(-1.5f64..1.5, 1..40),
        values in proptest::collection::vec(
            proptest::sample::select(vec![0.0, 1.0, -0.5, 2.0, 0.25]), 1..120),
    ) {
        let mut net = grown(inputs, outputs, bias, softmax, &units, &weights);
        let memory = net.memory_steps().unwrap();
        prop_assert_eq!(memory, net.max_height());
        let sequence: Vec<Vec<f64>> = values.chunks(inputs).map(|c| {
            let mut x = c.to_vec();
            x.resize(inputs, 0.0);
            x
        }).collect();
        for k in 0..sequence.len() {
            let full = state_after(&mut net, &sequence[..=k]);
            let window = state_after(&mut net, &sequence[k.saturating_sub(memory)..=k]);
            prop_assert_eq!(&full, &window, "step {} of {}, memory {}", k, sequence.len(), memory);
        }
    }
}

#[test]
fn one_step_fewer_than_the_memory_is_not_enough_on_a_chain() {
    // One input, one output, a unit on the output's weight and one on that unit's: height 2.
    let mut net = TthConfig::new(1, 1).with_bias(None).build().unwrap();
    let first = net.add_unit(link(0, 0)).unwrap();
    net.add_unit(link(first.0, 0)).unwrap();
    for to in 0..3 {
        net.set_weight(link(to, 0), 1.0).unwrap();
    }
    assert_eq!(net.memory_steps(), Some(2));
    let ones = vec![vec![1.0]; 3];
    // Top: 1 at every step; middle: 1 + top(t-1); output: 1 + middle(t-1): 1, 2, 3.
    assert_eq!(state_after(&mut net, &ones).1, vec![3f64.to_bits()]);
    assert_eq!(state_after(&mut net, &ones[1..]).1, vec![2f64.to_bits()]);
}

#[test]
fn a_clock_held_on_repeated_inputs_has_no_finite_window() {
    let net = TthConfig::new(2, 2)
        .with_clock(Clock::InputChanges)
        .build()
        .unwrap();
    assert_eq!(net.memory_steps(), None);
    let plain = TthConfig::new(2, 2).build().unwrap();
    assert_eq!(plain.memory_steps(), Some(0));
}

#[test]
fn activations_are_bounded_unless_weights_and_inputs_could_overflow() {
    let mut net = TthConfig::new(1, 1).with_bias(None).build().unwrap();
    let unit = net.add_unit(link(0, 0)).unwrap();
    net.set_weight(link(0, 0), 1.0).unwrap();
    net.set_weight(link(unit.0, 0), 1e100).unwrap();
    // The output's bound is x + x * (1e100 x): about 1e300 at x = 1e100.
    assert!(net.activations_bounded(1.0));
    assert!(net.activations_bounded(1e99));
    assert!(!net.activations_bounded(1e101));
    assert!(!net.activations_bounded(f64::INFINITY));
    assert!(!net.activations_bounded(f64::NAN));
    // The bias counts as an input: a bias of 1 and inputs of 0 still bound by 1.
    let biased = TthConfig::new(1, 1).build().unwrap();
    assert!(biased.activations_bounded(0.0));
}
