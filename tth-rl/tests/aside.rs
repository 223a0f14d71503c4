//! Successes set aside (`successes_aside`): on an aliased pair of corridors (the same
//! observations, one decision made otherwise) the robust continual learner learns the
//! first, then the second, and gets the first back in the trial after its first failure
//! there, by following the way the second's success set aside; the paper's preset keeps
//! none. A learner saved and restored between any two trials (the checkpoint's encoding)
//! continues exactly as the one never saved.

mod corridor;

use corridor::{Corridor, utilities_config};
use tth_core::envelope::{open, seal};
use tth_rl::prelude::*;
use tth_rl::rng::stream;

const A: [usize; 4] = [0, 1, 2, 1];
const B: [usize; 4] = [0, 1, 0, 1];
const MAGIC: [u8; 8] = *b"TEST-ASD";

/// Trials until LTM's greedy path solves `env`, at most `budget`.
fn learn(learner: &mut ContinualLearner, env: &mut Corridor, budget: usize) -> Option<usize> {
    (1..=budget).find(|&t| {
        learner.trial(env, Trial::new(t)).unwrap();
        learner
            .greedy(env, Episode::default(), 20)
            .unwrap()
            .solved()
    })
}

fn learner(config: ContinualConfig, seed: u64) -> ContinualLearner {
    let net = utilities_config(A.len()).build().unwrap();
    ContinualLearner::new(net, config, stream(seed, 2)).unwrap()
}

#[test]
fn the_first_corridor_comes_back_within_two_trials_after_the_second() {
    let (mut a, mut b) = (Corridor::new(&A), Corridor::new(&B));
    for seed in 1..=10 {
        let mut l = learner(ContinualConfig::robust(), seed);
        assert!(learn(&mut l, &mut a, 500).is_some(), "seed {seed}: A");
        assert!(learn(&mut l, &mut b, 500).is_some(), "seed {seed}: B");
        assert_eq!(l.set_aside().len(), 1, "seed {seed}: A's way set aside");
        assert_eq!(l.set_aside()[0].steps.len(), A.len());
        // The first trial follows B's way and fails at the third decision (unless the
        // proportional choice takes A's action there); the second follows A's way set aside
        // and earns reward; LTM then solves A, and B goes aside.
        let back = learn(&mut l, &mut a, 500);
        assert!(
            back.is_some_and(|t| t <= 2),
            "seed {seed}: back to A in {back:?}"
        );
        assert_eq!(
            l.set_aside()[0]
                .steps
                .iter()
                .map(|e| e.action)
                .collect::<Vec<_>>(),
            B,
            "seed {seed}"
        );
        let back = learn(&mut l, &mut b, 500);
        assert!(
            back.is_some_and(|t| t <= 2),
            "seed {seed}: back to B in {back:?}"
        );
        // The paper's preset keeps nothing aside.
        let mut p = learner(ContinualConfig::default(), seed);
        learn(&mut p, &mut a, 3000);
        learn(&mut p, &mut b, 3000);
        assert!(p.set_aside().is_empty());
    }
}

#[test]
fn a_learner_restored_between_trials_continues_exactly() {
    let (mut a, mut b) = (Corridor::new(&A), Corridor::new(&B));
    let mut straight = learner(ContinualConfig::robust(), 3);
    learn(&mut straight, &mut a, 500).unwrap();
    learn(&mut straight, &mut b, 500).unwrap();
    // Saved after B's success and after the first failure on A (the way aside armed).
    let mut cuts = vec![seal(&MAGIC, &straight).unwrap()];
    let mut records = Vec::new();
    for t in 1..=6 {
        let env = if t % 3 == 0 { &mut b } else { &mut a };
        records.push(straight.trial(env, Trial::new(t)).unwrap());
        cuts.push(seal(&MAGIC, &straight).unwrap());
    }
    assert!(!straight.set_aside().is_empty());
    for (from, bytes) in cuts.iter().enumerate() {
        let mut resumed: ContinualLearner = open(&MAGIC, bytes).unwrap();
        for t in from + 1..=6 {
            let env = if t % 3 == 0 { &mut b } else { &mut a };
            let record = resumed.trial(env, Trial::new(t)).unwrap();
            assert_eq!(
                record,
                records[t - 1],
                "resumed after trial {from}, trial {t}"
            );
        }
        assert_eq!(resumed, straight, "resumed after trial {from}");
    }
}
