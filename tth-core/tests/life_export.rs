//! A network's life, export: the trained Fig. 2 network described with the paper's numbers
//! (inputs 0-3, outputs 4-7, high-level units 8, 9, 10 on the weights 4<-0, 6<-0, 5<-0).

mod common;

use common::fig2_data;
use tth_core::prelude::*;

#[test]
fn fig2_network_exports_with_the_papers_numbers() {
    let data = fig2_data();
    let mut net = TthConfig::default().build().unwrap();
    SupervisedTrainer::new(TrainerConfig::default())
        .train(&mut net, &data, &mut TrainState::default(), |_| {})
        .unwrap();
    let record = net.export();
    assert_eq!(
        record.inputs.iter().map(|i| i.number).collect::<Vec<_>>(),
        [0, 1, 2, 3]
    );
    let numbers: Vec<usize> = record.units.iter().map(|u| u.number).collect();
    assert_eq!(numbers, [4, 5, 6, 7, 8, 9, 10]);
    for (number, to, from) in [(8, 4, 0), (9, 6, 0), (10, 5, 0)] {
        let unit = record.unit(number).unwrap();
        assert_eq!(unit.kind, "high_level");
        assert_eq!(unit.height, 1);
        let link = unit.modifies.unwrap();
        assert_eq!((link.to, link.from), (to, from), "unit {number}");
    }
    // Weights are the network's, unit by unit and input by input.
    for unit in &record.units {
        let row = NodeId((unit.number - 4) as u32);
        for (j, &w) in unit.weights.iter().enumerate() {
            assert_eq!(
                w,
                net.weight(Link {
                    to: row,
                    from: InputId(j as u32)
                })
            );
        }
    }
    assert_eq!(record.unit(4).unwrap().output, Some(0));
    assert_eq!(record.max_height, 1);
    let json = serde_json::to_string(&record).unwrap();
    let mut back: tth_core::NetworkRecord = serde_json::from_str(&json).unwrap();
    // serde_json's default float parser may be off by one unit in the last place on reading
    // (exact round trips need its `float_roundtrip` feature): the export is for people, the
    // checkpoint is the exact format.
    for (b, r) in back.units.iter_mut().zip(&record.units) {
        for (x, y) in b.weights.iter_mut().zip(&r.weights) {
            assert!((*x - y).abs() <= 4.0 * f64::EPSILON * y.abs(), "{x} vs {y}");
            *x = *y;
        }
    }
    assert_eq!(back, record);
}
