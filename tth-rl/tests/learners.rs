//! The learners on small environments whose answers are known: a corridor of distinct states
//! (no hidden state), where Q-learning must converge to `gamma^(T-t)`, and where the continual
//! learner must adapt to a changed last decision by replaying its success into LTM.

use tth_core::{Preset, TthConfig};
use tth_rl::continual::{ContinualConfig, ContinualLearner};
use tth_rl::env_suite::check_environment;
use tth_rl::explore::{Exploration, ExplorationConfig, Greedy};
use tth_rl::phases::stream;
use tth_rl::{
    DemoStep, Demonstration, EnvError, Environment, QConfig, Space, Transition, greedy_rollout,
    imitate, q_learning_trial,
};

/// `len` decision points, one-hot observations; `right[k]` goes on, anything else ends the
/// trial without reward; the right action at the last point earns 1.
#[derive(Debug, Clone)]
struct Corridor {
    right: Vec<usize>,
    at: Option<usize>,
}

impl Environment for Corridor {
    fn observation_space(&self) -> Space {
        Space::Box {
            dim: self.right.len(),
            low: 0.0,
            high: 1.0,
        }
    }
    fn action_space(&self) -> Space {
        Space::Discrete {
            names: vec!["a".into(), "b".into(), "c".into()],
        }
    }
    fn reset(&mut self, _seed: u64) -> Vec<f64> {
        self.at = Some(0);
        self.observe(0)
    }
    fn step(&mut self, action: usize) -> Result<Transition, EnvError> {
        if action >= 3 {
            return Err(EnvError::InvalidAction { action, actions: 3 });
        }
        let k = self.at.ok_or(EnvError::EpisodeOver)?;
        let last = k + 1 == self.right.len();
        if action == self.right[k] && !last {
            self.at = Some(k + 1);
            return Ok(Transition {
                observation: self.observe(k + 1),
                reward: 0.0,
                terminated: false,
                truncated: false,
            });
        }
        self.at = None;
        Ok(Transition {
            observation: vec![0.0; self.right.len()],
            reward: if action == self.right[k] { 1.0 } else { 0.0 },
            terminated: true,
            truncated: false,
        })
    }
}

impl Corridor {
    fn new(right: &[usize]) -> Self {
        Corridor {
            right: right.to_vec(),
            at: None,
        }
    }
    fn observe(&self, k: usize) -> Vec<f64> {
        let mut v = vec![0.0; self.right.len()];
        v[k] = 1.0;
        v
    }
}

fn utilities_config(states: usize) -> TthConfig {
    Preset::PaperUtilities.config(states, 3)
}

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
        fn reset(&mut self, seed: u64) -> Vec<f64> {
            self.0.reset(seed)
        }
        fn step(&mut self, action: usize) -> Result<Transition, EnvError> {
            self.0.step(action % 3)
        }
    }
    check_environment(|| Lax(Corridor::new(&[0, 1])), &[1]);
}

#[test]
fn q_learning_converges_to_discounted_utilities() {
    let mut env = Corridor::new(&[0, 0, 0, 0, 0]);
    let mut net = utilities_config(5).build().unwrap();
    let q = QConfig::default();
    let mut rng = stream(1, 1);
    for trial in 1..=200 {
        let r = q_learning_trial(&mut net, &mut env, &Greedy, &mut rng, 0, &q, trial).unwrap();
        assert!(r.solved);
    }
    let utilities = greedy_rollout(&net, &mut env, 0, 10)
        .unwrap()
        .chosen_utilities();
    for (t, u) in utilities.iter().enumerate() {
        let expected = 0.91f64.powi(4 - t as i32);
        assert!((u - expected).abs() < 1e-3, "t={t}: {u} vs {expected}");
    }
    assert_eq!(
        net.high_level_units(),
        0,
        "distinct states need no context units"
    );
}

#[test]
fn q_learning_does_not_touch_actions_not_taken_and_learns_failures() {
    let mut env = Corridor::new(&[1, 0]);
    let mut net = utilities_config(2).build().unwrap();
    let q = QConfig::default();
    // Greedy on zero utilities takes action 0, which is wrong at the first point.
    let r = q_learning_trial(&mut net, &mut env, &Greedy, &mut stream(1, 1), 0, &q, 1).unwrap();
    assert!(!r.solved);
    assert_eq!(r.actions(), vec![0]);
    let mut probe = net.clone();
    probe.reset();
    // Target 0 for a zero utility: nothing to learn; the others untouched.
    assert_eq!(probe.step(&[1.0, 0.0]).unwrap(), &[0.0, 0.0, 0.0]);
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
    let mut net = TthConfig {
        inputs: 2,
        outputs: 3,
        ..TthConfig::default()
    }
    .build()
    .unwrap();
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
    let mut net = utilities_config(3).build().unwrap();
    let q = QConfig::default();
    let mut rng = stream(2, 1);
    for trial in 1..=100 {
        q_learning_trial(&mut net, &mut old, &Greedy, &mut rng, 0, &q, trial).unwrap();
    }
    let mut new = Corridor::new(&[0, 1, 2]);
    let mut learner = ContinualLearner::new(net, ContinualConfig::default()).unwrap();
    let mut solved_at = None;
    for trial in 1..=300 {
        let r = learner.trial(&mut new, &mut rng, 0, trial).unwrap();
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
    let path = greedy_rollout(learner.ltm(), &mut new, 0, 10).unwrap();
    assert!(path.solved);
    for (t, u) in path.chosen_utilities().iter().enumerate() {
        let expected = 0.91f64.powi(2 - t as i32);
        assert!((u - expected).abs() < 0.005, "t={t}: {u} vs {expected}");
    }
}
