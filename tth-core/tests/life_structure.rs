//! A network's life, structure: new input and output units on the trained Fig. 2 network leave
//! every existing output unchanged to the last bit, and the grown network learns a task that
//! needs them.

mod common;

use common::EVENTS;
use tth_core::prelude::*;

fn one_hot(i: usize, n: usize) -> Vec<f64> {
    let mut v = vec![0.0; n];
    v[i] = 1.0;
    v
}

fn fig2_sequence(inputs: usize, outputs: usize) -> Vec<Step> {
    EVENTS
        .iter()
        .map(|&(s, a)| Step {
            input: one_hot(s, inputs),
            target: Some(one_hot(a, outputs)),
        })
        .collect()
}

fn trained_fig2() -> Tth {
    let data = Dataset {
        inputs: 4,
        outputs: 4,
        sequences: vec![fig2_sequence(4, 4)],
    };
    let mut net = TthConfig::default().build().unwrap();
    let report = SupervisedTrainer::new(TrainerConfig::default())
        .train(&mut net, &data, &mut TrainState::default(), |_| {})
        .unwrap();
    assert!(report.converged);
    assert_eq!(net.high_level_units(), 3);
    net
}

fn run(net: &Tth, inputs: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut net = net.clone();
    net.reset();
    inputs
        .iter()
        .map(|x| net.step(x).unwrap().to_vec())
        .collect()
}

fn link(to: u32, from: u32) -> Link {
    Link {
        to: NodeId(to),
        from: InputId(from),
    }
}

#[test]
fn new_inputs_and_output_leave_the_fig2_outputs_unchanged_to_the_bit() {
    let net = trained_fig2();
    let before = run(
        &net,
        &fig2_sequence(4, 4)
            .iter()
            .map(|s| s.input.clone())
            .collect::<Vec<_>>(),
    );
    let mut grown = net.clone();
    assert_eq!(grown.add_input(), InputId(4));
    assert_eq!(grown.add_input(), InputId(5));
    assert_eq!(grown.add_output(), NodeId(4));
    assert_eq!((grown.config().inputs, grown.config().outputs), (6, 5));
    assert_eq!(
        (grown.inputs(), grown.outputs(), grown.input_width()),
        (6, 5, 6)
    );
    let after = run(
        &grown,
        &fig2_sequence(6, 5)
            .iter()
            .map(|s| s.input.clone())
            .collect::<Vec<_>>(),
    );
    for (t, (b, a)) in before.iter().zip(&after).enumerate() {
        for k in 0..4 {
            assert_eq!(b[k].to_bits(), a[k].to_bits(), "step {} output {k}", t + 1);
        }
        assert_eq!(
            a[4].to_bits(),
            0.0f64.to_bits(),
            "the new output starts silent"
        );
    }
    // The high-level units moved one row up (the new output took row 4) and still modify the
    // same weights, with the same weights and growth statistics.
    for (old_row, (to, from)) in [(4u32, (0u32, 0u32)), (5, (2, 0)), (6, (1, 0))] {
        let new_row = old_row + 1;
        assert_eq!(grown.modifier(link(to, from)), Some(NodeId(new_row)));
        assert_eq!(grown.unit_number(NodeId(new_row)), 6 + new_row as usize);
        for j in 0..4 {
            assert_eq!(net.weight(link(old_row, j)), grown.weight(link(new_row, j)));
            assert_eq!(
                net.growth_statistics(link(old_row, j)),
                grown.growth_statistics(link(new_row, j))
            );
        }
    }
    for row in 0..grown.node_count() as u32 {
        for j in 4..6 {
            assert_eq!(grown.weight(link(row, j)), 0.0);
            assert_eq!(grown.growth_statistics(link(row, j)), (0.0, 0.0));
        }
    }
    for j in 0..6 {
        assert_eq!(grown.weight(link(4, j)), 0.0);
    }
}

