//! Properties every network must keep, whatever its structure and weights:
//! - creating a unit (zero incoming weights) changes no output, now or later;
//! - a batch of independent streams gives exactly the per-stream results, on grown networks
//!   and on hierarchies of several heights built at random;
//! - `reset` gives the same outputs as a freshly built network with the same weights;
//! - a run on a separate `ForwardState` gives `step`'s outputs to the bit and leaves the
//!   network as it was.

use faer::Mat;
use proptest::prelude::*;
use tth_core::prelude::*;
use tth_core::{GrowthConfig, KernelChoice};

/// A network grown by learning a random task, so its structure and weights are arbitrary.
fn grown_network(
    inputs: usize,
    outputs: usize,
    data: &[(Vec<f64>, Vec<f64>)],
    kernel: KernelChoice,
) -> Tth {
    let config = TthConfig {
        inputs,
        outputs,
        learning_rate: 0.3,
        growth: GrowthConfig {
            rule: GrowthRule::Difference { theta: 0.02 },
            max_units: Some(12),
            ..GrowthConfig::default()
        },
        kernel,
        ..TthConfig::default()
    };
    let mut net = config.build().unwrap();
    for _ in 0..3 {
        net.reset();
        for (input, target) in data {
            net.step(input).unwrap();
            net.learn_targets(target).unwrap();
        }
    }
    net
}

fn task(inputs: usize, outputs: usize) -> impl Strategy<Value = Vec<(Vec<f64>, Vec<f64>)>> {
    prop::collection::vec(
        (
            prop::collection::vec(prop_oneof![Just(0.0), Just(1.0), -1.0..1.0f64], inputs),
            prop::collection::vec(-1.0..1.0f64, outputs),
        ),
        4..16,
    )
}

