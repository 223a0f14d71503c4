//! Lin's replay and the continual learner's systematic search, on the corridor whose answers
//! are known: a replayed trial updates a network exactly as the same trial online; a backward
//! pass carries the reward to the first decision; the search needs at most one failed trial
//! per wrong action; a diverging replay starts again at half the rate.

mod corridor;

use corridor::{Corridor, utilities_config};
use tth_core::Tth;
use tth_rl::prelude::*;
use tth_rl::replay::{PassRule, ReplayBuffer, replay_pass};
use tth_rl::{DemoStep, Demonstration, ReplayConfig, ReplayEnd, ReplayOrder, StoredTrial};

const PLAIN: PassRule = PassRule {
    gamma: 0.91,
    dominance_margin: None,
};

fn bits(net: &Tth) -> Vec<u64> {
    let w = net.weights();
    (0..w.nrows())
        .flat_map(|i| (0..w.ncols()).map(move |j| w.get(i, j).to_bits()))
        .collect()
}

/// A Q-learner that keeps its last trial without replaying it.
fn keeping(net: Tth, q: QConfig, seed: u64) -> QLearner {
    let explore = ExplorationConfig::UtilityProportional {
        min_probability: 0.1,
    };
    let keep = ReplayConfig {
        trials: 1,
        passes: 0,
        ..ReplayConfig::default()
    };
    QLearner::new(net, q, explore, stream(seed, 1))
        .unwrap()
        .with_replay(keep, vec![])
}

#[test]
fn a_replayed_trial_updates_the_network_exactly_as_the_trial_did_online() {
    let mut env = Corridor::new(&[0, 2, 1, 0, 2]);
    // A network that has learned a little and grown units, so the updates are not trivial.
    let mut warm = keeping(utilities_config(5).build().unwrap(), QConfig::default(), 3);
    for t in 1..=30 {
        warm.trial(&mut env, Trial::new(t)).unwrap();
    }
    let mut compared = [0usize; 2];
    for (seed, max_steps) in (1..=20).map(|s| (s, 100)).chain((1..=20).map(|s| (s, 2))) {
        // Trials that end in the task (terminated) and trials cut short by the step limit,
        // whose last target comes from the observation after it.
        let q = QConfig {
            max_steps,
            ..QConfig::default()
        };
        let before = warm.network().clone();
        let mut online = keeping(before.clone(), q, seed);
        let record = online.trial(&mut env, Trial::new(1)).unwrap();
        let stored = online.replay.buffer().newest_first().next().unwrap();
        assert_eq!(stored.steps.len(), record.step_count);
        assert_eq!(
            stored.last_observation.is_some(),
            record.end == TrialEnd::StepLimit
        );
        let mut replayed = before;
        replay_pass(
            &mut replayed,
            stored,
            ReplayOrder::Forward,
            &PLAIN,
            0,
            "test",
        )
        .unwrap();
        assert_eq!(bits(&replayed), bits(online.network()), "seed {seed}");
        assert_eq!(replayed.growth_log(), online.network().growth_log());
        assert_eq!(
            &replayed,
            online.network(),
            "the whole network, counters too"
        );
        compared[usize::from(max_steps == 2)] += usize::from(record.step_count > 1);
    }
    assert!(compared.iter().all(|&n| n >= 5), "{compared:?}");
}

/// The corridor's right path as a lesson.
fn lesson(right: &[usize]) -> StoredTrial {
    let demo = Demonstration {
        steps: right
            .iter()
            .enumerate()
            .map(|(k, &a)| DemoStep {
                observation: (0..right.len())
                    .map(|i| f64::from(u8::from(i == k)))
                    .collect(),
                action: a,
            })
            .collect(),
    };
    StoredTrial::from_demonstration(&demo, 1.0)
}

fn first_utility(net: &Tth, action: usize, states: usize) -> f64 {
    let mut state = net.forward_state();
    let mut obs = vec![0.0; states];
    obs[0] = 1.0;
    net.step_forward(&mut state, &obs).unwrap()[action]
}

