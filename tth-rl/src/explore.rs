//! Exploration: how an action is chosen from the utilities. A small trait with the strategies
//! the paper and the textbooks use; every random choice comes from the caller's seeded stream.

use crate::error::{Result, RlError};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Chooses an action index from one utility per action.
pub trait Exploration {
    fn choose(&self, utilities: &[f64], rng: &mut ChaCha8Rng) -> usize;
}

/// The index of the largest utility; ties go to the lowest index, so that the choice is
/// deterministic (a fresh zero network always tries action 0 first).
pub fn argmax(utilities: &[f64]) -> usize {
    let mut best = 0;
    for (i, &u) in utilities.iter().enumerate() {
        if u > utilities[best] {
            best = i;
        }
    }
    best
}

/// Draws an index from unnormalised non-negative weights (uniform if they sum to zero).
fn draw(weights: &[f64], rng: &mut ChaCha8Rng) -> usize {
    let total: f64 = weights.iter().sum();
    if !(total > 0.0 && total.is_finite()) {
        return rng.random_range(0..weights.len());
    }
    let mut x = rng.random::<f64>() * total;
    for (i, &w) in weights.iter().enumerate() {
        if x < w {
            return i;
        }
        x -= w;
    }
    // Rounding left a sliver past the last bin: the last non-zero weight takes it.
    weights.iter().rposition(|&w| w > 0.0).unwrap_or(0)
}

/// The paper's rule: probability proportional to utility (negative utilities count as zero),
/// with at least `min_probability` for every action.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UtilityProportional {
    pub min_probability: f64,
}

impl UtilityProportional {
    /// The probability of each action.
    pub fn probabilities(&self, utilities: &[f64]) -> Vec<f64> {
        let n = utilities.len() as f64;
        let floor = self.min_probability.clamp(0.0, 1.0 / n);
        let positive: Vec<f64> = utilities.iter().map(|u| u.max(0.0)).collect();
        let total: f64 = positive.iter().sum();
        let free = 1.0 - n * floor;
        positive
            .iter()
            .map(|&p| {
                if total > 0.0 {
                    floor + free * p / total
                } else {
                    1.0 / n
                }
            })
            .collect()
    }
}

impl Exploration for UtilityProportional {
    fn choose(&self, utilities: &[f64], rng: &mut ChaCha8Rng) -> usize {
        draw(&self.probabilities(utilities), rng)
    }
}

/// The best action, or with probability `epsilon` a uniformly random one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpsilonGreedy {
    pub epsilon: f64,
}

impl Exploration for EpsilonGreedy {
    fn choose(&self, utilities: &[f64], rng: &mut ChaCha8Rng) -> usize {
        if rng.random_bool(self.epsilon.clamp(0.0, 1.0)) {
            rng.random_range(0..utilities.len())
        } else {
            argmax(utilities)
        }
    }
}

/// Softmax of the utilities at `temperature`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Boltzmann {
    pub temperature: f64,
}

impl Exploration for Boltzmann {
    fn choose(&self, utilities: &[f64], rng: &mut ChaCha8Rng) -> usize {
        let top = utilities[argmax(utilities)];
        let weights: Vec<f64> = utilities
            .iter()
            .map(|u| ((u - top) / self.temperature).exp())
            .collect();
        draw(&weights, rng)
    }
}

/// Always the best action (no randomness).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Greedy;

impl Exploration for Greedy {
    fn choose(&self, utilities: &[f64], _rng: &mut ChaCha8Rng) -> usize {
        argmax(utilities)
    }
}

/// A serialisable choice of strategy, for configurations and reports.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ExplorationConfig {
    UtilityProportional { min_probability: f64 },
    EpsilonGreedy { epsilon: f64 },
    Boltzmann { temperature: f64 },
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
    fn choose(&self, utilities: &[f64], rng: &mut ChaCha8Rng) -> usize {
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
    use rand::SeedableRng;

    fn frequencies(e: &dyn Exploration, u: &[f64], n: usize) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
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