fn run(net: &mut Tth, inputs: &[Vec<f64>]) -> Vec<Vec<f64>> {
    inputs
        .iter()
        .map(|i| net.step(i).unwrap().to_vec())
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn creating_a_unit_changes_no_output(
        data in task(3, 2),
        probe in prop::collection::vec(prop::collection::vec(-1.0..1.0f64, 3), 1..12),
        split in 0usize..12,
        to_pick in 0usize..100,
        from in 0u32..3,
    ) {
        let mut net = grown_network(3, 2, &data, KernelChoice::Auto);
        net.reset();
        let split = split.min(probe.len());
        let before = run(&mut net, &probe[..split]);
        let mut grown = net.clone();
        // Lift the cap, so that a unit is always added (otherwise the test would compare a
        // network with itself whenever the cap was reached).
        grown.set_growth(GrowthConfig { max_units: None, ..grown.config().growth.clone() }).unwrap();
        let free = (0..grown.node_count() * 3)
            .map(|k| {
                let row = (to_pick + k / 3) % grown.node_count();
                Link { to: NodeId(row as u32), from: InputId((from + k as u32) % 3) }
            })
            .find(|&link| grown.modifier(link).is_none())
            .expect("a network of this size always has a free weight");
        grown.add_unit(free).unwrap();
        prop_assert_eq!(grown.high_level_units(), net.high_level_units() + 1);
        let after_plain = run(&mut net, &probe[split..]);
        let after_grown = run(&mut grown, &probe[split..]);
        prop_assert_eq!(after_plain, after_grown);
        prop_assert_eq!(before.len(), split);
    }

    #[test]
    fn a_batch_gives_exactly_the_per_stream_results(
        data in task(4, 3),
        streams in prop::collection::vec(prop::collection::vec(prop::collection::vec(-1.0..1.0f64, 4), 6), 1..9),
        faer_kernel in any::<bool>(),
    ) {
        let kernel = if faer_kernel { KernelChoice::Faer } else { KernelChoice::Loop };
        let net = grown_network(4, 3, &data, kernel);
        let b = streams.len();
        let mut state = net.batch_state(b);
        let per_stream: Vec<Vec<Vec<f64>>> = streams
            .iter()
            .map(|s| {
                let mut n = net.clone();
                n.reset();
                run(&mut n, s)
            })
            .collect();
        for t in 0..6 {
            let inputs = Mat::from_fn(4, b, |i, k| streams[k][t][i]);
            let out = net.step_batch(&mut state, inputs.as_ref()).unwrap();
            for (k, expected) in per_stream.iter().enumerate() {
                for (o, &e) in expected[t].iter().enumerate() {
                    // To the bit with either kernel: the loop kernel does the very same
                    // operations, and faer's product sums each stream's column in the order
                    // of its matrix-vector product.
                    let got = out[(o, k)];
                    prop_assert_eq!(got.to_bits(), e.to_bits(), "{} vs {}", got, e);
                }
            }
        }
    }

    /// Hierarchies of up to 60 units stacked up to several heights (each unit on a random
    /// weight of a random unit made before it), random weights, a bias or none, either
    /// kernel, and stream counts that give tiles of whole and partial vector blocks, lone
    /// streams and units left out of the tiles: every stream's outputs are `step`'s to the bit.
    #[test]
    fn a_batch_of_a_random_hierarchy_gives_exactly_the_per_stream_results(
        links in prop::collection::vec((0usize..1000, 0u32..5), 1..60),
        weights in prop::collection::vec(-0.6..0.6f64, 64),
        b in prop_oneof![1usize..10, 30usize..40, Just(64), 60usize..80],
        seed in 0u64..1000,
        faer_kernel in any::<bool>(),
        bias in any::<bool>(),
    ) {
        let (inputs, outputs) = (4, 3);
        let kernel = if faer_kernel { KernelChoice::Faer } else { KernelChoice::Loop };
        let config = TthConfig {
            kernel,
            bias: bias.then_some(1.0),
            growth: GrowthConfig { rule: GrowthRule::Never, ..GrowthConfig::default() },
            ..TthConfig::new(inputs, outputs)
        };
        let mut net = config.build().unwrap();
        let width = net.input_width() as u32;
        for &(to, from) in &links {
            let link = Link { to: NodeId((to % net.node_count()) as u32), from: InputId(from % width) };
            if net.modifier(link).is_none() {
                net.add_unit(link).unwrap();
            }
        }
        let mut w = weights.iter().cycle();
        for to in 0..net.node_count() as u32 {
            for from in 0..width {
                let link = Link { to: NodeId(to), from: InputId(from) };
                net.set_weight(link, *w.next().unwrap()).unwrap();
            }
        }
        let mut rng = tth_core::rng::stream(seed, 0);
        let steps = 6;
        let streams: Vec<Vec<Vec<f64>>> = (0..b)
            .map(|_| {
                (0..steps)
                    .map(|_| (0..inputs).map(|_| rand::RngExt::random_range(&mut rng, -1.0..1.0)).collect())
                    .collect()
            })
            .collect();
        let mut alone: Vec<Tth> = (0..b).map(|_| net.clone()).collect();
        let mut state = net.batch_state(b);
        // `t` is a time step of every stream, not an index into one list.
        #[allow(clippy::needless_range_loop)]
        for t in 0..steps {
            let x = Mat::from_fn(inputs, b, |i, k| streams[k][t][i]);
            let out = net.step_batch(&mut state, x.as_ref()).unwrap();
            for (k, a) in alone.iter_mut().enumerate() {
                for (o, &e) in a.step(&streams[k][t]).unwrap().iter().enumerate() {
                    let got = out[(o, k)];
                    prop_assert_eq!(got.to_bits(), e.to_bits(), "stream {} of {}, step {}: {} vs {}", k, b, t, got, e);
                }
            }
        }
    }

    #[test]
    fn reset_gives_the_outputs_of_a_fresh_network(
        data in task(3, 3),
        junk in prop::collection::vec(prop::collection::vec(-1.0..1.0f64, 3), 1..10),
        probe in prop::collection::vec(prop::collection::vec(-1.0..1.0f64, 3), 1..10),
    ) {
        let net = grown_network(3, 3, &data, KernelChoice::Auto);
        // A fresh network with these weights: rebuild from the config and copy every weight.
        let mut fresh = net.config().build().unwrap();
        for node in net.nodes() {
            if let tth_core::NodeKind::HighLevel { link } = node.kind {
                fresh.add_unit(link).unwrap();
            }
        }
        for to in 0..net.node_count() as u32 {
            for from in 0..net.input_width() as u32 {
                let link = Link { to: NodeId(to), from: InputId(from) };
                fresh.set_weight(link, net.weight(link)).unwrap();
            }
        }
        let mut used = net.clone();
        run(&mut used, &junk);
        used.reset();
        prop_assert_eq!(run(&mut used, &probe), run(&mut fresh, &probe));
    }

    #[test]
    fn a_forward_state_runs_like_the_network_and_leaves_it_alone(
        data in task(3, 2),
        probe in prop::collection::vec(prop::collection::vec(-1.0..1.0f64, 3), 1..12),
        bias in any::<bool>(),
        faer_kernel in any::<bool>(),
    ) {
        let mut net = grown_network(3, 2, &data, KernelChoice::Auto);
        let kernel = if faer_kernel { KernelChoice::Faer } else { KernelChoice::Loop };
        let config = TthConfig { kernel, bias: bias.then_some(0.5), ..net.config().clone() };
        // Same units and weights, with the kernel and bias chosen here.
        let mut other = config.build().unwrap();
        for node in net.nodes() {
            if let tth_core::NodeKind::HighLevel { link } = node.kind {
                other.add_unit(link).unwrap();
            }
        }
        for to in 0..net.node_count() as u32 {
            for from in 0..net.input_width() as u32 {
                let link = Link { to: NodeId(to), from: InputId(from) };
                other.set_weight(link, net.weight(link)).unwrap();
            }
            if bias {
                let link = Link { to: NodeId(to), from: InputId(3) };
                other.set_weight(link, 0.25 - 0.1 * f64::from(to)).unwrap();
            }
        }
        net = other;
        net.reset();
        let before = net.clone();
        let mut state = net.forward_state();
        let apart: Vec<Vec<f64>> = probe
            .iter()
            .map(|i| net.step_forward(&mut state, i).unwrap().to_vec())
            .collect();
        prop_assert_eq!(&net, &before);
        let bits = |v: &[Vec<f64>]| v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
        prop_assert_eq!(bits(&apart), bits(&run(&mut net, &probe)));
    }
}