#[test]
fn the_grown_network_learns_a_task_that_uses_the_new_units() {
    // New sensor 4 ("beacon") and new action 4 ("dock"): after the beacon, no_light means dock,
    // which needs context from the new input; the old task must stay solved.
    let mut net = trained_fig2();
    net.add_input();
    net.add_input();
    net.add_output();
    let step = |s: usize, a: usize| Step {
        input: one_hot(s, 6),
        target: Some(one_hot(a, 5)),
    };
    let data = Dataset {
        inputs: 6,
        outputs: 5,
        sequences: vec![
            fig2_sequence(6, 5),
            vec![step(4, 4), step(0, 4), step(5, 3)],
        ],
    };
    let units_before = net.high_level_units();
    let report = SupervisedTrainer::new(TrainerConfig {
        max_epochs: 100,
        ..TrainerConfig::default()
    })
    .train(&mut net, &data, &mut TrainState::default(), |_| {})
    .unwrap();
    eprintln!("{} epochs, units {:?}", report.epochs, report.created);
    assert!(report.converged, "not converged: {report:#?}");
    // Telling no_light-after-beacon from the other no_lights needs a new high-level unit, and
    // the new weights carry the new rules.
    assert!(net.high_level_units() > units_before);
    assert!(net.weight(link(4, 4)) > 0.5, "dock <- beacon");
    assert!(net.weight(link(3, 5)) > 0.5, "stop <- input 5");
}

#[derive(Debug, Clone)]
enum Op {
    AddInput,
    AddOutput,
    Remove(usize),
    Learn(Vec<(usize, usize)>),
}

fn op() -> impl proptest::strategy::Strategy<Value = Op> {
    use proptest::prelude::*;
    prop_oneof![
        Just(Op::AddInput),
        Just(Op::AddOutput),
        (0..16usize).prop_map(Op::Remove),
        proptest::collection::vec((0..16usize, 0..16usize), 1..8).prop_map(Op::Learn),
    ]
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    /// Any sequence of structure changes and learning leaves a network that a checkpoint
    /// accepts (its tables are checked on decoding), and additions never move an old output.
    #[test]
    fn structure_changes_keep_the_network_valid(ops in proptest::collection::vec(op(), 1..10)) {
        let mut net = trained_fig2();
        for op in ops {
            let probe: Vec<Vec<f64>> = (0..5).map(|t| one_hot(t % net.inputs(), net.inputs())).collect();
            let before = run(&net, &probe);
            match &op {
                Op::AddInput => {
                    net.add_input();
                }
                Op::AddOutput => {
                    net.add_output();
                }
                Op::Remove(k) => {
                    let units: Vec<NodeId> = (net.outputs()..net.node_count())
                        .map(|r| NodeId(r as u32))
                        .collect();
                    if !units.is_empty() {
                        let unit = units[k % units.len()];
                        let above = net.units_above(unit);
                        let removed = net.remove_unit(unit).unwrap();
                        proptest::prop_assert_eq!(removed.len(), 1 + above.len());
                    }
                }
                Op::Learn(steps) => {
                    for &(s, a) in steps {
                        net.step(&one_hot(s % net.inputs(), net.inputs())).unwrap();
                        net.learn_targets(&one_hot(a % net.outputs(), net.outputs())).unwrap();
                    }
                }
            }
            if matches!(op, Op::AddInput | Op::AddOutput) {
                let padded: Vec<Vec<f64>> = probe
                    .iter()
                    .map(|x| {
                        let mut x = x.clone();
                        x.resize(net.inputs(), 0.0);
                        x
                    })
                    .collect();
                let after = run(&net, &padded);
                for (b, a) in before.iter().zip(&after) {
                    for (x, y) in b.iter().zip(a) {
                        proptest::prop_assert_eq!(x.to_bits(), y.to_bits());
                    }
                }
            }
            let ckpt = tth_core::Checkpoint {
                network: net.clone(),
                trainer: TrainerConfig::default(),
                train_state: TrainState::default(),
                rngs: Vec::new(),
            };
            let back = tth_core::Checkpoint::decode(&ckpt.encode().unwrap());
            proptest::prop_assert!(back.is_ok(), "{:?} after {:?}", back, op);
            proptest::prop_assert_eq!(back.unwrap().network, net.clone());
        }
    }
}
