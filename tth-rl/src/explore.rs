//! Exploration: how an action is chosen from the utilities. A small trait with the strategies
//! the paper and the textbooks use; every random choice comes from the caller's seeded stream,
//! and no choice allocates (a Q-learning step allocates nothing).
//!
//! Ties: the greedy choices ([`Greedy`], and [`EpsilonGreedy`] when it exploits) break a tie
//! for the best utility at random among the tied actions, from the same stream, so a fresh
//! network (all utilities equal) does not always try action 0 first. A draw is made only when
//! there is a tie: without one the stream is not touched.

use crate::error::{Result, RlError};
use rand::RngExt;
use serde::{Deserialize, Serialize};
use tth_core::Rng;

/// Chooses an action index from one utility per action.
pub trait Exploration {
    /// The action for `utilities` (finite, one per action), drawing from `rng` if it needs to.
    fn choose(&self, utilities: &[f64], rng: &mut Rng) -> usize;
}

/// The index of the largest utility, the lowest index among ties (deterministic; the learners
/// use [`argmax_random_ties`]).
pub fn argmax(utilities: &[f64]) -> usize {
    let mut best = 0;
    for (i, &u) in utilities.iter().enumerate() {
        if u > utilities[best] {
            best = i;
        }
    }
    best
}

/// The index of the largest utility, a tie broken uniformly at random from `rng` (drawn only
/// when there is a tie).
pub fn argmax_random_ties(utilities: &[f64], rng: &mut Rng) -> usize {
    let best = argmax(utilities);
    let top = utilities[best];
    let ties = utilities.iter().filter(|&&u| u == top).count();
    if ties <= 1 {
        return best;
    }
    let k = rng.random_range(0..ties);
    utilities
        .iter()
        .enumerate()
        .filter(|&(_, &u)| u == top)
        .nth(k)
        .map_or(best, |(i, _)| i)
}

/// Draws an index from `n` unnormalised non-negative weights given by `weight` (uniform if
/// they sum to zero). The weights are computed twice rather than stored, so nothing is
/// allocated; they are the same values both times.
fn draw(n: usize, weight: impl Fn(usize) -> f64, rng: &mut Rng) -> usize {
    let total: f64 = (0..n).map(&weight).sum();
    if !(total > 0.0 && total.is_finite()) {
        return rng.random_range(0..n);
    }
    let mut x = rng.random::<f64>() * total;
    for i in 0..n {
        let w = weight(i);
        if x < w {
            return i;
        }
        x -= w;
    }
    // Rounding left a sliver past the last bin: the last non-zero weight takes it.
    (0..n).rev().find(|&i| weight(i) > 0.0).unwrap_or(0)
}

/// Draws an index from unnormalised non-negative `weights` (uniform if they sum to zero).
pub fn draw_weights(weights: &[f64], rng: &mut Rng) -> usize {
    draw(weights.len(), |i| weights[i], rng)
}

/// The paper's rule: probability proportional to utility (negative utilities count as zero),
/// with at least `min_probability` for every action.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UtilityProportional {
    /// The least probability of every action (at most `1 / actions`).
    pub min_probability: f64,
}

impl UtilityProportional {
    /// The probability of action `i` given `utilities`, whose positive parts sum to
    /// `positive_total`.
    fn probability(&self, utilities: &[f64], positive_total: f64, i: usize) -> f64 {
        let n = utilities.len() as f64;
        let floor = self.min_probability.clamp(0.0, 1.0 / n);
        if positive_total > 0.0 {
            floor + (1.0 - n * floor) * utilities[i].max(0.0) / positive_total
        } else {
            1.0 / n
        }
    }

    /// The probability of each action.
    pub fn probabilities(&self, utilities: &[f64]) -> Vec<f64> {
        let total: f64 = utilities.iter().map(|u| u.max(0.0)).sum();
        (0..utilities.len())
            .map(|i| self.probability(utilities, total, i))
            .collect()
    }
}

impl Exploration for UtilityProportional {
    fn choose(&self, utilities: &[f64], rng: &mut Rng) -> usize {
        let total: f64 = utilities.iter().map(|u| u.max(0.0)).sum();
        draw(
            utilities.len(),
            |i| self.probability(utilities, total, i),
            rng,
        )
    }
}

/// The best action, or with probability `epsilon` a uniformly random one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpsilonGreedy {
    /// The probability of a random action.
    pub epsilon: f64,
}

impl Exploration for EpsilonGreedy {
    fn choose(&self, utilities: &[f64], rng: &mut Rng) -> usize {
        if rng.random_bool(self.epsilon.clamp(0.0, 1.0)) {
            rng.random_range(0..utilities.len())
        } else {
            argmax_random_ties(utilities, rng)
        }
    }
}

/// Softmax of the utilities at `temperature`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Boltzmann {
    /// The temperature: high spreads the choice, low concentrates it on the best action.
    pub temperature: f64,
}

impl Exploration for Boltzmann {
    fn choose(&self, utilities: &[f64], rng: &mut Rng) -> usize {
        let top = utilities[argmax(utilities)];
        draw(
            utilities.len(),
            |i| ((utilities[i] - top) / self.temperature).exp(),
            rng,
        )
    }
}

