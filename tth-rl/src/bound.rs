//! The divergence bound on the Q-learner's utilities: a utility estimates a
//! discounted return, and no return is larger in size than the largest reward times the
//! horizon `1 / (1 - gamma)` (the step limit when `gamma` is 1). Learning that pushes a utility
//! [`DIVERGENCE_FACTOR`] times beyond that has diverged; it is reported then
//! ([`RlError::Diverged`], with the trial and step around it), long before the values reach
//! infinity, as supervised training reports outputs far beyond their targets.
//!
//! The largest reward is the largest in size the learner has seen (at least 1, so that a
//! learner that has seen none yet is bounded too). It is saved with the learner, so that a
//! learner read back is bounded exactly as it was.

use crate::error::{Result, RlError, check_utilities};
use crate::qrule::QConfig;
use serde::{Deserialize, Serialize};

/// How many times the largest possible return a utility may reach before learning counts as
/// diverged.
pub const DIVERGENCE_FACTOR: f64 = 1e6;

/// The largest reward a learner has seen, and so the bound on its utilities.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct UtilityBound {
    largest_reward: f64,
}

impl UtilityBound {
    /// Takes a reward into account.
    pub fn see(&mut self, reward: f64) {
        if reward.is_finite() {
            self.largest_reward = self.largest_reward.max(reward.abs());
        }
    }

    /// The largest size a utility may have under the discount and step limit of `q`.
    pub fn limit(&self, q: &QConfig) -> f64 {
        let horizon = if q.gamma < 1.0 {
            1.0 / (1.0 - q.gamma)
        } else {
            q.max_steps as f64
        };
        DIVERGENCE_FACTOR * self.largest_reward.max(1.0) * horizon
    }

    /// Fails on a utility of `network` that is not finite or beyond the bound.
    pub fn check(&self, utilities: &[f64], network: &'static str, q: &QConfig) -> Result<()> {
        check_utilities(utilities, network)?;
        let bound = self.limit(q);
        match utilities.iter().position(|u| u.abs() > bound) {
            Some(output) => Err(RlError::Diverged {
                network,
                output,
                value: utilities[output],
                bound,
            }),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bound_follows_the_rewards_and_the_horizon() {
        let q = QConfig {
            gamma: 0.9,
            max_steps: 50,
        };
        let mut bound = UtilityBound::default();
        assert!((bound.limit(&q) - 1e7).abs() < 1e-3);
        bound.see(-20.0);
        bound.see(f64::NAN);
        assert!((bound.limit(&q) - 2e8).abs() < 1e-2);
        let undiscounted = QConfig { gamma: 1.0, ..q };
        assert_eq!(bound.limit(&undiscounted), 20.0 * 50.0 * DIVERGENCE_FACTOR);
        assert!(bound.check(&[1.9e8, -1.9e8], "LTM", &q).is_ok());
        let e = bound.check(&[0.0, -2.5e8], "LTM", &q).unwrap_err();
        assert_eq!(
            e.to_string(),
            "utilities diverged (LTM, output 1 is -2.5e8, beyond the bound 2.000e8: 10^6 times the \
             largest return the rewards allow): lower the learning rate"
        );
        assert!(matches!(
            bound.check(&[f64::INFINITY], "LTM", &q),
            Err(RlError::NonFinite { .. })
        ));
    }
}
