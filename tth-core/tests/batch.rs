//! The batched path against the streams run one by one: a batched learn step of one stream is
//! `learn_targets` to the bit (growth included, the state growing with the network), and with
//! many streams every weight moves by the mean of the streams' own changes; the forward pass of
//! a large network (the faer product) gives the per-stream steps' outputs to the bit.

use faer::Mat;
use rand::RngExt;
use tth_core::prelude::*;
use tth_core::rng::{Rng, stream as rng_stream};
use tth_core::{GrowthConfig, InputId, KernelChoice, Link, NodeId, StatisticsMode};

fn config(
    inputs: usize,
    outputs: usize,
    statistics: StatisticsMode,
    kernel: KernelChoice,
) -> TthConfig {
    TthConfig {
        learning_rate: 0.2,
        kernel,
        ..TthConfig::new(inputs, outputs).with_growth(GrowthConfig {
            rule: GrowthRule::Difference { theta: 0.02 },
            max_units: Some(30),
            statistics,
            ..GrowthConfig::default()
        })
    }
}

/// Sparse-ish random inputs and targets, `steps` long.
fn stream(rng: &mut Rng, inputs: usize, outputs: usize, steps: usize) -> Vec<(Vec<f64>, Vec<f64>)> {
    (0..steps)
        .map(|_| {
            let x = (0..inputs)
                .map(|_| {
                    if rng.random_bool(0.5) {
                        0.0
                    } else {
                        rng.random_range(-1.0..1.0)
                    }
                })
                .collect();
            let t = (0..outputs).map(|_| rng.random_range(-1.0..1.0)).collect();
            (x, t)
        })
        .collect()
}

fn column(v: &[f64]) -> Mat<f64> {
    Mat::from_fn(v.len(), 1, |i, _| v[i])
}

#[test]
fn one_stream_learns_exactly_as_learn_targets() {
    for (seed, statistics) in [
        (1, StatisticsMode::EveryStep),
        (2, StatisticsMode::ActiveOnly),
        (3, StatisticsMode::OnChange),
    ] {
        let mut rng = rng_stream(seed, 0);
        let data = stream(&mut rng, 4, 3, 400);
        let mut alone = config(4, 3, statistics, KernelChoice::Loop)
            .build()
            .unwrap();
        let mut batched = alone.clone();
        let mut state = batched.batch_state(1);
        for (t, (x, target)) in data.iter().enumerate() {
            let expected = alone.step(x).unwrap().to_vec();
            let got = batched.step_batch(&mut state, column(x).as_ref()).unwrap();
            for (o, e) in expected.iter().enumerate() {
                assert_eq!(got[(o, 0)].to_bits(), e.to_bits(), "step {t}, output {o}");
            }
            let a = alone.learn_targets(target).unwrap();
            let b = batched
                .learn_batch_targets(&mut state, column(target).as_ref())
                .unwrap();
            assert_eq!(a, b, "step {t}");
        }
        assert!(
            alone.high_level_units() >= 5 && alone.max_height() >= 2,
            "{statistics:?}: {} units",
            alone.high_level_units()
        );
        // Weights, growth statistics, growth log and counters: all that learning changes.
        assert_eq!(alone.weights(), batched.weights(), "{statistics:?}");
        assert_eq!(alone.growth_log(), batched.growth_log());
        assert_eq!(alone.learn_steps(), batched.learn_steps());
        assert_eq!(alone.refused_growth(), batched.refused_growth());
        for to in 0..alone.node_count() as u32 {
            for from in 0..alone.input_width() as u32 {
                let link = Link {
                    to: NodeId(to),
                    from: InputId(from),
                };
                let (a, b) = (
                    alone.growth_statistics(link),
                    batched.growth_statistics(link),
                );
                assert_eq!(
                    (a.0.to_bits(), a.1.to_bits()),
                    (b.0.to_bits(), b.1.to_bits())
                );
            }
        }
    }
}

