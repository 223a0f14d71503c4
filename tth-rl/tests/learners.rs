//! The learners on small environments whose answers are known: a corridor of distinct states
//! (no hidden state), where Q-learning must converge to `gamma^(T-t)`, and where the continual
//! learner must adapt to a changed last decision by replaying its success into LTM.

mod corridor;

use corridor::{Corridor, utilities_config};
use tth_rl::env_suite::check_environment;
use tth_rl::explore::Exploration;
use tth_rl::prelude::*;
use tth_rl::{DemoStep, Demonstration, imitate};

#[test]
fn the_corridor_passes_the_suite() {
    check_environment(|| Corridor::new(&[0, 2, 1, 0]), &[1, 2, 3]);
}

/// An environment that takes any action index must fail the suite.
#[test]
#[should_panic(expected = "must be refused")]
fn the_suite_catches_an_environment_that_accepts_invalid_actions() {
    #[derive(Debug)]
    struct Lax(Corridor);
    impl Environment for Lax {
        fn observation_space(&self) -> Space {
            self.0.observation_space()
        }
        fn action_space(&self) -> Space {
            self.0.action_space()
        }
        fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
            self.0.reset(episode, observation)
        }
        fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
            self.0.step(action % 3, observation)
        }
    }
    check_environment(|| Lax(Corridor::new(&[0, 1])), &[1]);
}

fn q_learner(net: tth_core::Tth, seed: u64) -> QLearner {
    QLearner::new(
        net,
        QConfig::default(),
        ExplorationConfig::Greedy,
        stream(seed, 1),
    )
    .unwrap()
}

#[test]
fn q_learning_converges_to_discounted_utilities() {
    let mut env = Corridor::new(&[0, 0, 0, 0, 0]);
    let mut learner = q_learner(utilities_config(5).build().unwrap(), 1);
    let solved: Vec<bool> = (1..=200)
        .map(|t| learner.trial(&mut env, Trial::new(t)).unwrap().solved)
        .collect();
    // Greedy with ties at random: the first trials try the tied actions (a wrong one ends the
    // trial with target 0 and leaves the tie) until the utilities of the right path have
    // propagated back to the first decision; by then every trial solves.
    assert!(solved[150..].iter().all(|&s| s), "{solved:?}");
    let path = greedy_rollout(learner.network(), &mut env, Episode::default(), 10).unwrap();
    assert_eq!(path.tied_decisions, 0);
    for (t, u) in path.chosen_utilities().iter().enumerate() {
        let expected = 0.91f64.powi(4 - t as i32);
        assert!((u - expected).abs() < 1e-3, "t={t}: {u} vs {expected}");
    }
    assert_eq!(
        learner.network().high_level_units(),
        0,
        "distinct states need no context units"
    );
}

#[test]
fn q_learning_does_not_touch_actions_not_taken_and_learns_failures() {
    let mut env = Corridor::new(&[1, 0]);
    // Greedy on zero utilities breaks the three-way tie at random: over seeds it tries every
    // action first, so a fresh network does not always try action 0.
    let mut firsts = [0usize; 3];
    for seed in 0..30 {
        let mut learner = q_learner(utilities_config(2).build().unwrap(), seed);
        let r = learner
            .trial(&mut env, Trial::new(1).keeping_steps())
            .unwrap();
        let first = r.actions()[0];
        firsts[first] += 1;
        if first != 1 {
            assert!(!r.solved);
            assert_eq!((r.step_count, r.end), (1, TrialEnd::Terminated));
            // Target 0 for a zero utility: nothing to learn; the others untouched.
            let net = learner.network();
            let mut state = net.forward_state();
            assert_eq!(
                net.step_forward(&mut state, &[1.0, 0.0]).unwrap(),
                &[0.0; 3]
            );
        }
    }
    assert!(firsts.iter().all(|&n| n >= 5), "first actions {firsts:?}");
}