#[test]
fn a_backward_pass_carries_the_reward_to_the_first_decision_a_forward_one_does_not() {
    let trial = lesson(&[0, 2, 1, 0]);
    let fresh = utilities_config(4).build().unwrap();
    let mut forward = fresh.clone();
    replay_pass(
        &mut forward,
        &trial,
        ReplayOrder::Forward,
        &PLAIN,
        0,
        "test",
    )
    .unwrap();
    assert_eq!(first_utility(&forward, 0, 4), 0.0);
    let mut backward = fresh;
    replay_pass(
        &mut backward,
        &trial,
        ReplayOrder::Backward,
        &PLAIN,
        0,
        "test",
    )
    .unwrap();
    // Each learn moves a utility halfway (eta 0.5) to its target: 0.5, then 0.5 * 0.91 * 0.5,
    // and so on down to the first decision.
    let expected = 0.5f64.powi(4) * 0.91f64.powi(3);
    assert!((first_utility(&backward, 0, 4) - expected).abs() < 1e-12);
    // Learning from the third decision on leaves the first two alone.
    let mut later = utilities_config(4).build().unwrap();
    replay_pass(&mut later, &trial, ReplayOrder::Backward, &PLAIN, 2, "test").unwrap();
    assert_eq!(first_utility(&later, 0, 4), 0.0);
}

#[test]
fn lessons_are_replayed_once_the_learner_has_earned_a_reward() {
    let right = [0, 2, 1, 0, 2];
    let demo = Demonstration {
        steps: lesson(&right)
            .steps
            .iter()
            .map(|e| DemoStep {
                observation: e.observation.clone(),
                action: e.action,
            })
            .collect(),
    };
    let config = ReplayConfig {
        lesson_passes: 1,
        ..ReplayConfig::default()
    };
    let mut env = Corridor::new(&right);
    let mut taught = QLearner::new(
        utilities_config(5).build().unwrap(),
        QConfig::default(),
        ExplorationConfig::Greedy,
        stream(1, 1),
    )
    .unwrap()
    .with_replay(config, vec![demo]);
    // Unrewarded trials replay nothing: the network is what online learning made it.
    let mut plain = taught.clone();
    plain.replay = Default::default();
    let mut t = 0;
    loop {
        t += 1;
        let a = taught.trial(&mut env, Trial::new(t)).unwrap();
        let b = plain.trial(&mut env, Trial::new(t)).unwrap();
        assert_eq!(a, b);
        if a.solved {
            break;
        }
        assert_eq!(bits(taught.network()), bits(plain.network()));
        assert!(t < 5000, "never rewarded");
    }
    // After the first reward the lesson is replayed: the first decision's utility moves.
    assert_ne!(bits(taught.network()), bits(plain.network()));
    let mut buffer = ReplayBuffer::new(2);
    for k in 0..3 {
        buffer.push(lesson(&right[..k + 1]));
    }
    let lengths: Vec<usize> = buffer.newest_first().map(|t| t.steps.len()).collect();
    assert_eq!(lengths, [3, 2], "a bounded buffer keeps the newest");
}

/// Trials until LTM's greedy path solves `env`, for a continual learner from a zero network.
fn from_scratch(right: &[usize], config: ContinualConfig, seed: u64) -> Option<usize> {
    let env = &mut Corridor::new(right);
    let net = utilities_config(right.len()).build().unwrap();
    let mut learner = ContinualLearner::new(net, config, stream(seed, 2)).unwrap();
    (1..=3000).find(|&t| {
        let solved = learner.trial(env, Trial::new(t)).unwrap().solved;
        solved
            && learner
                .greedy(env, Episode::default(), 20)
                .unwrap()
                .solved()
    })
}