#[test]
fn many_streams_move_the_weights_by_the_mean_change() {
    let (inputs, outputs, b, steps) = (5, 3, 7, 6);
    let mut rng = rng_stream(11, 0);
    // A network with some stacked units and non-zero weights: grown on one stream first.
    let mut net = config(
        inputs,
        outputs,
        StatisticsMode::EveryStep,
        KernelChoice::Loop,
    )
    .build()
    .unwrap();
    for (x, t) in stream(&mut rng, inputs, outputs, 300) {
        net.step(&x).unwrap();
        net.learn_targets(&t).unwrap();
    }
    assert!(net.max_height() >= 2, "height {}", net.max_height());
    net.set_growth(GrowthConfig {
        rule: GrowthRule::Never,
        ..net.config().growth.clone()
    })
    .unwrap();
    net.reset();
    let streams: Vec<_> = (0..b)
        .map(|_| stream(&mut rng, inputs, outputs, steps))
        .collect();
    let mut batched = net.clone();
    let mut state = batched.batch_state(b);
    // `t` is a time step of every stream, not an index into one list.
    #[allow(clippy::needless_range_loop)]
    for t in 0..steps {
        let x = Mat::from_fn(inputs, b, |i, k| streams[k][t].0[i]);
        batched.step_batch(&mut state, x.as_ref()).unwrap();
    }
    let targets = Mat::from_fn(outputs, b, |o, k| streams[k][steps - 1].1[o]);
    batched
        .learn_batch_targets(&mut state, targets.as_ref())
        .unwrap();
    // Each stream alone from the same weights: its change is what a deferred learn collects.
    let mut sum = vec![0.0; net.node_count() * net.input_width()];
    for s in &streams {
        let mut alone = net.clone();
        for (x, _) in s {
            alone.step(x).unwrap();
        }
        alone.defer_updates();
        alone.learn_targets(&s[steps - 1].1).unwrap();
        let before = alone.clone();
        alone.learn_online().unwrap();
        for to in 0..net.node_count() as u32 {
            for from in 0..net.input_width() as u32 {
                let link = Link {
                    to: NodeId(to),
                    from: InputId(from),
                };
                sum[to as usize * net.input_width() + from as usize] +=
                    alone.weight(link) - before.weight(link);
            }
        }
    }
    let mut moved = 0;
    for to in 0..net.node_count() as u32 {
        for from in 0..net.input_width() as u32 {
            let link = Link {
                to: NodeId(to),
                from: InputId(from),
            };
            let expected =
                net.weight(link) + sum[to as usize * net.input_width() + from as usize] / b as f64;
            let got = batched.weight(link);
            assert!(
                (got - expected).abs() <= 1e-12 * (1.0 + expected.abs()),
                "{link:?}: {got} vs {expected}"
            );
            moved += usize::from(got != net.weight(link));
        }
    }
    // The high-level units' weights moved too, not only the outputs'.
    assert!(moved > 3 * net.input_width(), "{moved} weights moved");
}

/// Runs `b` fresh streams of `steps` random steps through `net` batched and one by one, and
/// asserts that every output of every stream is the same to the bit.
fn assert_batch_is_its_streams(net: &Tth, b: usize, steps: usize, rng: &mut Rng) {
    let inputs = net.config().inputs;
    let streams: Vec<_> = (0..b).map(|_| stream(rng, inputs, 1, steps)).collect();
    let mut state = net.batch_state(b);
    let mut alone: Vec<Tth> = (0..b).map(|_| net.clone()).collect();
    // `t` is a time step of every stream, not an index into one list.
    #[allow(clippy::needless_range_loop)]
    for t in 0..steps {
        let x = Mat::from_fn(inputs, b, |i, k| streams[k][t].0[i]);
        let out = net.step_batch(&mut state, x.as_ref()).unwrap();
        for (k, a) in alone.iter_mut().enumerate() {
            for (o, &e) in a.step(&streams[k][t].0).unwrap().iter().enumerate() {
                let got = out[(o, k)];
                assert_eq!(
                    got.to_bits(),
                    e.to_bits(),
                    "stream {k} of {b}, step {t}: {got} vs {e}"
                );
            }
        }
    }
}