#[test]
fn trials_report_their_end_and_keep_the_failed_record() {
    // A step limit that cuts the trial short says so.
    let mut env = Corridor::new(&[0, 0, 0, 0, 0]);
    let q = QConfig {
        max_steps: 2,
        ..QConfig::default()
    };
    let net = utilities_config(5).build().unwrap();
    let exploration = ExplorationConfig::EpsilonGreedy { epsilon: 0.0 };
    let mut learner = QLearner::new(net, q, exploration, stream(3, 1)).unwrap();
    let ends: Vec<TrialEnd> = (1..=40)
        .map(|t| learner.trial(&mut env, Trial::new(t)).unwrap().end)
        .collect();
    assert!(ends.contains(&TrialEnd::StepLimit), "{ends:?}");
    assert!(
        ends.iter()
            .all(|e| matches!(e, TrialEnd::StepLimit | TrialEnd::Terminated))
    );
    // A hook that stops: the trial ends after that decision, named as stopped (on a learned
    // corridor, so that the first decision does not end it anyway).
    let mut env = Corridor::new(&[0, 0, 0]);
    let mut learner = q_learner(utilities_config(3).build().unwrap(), 4);
    let mut trials = 0;
    while !learner
        .greedy(&mut env, Episode::default(), 5)
        .unwrap()
        .solved()
    {
        trials += 1;
        assert!(trials < 1000, "the corridor is never learned");
        learner.trial(&mut env, Trial::new(trials)).unwrap();
    }
    let mut seen = Vec::new();
    let r = learner
        .trial_with(&mut env, Trial::new(7), &mut |view| {
            seen.push((view.trial, view.step, view.network.is_some()));
            Flow::Stop
        })
        .unwrap();
    assert_eq!((r.end, r.step_count), (TrialEnd::Stopped, 1));
    assert_eq!(seen, vec![(7, 1, true)]);
    let mut env = Corridor::new(&[0, 0, 0, 0, 0]);
    // A network that does not fit: the error names the trial and keeps its record.
    let mut learner = q_learner(utilities_config(4).build().unwrap(), 1);
    let e = learner
        .trial(&mut env, Trial::new(9).seeded(5))
        .unwrap_err();
    assert_eq!((e.trial, e.step, e.record.end), (9, 0, TrialEnd::Failed));
    assert_eq!(e.record.episode, Episode::seeded(5));
    assert!(
        e.to_string()
            .starts_with("trial 9, after 0 steps: the network has 4 inputs"),
        "{e}"
    );
    // Divergence names the network and the output, after how many steps.
    let net = utilities_config(5)
        .with_learning_rate(1e200)
        .with_initial_weights(tth_core::InitialWeights::Uniform {
            range: 0.5,
            seed: 1,
        })
        .build()
        .unwrap();
    let mut learner = q_learner(net, 1);
    let e = (1..=50)
        .find_map(|t| learner.trial(&mut env, Trial::new(t)).err())
        .expect("a rate of 1e200 diverges");
    assert!(
        matches!(
            e.error,
            RlError::Engine(tth_core::TthError::Diverged { .. })
                | RlError::NonFinite {
                    network: "Q-learning",
                    ..
                }
                | RlError::Diverged {
                    network: "Q-learning",
                    ..
                }
        ),
        "{e}"
    );
    assert_eq!(e.record.step_count, e.step);
}

#[test]
fn exploration_is_seeded() {
    let e = ExplorationConfig::UtilityProportional {
        min_probability: 0.1,
    };
    let draws = |seed| {
        let mut rng = stream(seed, 1);
        (0..50)
            .map(|_| e.choose(&[0.2, 0.5, 0.3], &mut rng))
            .collect::<Vec<_>>()
    };
    assert_eq!(draws(4), draws(4));
    assert_ne!(draws(4), draws(5));
}

#[test]
fn imitation_learns_a_demonstration_with_hidden_state() {
    // Observation 0 needs action 0 first, action 2 after observation 1.
    let o = |k: usize| {
        let mut v = vec![0.0; 2];
        v[k] = 1.0;
        v
    };
    let demo = Demonstration {
        steps: vec![
            DemoStep {
                observation: o(0),
                action: 0,
            },
            DemoStep {
                observation: o(1),
                action: 1,
            },
            DemoStep {
                observation: o(0),
                action: 2,
            },
        ],
    };
    let mut net = TthConfig::new(2, 3).build().unwrap();
    let trainer = tth_core::TrainerConfig {
        max_epochs: 200,
        ..Default::default()
    };
    let report = imitate(&mut net, &[demo], &trainer).unwrap();
    assert!(report.converged);
    assert!(report.high_level_units >= 1);
    let outs = &report.final_evaluation.outputs[0];
    let best: Vec<usize> = outs.iter().map(|o| tth_rl::explore::argmax(o)).collect();
    assert_eq!(best, vec![0, 1, 2]);
}

#[test]
fn continual_learner_adapts_by_replay_and_copies_ltm_to_stm() {
    // Learn a corridor, then the last decision changes.
    let mut old = Corridor::new(&[0, 1, 0]);
    let mut q = q_learner(utilities_config(3).build().unwrap(), 2);
    for trial in 1..=100 {
        q.trial(&mut old, Trial::new(trial)).unwrap();
    }
    assert!(q.greedy(&mut old, Episode::default(), 10).unwrap().solved());
    let mut new = Corridor::new(&[0, 1, 2]);
    let config = ContinualConfig::default();
    let mut learner = ContinualLearner::new(q.into_network(), config, stream(2, 2)).unwrap();
    let mut solved_at = None;
    for trial in 1..=300 {
        let r = learner.trial(&mut new, Trial::new(trial)).unwrap();
        if r.solved {
            solved_at = Some(trial);
            break;
        }
    }
    assert!(solved_at.is_some(), "never found the new last action");
    let replay = &learner.replays()[0];
    assert!(replay.converged, "{replay:?}");
    assert_eq!(
        learner.stm(),
        learner.ltm(),
        "STM is a fresh copy of the new LTM"
    );
    // LTM along the new path: the utilities gamma^(T-t). LTM learns from successes only, so
    // the old last action keeps its utility of about 1 (both actions ended with reward 1 in
    // its experience); the replay guarantees the new one is within its tolerance of the best,
    // not above it, so the greedy choice between the two is a near-tie.
    let ltm = learner.ltm();
    let mut state = ltm.forward_state();
    for (t, &action) in [0, 1, 2].iter().enumerate() {
        let mut obs = [0.0; 3];
        obs[t] = 1.0;
        let u = ltm.step_forward(&mut state, &obs).unwrap();
        let expected = 0.91f64.powi(2 - t as i32);
        assert!(
            (u[action] - expected).abs() < 0.005,
            "t={t}: {u:?} vs {expected}"
        );
        let best = u.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert!(u[action] >= best - config.replay_tolerance, "t={t}: {u:?}");
    }
}
