//! A network's life, pruning: trained on noisy Fig. 2 demonstrations, TTH builds more units
//! than the clean task needs (the paper's remark on noise); pruning on a replay of the clean
//! events removes some without losing any of the seven decisions.
//!
//! The noise is seeded (ChaCha8, seed 3): six noisy copies of the Fig. 2 sequence, every input
//! and target value shifted uniformly within +-0.1. With this seed the network grows 5 units
//! in 30 epochs (the clean task needs 3) and pruning keeps 4; if the engine's learning changes, rerun with `--nocapture` to see the
//! new counts, and keep the assertions on what matters (fewer units, no decision lost).

mod common;

use common::{EVENTS, fig2_data, one_hot};
use rand::RngExt;
use tth_core::prelude::*;
use tth_core::prune::{replay_of, replay_outputs};
use tth_core::{PruneReason, PruneRule};

/// The random draws here: stream 0 of each seed (`tth_core::rng::stream`), the draws of the
/// seed alone.
const DRAWS: u64 = 0;

fn noisy(seed: u64, copies: usize, amplitude: f64) -> Dataset {
    let mut rng = tth_core::rng::stream(seed, DRAWS);
    let mut jitter = |v: Vec<f64>| -> Vec<f64> {
        v.into_iter()
            .map(|x| x + rng.random_range(-amplitude..=amplitude))
            .collect()
    };
    let sequences = (0..copies)
        .map(|_| {
            EVENTS
                .iter()
                .map(|&(s, a)| Step {
                    input: jitter(one_hot(s)),
                    target: Some(jitter(one_hot(a))),
                })
                .collect()
        })
        .collect();
    Dataset {
        inputs: 4,
        outputs: 4,
        sequences,
    }
}

/// How many of the seven clean decisions the network gets right (largest output).
fn decisions_right(net: &Tth) -> usize {
    let eval = SupervisedTrainer::default()
        .evaluate(net, &fig2_data())
        .unwrap();
    eval.outputs[0]
        .iter()
        .zip(EVENTS)
        .filter(|(o, (_, a))| (0..4).max_by(|&x, &y| o[x].total_cmp(&o[y])).unwrap() == *a)
        .count()
}

#[test]
fn pruning_a_network_grown_on_noise_keeps_every_decision() {
    let mut net = TthConfig::default().build().unwrap();
    SupervisedTrainer::new(TrainerConfig {
        max_epochs: 30,
        stop_when_converged: false,
        ..TrainerConfig::default()
    })
    .train(
        &mut net,
        &noisy(3, 6, 0.1),
        &mut TrainState::default(),
        |_| {},
    )
    .unwrap();
    let units_before = net.high_level_units();
    let right_before = decisions_right(&net);
    let replay = replay_of(&fig2_data());
    let reference = replay_outputs(&net, &replay).unwrap();

    let mut pruned = net.clone();
    let tolerance = 0.1;
    let report = pruned
        .prune(&PruneRule::OutputEffect { tolerance }, &replay)
        .unwrap();
    let right_after = decisions_right(&pruned);
    eprintln!(
        "units {units_before} -> {}, decisions right {right_before}/7 -> {right_after}/7\n{report:#?}",
        report.units_after
    );
    // The clean task needs 3 units (Fig. 2); noise made more.
    assert!(units_before > 3, "noise grew only {units_before} units");
    assert_eq!(right_before, 7);
    assert_eq!(report.units_before, units_before);
    assert_eq!(report.units_after, pruned.high_level_units());
    assert!(report.units_after < units_before, "nothing pruned");
    assert_eq!(right_after, 7, "pruning lost a decision");
    let removed: usize = report
        .removed
        .iter()
        .map(|r| 1 + r.with_units_above.len())
        .sum();
    assert_eq!(removed, units_before - report.units_after);
    // Together the removals stay within the tolerance, measured independently.
    let after = replay_outputs(&pruned, &replay).unwrap();
    let change = reference[0]
        .iter()
        .flatten()
        .zip(after[0].iter().flatten())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(change <= tolerance, "outputs moved by {change}");
    for r in &report.removed {
        assert!(
            matches!(r.reason, PruneReason::NegligibleEffect { max_change } if max_change <= tolerance)
        );
    }
    // A policy that keeps everything changes nothing.
    let mut kept = net.clone();
    let report = kept.prune(&PruneRule::Never, &replay).unwrap();
    assert!(report.removed.is_empty());
    assert_eq!(kept.high_level_units(), units_before);
}

#[test]
fn small_weights_policy_removes_an_idle_unit_and_what_sits_on_it() {
    let mut net = TthConfig::default().build().unwrap();
    let link = |to: u32, from: u32| Link {
        to: NodeId(to),
        from: InputId(from),
    };
    let busy = net.add_unit(link(0, 1)).unwrap();
    net.set_weight(link(busy.0, 2), 0.8).unwrap();
    let idle = net.add_unit(link(1, 0)).unwrap();
    let on_idle = net.add_unit(link(idle.0, 3)).unwrap();
    let report = net
        .prune(
            &PruneRule::SmallWeights { threshold: 0.01 },
            &replay_of(&fig2_data()),
        )
        .unwrap();
    assert_eq!(report.units_before, 3);
    assert_eq!(report.units_after, 1);
    // The newest unit (on the idle one) is judged first and goes alone; then the idle one.
    let numbers: Vec<usize> = report.removed.iter().map(|r| r.number).collect();
    assert_eq!(numbers, [4 + on_idle.0 as usize, 4 + idle.0 as usize]);
    assert_eq!(net.modifier(link(0, 1)), Some(busy));
    assert_eq!(net.modifier(link(1, 0)), None);
}