#[test]
fn the_search_fails_each_wrong_action_at_most_once() {
    let right = [0, 2, 1, 0, 2, 1];
    for seed in 1..=20 {
        // Two wrong actions at each of six decisions: at most twelve failed trials, then the
        // success, which LTM's replay makes its greedy path.
        let trials = from_scratch(&right, ContinualConfig::robust(), seed).unwrap();
        assert!(trials <= 13, "seed {seed}: {trials} trials");
    }
    // Without it the paper's learner walks at random: 3^6 = 729 paths, one of them right.
    let paper: Vec<Option<usize>> = (1..=5)
        .map(|seed| from_scratch(&right, ContinualConfig::default(), seed))
        .collect();
    assert!(paper.iter().all(|t| t.is_none_or(|t| t > 13)), "{paper:?}");
}

#[test]
fn with_a_margin_the_new_action_is_preferred_and_a_diverging_replay_restarts() {
    // Learn a corridor, then the last decision changes (the api tests' scenario).
    let mut old = Corridor::new(&[0, 1, 0]);
    let mut q = QLearner::new(
        utilities_config(3).build().unwrap(),
        QConfig::default(),
        ExplorationConfig::Greedy,
        stream(2, 1),
    )
    .unwrap();
    for t in 1..=100 {
        q.trial(&mut old, Trial::new(t)).unwrap();
    }
    let mut new = Corridor::new(&[0, 1, 2]);
    let mut adapt = |net: Tth, config: ContinualConfig| {
        let mut learner = ContinualLearner::new(net, config, stream(2, 2)).unwrap();
        let found = (1..=300).any(|t| learner.trial(&mut new, Trial::new(t)).unwrap().solved);
        assert!(found);
        learner
    };
    let config = ContinualConfig {
        replay_margin: 0.1,
        ..ContinualConfig::default()
    };
    let learner = adapt(q.network().clone(), config);
    let ltm = learner.ltm();
    let mut state = ltm.forward_state();
    let mut u = Vec::new();
    for t in 0..3 {
        let mut obs = [0.0; 3];
        obs[t] = 1.0;
        u = ltm.step_forward(&mut state, &obs).unwrap().to_vec();
    }
    // The old last action is at most 0.9 of the new one's utility (1), not a near-tie.
    assert!(
        u[0] <= 0.9 + config.replay_tolerance && u[2] > 0.99,
        "{u:?}"
    );
    // A rate at which LTM's replay overshoots (STM searches at the usual rate): it diverges,
    // starts again from LTM as it was at half the rate, and says so.
    let mut fast = q.network().clone();
    fast.set_learning_rate(16.0).unwrap();
    let config = ContinualConfig {
        stm_learning_rate: Some(0.5),
        replay_restarts: 6,
        ..ContinualConfig::default()
    };
    let learner = adapt(fast.clone(), config);
    let replay = &learner.replays()[0];
    assert!(replay.restarts >= 1, "{replay:?}");
    assert_eq!(
        replay.learning_rate,
        16.0 / 2f64.powi(replay.restarts as i32)
    );
    assert!(replay.converged, "{replay:?}");
    assert_eq!(
        learner.ltm().config().learning_rate,
        16.0,
        "the rate is LTM's again"
    );
    assert_eq!(replay.end, ReplayEnd::Converged);
    // With no restarts left the replay that does not contract is abandoned, not an error:
    // LTM stays as it was (it still solves the old corridor), the success is not kept, and
    // the report says so.
    let config = ContinualConfig {
        stm_learning_rate: Some(0.5),
        replay_restarts: 0,
        ..ContinualConfig::default()
    };
    let learner = adapt(fast.clone(), config);
    let replay = &learner.replays()[0];
    assert_eq!(replay.end, ReplayEnd::Abandoned, "{replay:?}");
    assert!(!replay.converged && replay.restarts == 0, "{replay:?}");
    assert!(replay.largest_error.is_finite() && replay.sweeps >= 1);
    assert!(learner.successes().is_empty());
    assert_eq!(learner.ltm().high_level_units(), fast.high_level_units());
    assert!(
        learner
            .greedy(&mut old, Episode::default(), 20)
            .unwrap()
            .solved()
    );
}
