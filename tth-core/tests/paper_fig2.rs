//! The paper's Fig. 2: imitation of the teacher's seven sensation-action pairs in the Fig. 1
//! maze, with the paper's parameters (the default configuration).

mod common;

use common::{EVENTS, fig2_data};
use tth_core::prelude::*;

#[test]
fn fig2_learned_in_under_30_epochs_with_three_units() {
    let mut net = TthConfig::default().build().unwrap();
    let trainer = SupervisedTrainer::new(TrainerConfig {
        max_epochs: 30,
        ..TrainerConfig::default()
    });
    let report = trainer
        .train(&mut net, &fig2_data(), &mut TrainState::default(), |_| {})
        .unwrap();
    eprintln!("{report:#?}");
    assert!(report.converged, "not converged in 30 epochs");
    assert!(report.epochs < 30, "took {} epochs", report.epochs);
    assert_eq!(report.high_level_units, 3);
    for (t, (&(_, action), out)) in EVENTS
        .iter()
        .zip(&report.final_evaluation.outputs[0])
        .enumerate()
    {
        let best = (0..4).max_by(|&a, &b| out[a].total_cmp(&out[b])).unwrap();
        assert_eq!(best, action, "step {}: outputs {out:?}", t + 1);
    }
}