#[test]
fn a_large_batch_gives_its_streams_outputs() {
    let inputs = 16;
    let mut rng = rng_stream(5, 0);
    let mut net = config(
        inputs,
        inputs,
        StatisticsMode::EveryStep,
        KernelChoice::Faer,
    )
    .build()
    .unwrap();
    for (x, t) in stream(&mut rng, inputs, inputs, 200) {
        net.step(&x).unwrap();
        net.learn_targets(&t).unwrap();
    }
    assert!(net.high_level_units() >= 10);
    net.reset();
    // Fewer streams than a register block of the corrections (64 values, 128 with AVX-512),
    // whole blocks, blocks and a tail, a block of each width and a tail.
    for b in [37, 64, 130, 200, 256] {
        assert_batch_is_its_streams(&net, b, 6, &mut rng);
    }
}

/// Runs of modifiers of one unit (summed in registers by the batch), a unit whose modifiers
/// come in two runs apart, and units on high-level units, with either kernel.
#[test]
fn runs_of_one_units_modifiers_give_the_streams_outputs() {
    let (inputs, outputs) = (8, 3);
    let mut rng = rng_stream(6, 0);
    for kernel in [KernelChoice::Loop, KernelChoice::Faer] {
        let mut net = config(inputs, outputs, StatisticsMode::EveryStep, kernel)
            .build()
            .unwrap();
        let link = |to: u32, from: u32| Link {
            to: NodeId(to),
            from: InputId(from),
        };
        let mut added = vec![];
        for (to, froms) in [(0, 0..4), (1, 0..5), (0, 4..8), (2, 3..4)] {
            for from in froms {
                added.push(net.add_unit(link(to, from)).unwrap());
            }
        }
        // Second and third heights, two on one high-level unit.
        let high = net.add_unit(link(added[0].0, 1)).unwrap();
        net.add_unit(link(added[0].0, 6)).unwrap();
        net.add_unit(link(high.0, 2)).unwrap();
        for to in 0..net.node_count() as u32 {
            for from in 0..net.input_width() as u32 {
                net.set_weight(link(to, from), rng.random_range(-0.5..0.5))
                    .unwrap();
            }
        }
        assert_eq!(net.max_height(), 3);
        for b in [5, 64, 100] {
            assert_batch_is_its_streams(&net, b, 8, &mut rng);
        }
    }
}

#[test]
fn bad_batches_are_refused_and_move_nothing() {
    let net = config(3, 2, StatisticsMode::EveryStep, KernelChoice::Loop)
        .build()
        .unwrap();
    let mut state = net.batch_state(2);
    let good = Mat::from_fn(3, 2, |i, k| (i + k) as f64);
    net.step_batch(&mut state, good.as_ref()).unwrap();
    let mut before = state.clone();
    let bad = Mat::from_fn(3, 2, |i, k| if (i, k) == (2, 1) { f64::NAN } else { 0.5 });
    let e = net.step_batch(&mut state, bad.as_ref()).unwrap_err();
    assert!(matches!(e, TthError::NonFinite { index: 2, .. }), "{e}");
    // Nothing moved: the outputs, and every later step, are those of the state before.
    assert_eq!(state.outputs(), before.outputs());
    for _ in 0..3 {
        let a = net
            .step_batch(&mut state, good.as_ref())
            .unwrap()
            .to_owned();
        let b = net
            .step_batch(&mut before, good.as_ref())
            .unwrap()
            .to_owned();
        assert_eq!(a, b);
    }
    let e = net
        .step_batch(&mut state, Mat::<f64>::zeros(2, 2).as_ref())
        .unwrap_err();
    assert!(matches!(e, TthError::StateShape(_)), "{e}");
    let mut learner = net.clone();
    let e = learner
        .learn_batch_targets(
            &mut state,
            Mat::from_fn(2, 2, |_, _| f64::INFINITY).as_ref(),
        )
        .unwrap_err();
    assert!(matches!(e, TthError::NonFinite { .. }), "{e}");
    assert_eq!(learner, net);
    let mut none = net.batch_state(0);
    assert!(
        net.step_batch(&mut none, Mat::<f64>::zeros(3, 0).as_ref())
            .is_err()
    );
}
