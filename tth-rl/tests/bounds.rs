//! What keeps a long-lived learner in bounds (issue 11): utilities that grow far beyond any
//! return the rewards allow are reported as divergence, with trial and step, while they are
//! still finite; and the continual learner keeps only its latest replays however many trials
//! succeed.

use tth_core::{GrowthConfig, GrowthRule, TthConfig};
use tth_rl::bound::DIVERGENCE_FACTOR;
use tth_rl::continual::KEPT_REPLAYS;
use tth_rl::prelude::*;
use tth_rl::rng::stream;

/// One decision: action 0 earns 1, action 1 nothing; either ends the episode.
#[derive(Debug)]
struct Lever;

impl Environment for Lever {
    fn observation_space(&self) -> Space {
        Space::unit_box(1)
    }
    fn action_space(&self) -> Space {
        Space::Discrete { n: 2 }
    }
    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError> {
        tth_rl::env::check_start(episode, 1)?;
        observation[0] = 1.0;
        Ok(())
    }
    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError> {
        if action >= 2 {
            return Err(EnvError::InvalidAction { action, actions: 2 });
        }
        observation[0] = 0.0;
        Ok(Outcome::new(if action == 0 { 1.0 } else { 0.0 }, true))
    }
}

/// A fixed network (no growth) whose every update overshoots its target: a rate of 3.5 moves
/// a utility at least 3.5 times its error, so the error grows at least 2.5-fold and flips sign
/// at every update.
fn overshooting() -> Tth {
    TthConfig::new(1, 2)
        .with_learning_rate(3.5)
        .with_growth(GrowthConfig {
            rule: GrowthRule::Never,
            ..GrowthConfig::default()
        })
        .build()
        .unwrap()
}

/// The bound for rewards of at most 1 and the paper's discount.
fn bound() -> f64 {
    DIVERGENCE_FACTOR / (1.0 - QConfig::default().gamma)
}

#[test]
fn q_learning_divergence_is_reported_while_the_utilities_are_finite() {
    let mut learner = QLearner::new(
        overshooting(),
        QConfig::default(),
        // Random actions: the rewarded one's utility is updated every other trial or so.
        ExplorationConfig::EpsilonGreedy { epsilon: 1.0 },
        stream(1, 1),
    )
    .unwrap();
    let e = (1..=2000)
        .find_map(|t| learner.trial(&mut Lever, Trial::new(t)).err())
        .expect("an overshooting rate diverges");
    // |error| grows 2.5-fold per update from 1: past 1e6 / 0.1 in about 18 updates of the
    // rewarded action, where infinity takes several hundred.
    assert!(e.trial < 150, "found only at trial {}", e.trial);
    assert_eq!(e.step, 0, "{e}");
    match e.error {
        RlError::Diverged {
            network: "Q-learning",
            value,
            bound: b,
            ..
        } => {
            assert!(value.is_finite() && value.abs() > b, "{value} {b}");
            assert!((b - bound()).abs() < 1e-6 * bound(), "{b}");
        }
        other => panic!("{other}"),
    }
    assert!(
        e.to_string()
            .contains("utilities diverged (Q-learning, output 0"),
        "{e}"
    );
}

#[test]
fn the_continual_learner_keeps_only_its_latest_replays() {
    let net = TthConfig::new(1, 2)
        .with_learning_rate(0.5)
        .with_growth(GrowthConfig {
            rule: GrowthRule::Never,
            ..GrowthConfig::default()
        })
        .build()
        .unwrap();
    let mut learner = ContinualLearner::new(net, ContinualConfig::default(), stream(3, 2)).unwrap();
    let mut successes = Vec::new();
    let mut t = 0;
    while successes.len() < KEPT_REPLAYS + 300 {
        t += 1;
        if learner.trial(&mut Lever, Trial::new(t)).unwrap().solved {
            successes.push(t);
        }
    }
    let replays = learner.replays();
    assert_eq!(replays.len(), KEPT_REPLAYS);
    let kept: Vec<usize> = replays.iter().map(|r| r.trial).collect();
    assert_eq!(kept, successes[300..]);
}