/// Always the best action; ties at random among the best.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Greedy;

impl Exploration for Greedy {
    fn choose(&self, utilities: &[f64], rng: &mut Rng) -> usize {
        argmax_random_ties(utilities, rng)
    }
}

/// A serialisable choice of strategy, for configurations and reports.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ExplorationConfig {
    /// [`UtilityProportional`].
    UtilityProportional {
        /// The least probability of every action.
        min_probability: f64,
    },
    /// [`EpsilonGreedy`].
    EpsilonGreedy {
        /// The probability of a random action.
        epsilon: f64,
    },
    /// [`Boltzmann`].
    Boltzmann {
        /// The softmax temperature.
        temperature: f64,
    },
    /// [`Greedy`].
    Greedy,
}

impl ExplorationConfig {
    /// Checks the parameter's range for `actions` actions.
    pub fn validate(&self, actions: usize) -> Result<()> {
        let bad = |reason: String| RlError::InvalidConfig {
            field: "exploration",
            reason,
        };
        match *self {
            ExplorationConfig::UtilityProportional { min_probability: m } => {
                if !(m >= 0.0 && m * actions as f64 <= 1.0) {
                    return Err(bad(format!(
                        "min_probability {m} must be in [0, 1/{actions}]"
                    )));
                }
            }
            ExplorationConfig::EpsilonGreedy { epsilon } => {
                if !(0.0..=1.0).contains(&epsilon) {
                    return Err(bad(format!("epsilon {epsilon} must be in [0, 1]")));
                }
            }
            ExplorationConfig::Boltzmann { temperature } => {
                if !(temperature.is_finite() && temperature > 0.0) {
                    return Err(bad(format!("temperature {temperature} must be positive")));
                }
            }
            ExplorationConfig::Greedy => {}
        }
        Ok(())
    }
}

impl Exploration for ExplorationConfig {
    fn choose(&self, utilities: &[f64], rng: &mut Rng) -> usize {
        match *self {
            ExplorationConfig::UtilityProportional { min_probability } => {
                UtilityProportional { min_probability }.choose(utilities, rng)
            }
            ExplorationConfig::EpsilonGreedy { epsilon } => {
                EpsilonGreedy { epsilon }.choose(utilities, rng)
            }
            ExplorationConfig::Boltzmann { temperature } => {
                Boltzmann { temperature }.choose(utilities, rng)
            }
            ExplorationConfig::Greedy => Greedy.choose(utilities, rng),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frequencies(e: &dyn Exploration, u: &[f64], n: usize) -> Vec<f64> {
        let mut rng = tth_core::rng::stream(3, 0);
        let mut counts = vec![0usize; u.len()];
        for _ in 0..n {
            counts[e.choose(u, &mut rng)] += 1;
        }
        counts.iter().map(|&c| c as f64 / n as f64).collect()
    }

    #[test]
    fn utility_proportional_keeps_a_floor_and_follows_utilities() {
        let e = UtilityProportional {
            min_probability: 0.05,
        };
        let p = e.probabilities(&[0.6, 0.2, 0.0, -1.0]);
        assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!((p[0] - (0.05 + 0.8 * 0.75)).abs() < 1e-12);
        assert!((p[2] - 0.05).abs() < 1e-12 && (p[3] - 0.05).abs() < 1e-12);
        let f = frequencies(&e, &[0.6, 0.2, 0.0, -1.0], 20000);
        for (f, p) in f.iter().zip(&p) {
            assert!((f - p).abs() < 0.015, "{f} vs {p}");
        }
        assert_eq!(e.probabilities(&[0.0; 4]), vec![0.25; 4]);
    }

    #[test]
    fn greedy_epsilon_and_boltzmann() {
        assert_eq!(argmax(&[0.1, 0.5, 0.5, 0.2]), 1);
        assert_eq!(
            frequencies(&Greedy, &[0.1, 0.3, 0.2], 100),
            vec![0.0, 1.0, 0.0]
        );
        // Ties go to each tied action about equally often, never to the others.
        let f = frequencies(&Greedy, &[0.1, 0.5, 0.5, 0.5], 30000);
        assert_eq!(f[0], 0.0);
        for p in &f[1..] {
            assert!((p - 1.0 / 3.0).abs() < 0.015, "{f:?}");
        }
        // Without a tie nothing is drawn: the stream is where it was.
        let mut rng = tth_core::rng::stream(3, 0);
        Greedy.choose(&[0.1, 0.9], &mut rng);
        assert_eq!(rng, tth_core::rng::stream(3, 0));
        let f = frequencies(
            &EpsilonGreedy { epsilon: 0.2 },
            &[0.1, 0.3, 0.2, 0.0],
            20000,
        );
        assert!(
            (f[1] - 0.85).abs() < 0.015 && (f[0] - 0.05).abs() < 0.01,
            "{f:?}"
        );
        let f = frequencies(
            &Boltzmann { temperature: 0.5 },
            &[0.0, 0.5_f64.ln() * 0.5],
            20000,
        );
        assert!((f[0] - 2.0 / 3.0).abs() < 0.015, "{f:?}");
        assert!(
            ExplorationConfig::UtilityProportional {
                min_probability: 0.3
            }
            .validate(4)
            .is_err()
        );
    }
}
