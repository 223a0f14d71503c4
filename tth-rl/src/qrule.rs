//! What every Q-learner here shares, whichever way it holds its utilities (a TTH, two of
//! them, a table): the parameters ([`QConfig`]), the target an action is pulled towards
//! ([`q_target`]) and the check that a network fits an environment ([`check_fit`]). A leaf:
//! the learners, the replay and the greedy rollout all use it, and it uses none of them.

use crate::env::{Environment, Space};
use crate::error::{Result, RlError};
use crate::limits::MAX_TRIALS;
use serde::{Deserialize, Serialize};
use tth_core::Tth;

/// The parameters of Q-learning.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct QConfig {
    /// The discount; the paper uses 0.91.
    pub gamma: f64,
    /// The learner's limit on decisions per trial. A trial it cuts short ends with
    /// [`TrialEnd::StepLimit`](crate::TrialEnd::StepLimit) (never silently); its last step is learned as a truncation
    /// (bootstrapped from the next observation's utilities).
    pub max_steps: usize,
}

impl Default for QConfig {
    /// The paper's discount, 0.91, and at most 100 decisions per trial.
    fn default() -> Self {
        QConfig {
            gamma: 0.91,
            max_steps: 100,
        }
    }
}

impl QConfig {
    /// Checks the parameters' ranges.
    pub fn validate(&self) -> Result<()> {
        if !(0.0..=1.0).contains(&self.gamma) {
            return Err(RlError::InvalidConfig {
                field: "gamma",
                reason: format!("{} must be in [0, 1]", self.gamma),
            });
        }
        if self.max_steps == 0 || self.max_steps > MAX_TRIALS {
            return Err(RlError::InvalidConfig {
                field: "max_steps",
                reason: format!("must be from 1 to {}, got {}", MAX_TRIALS, self.max_steps),
            });
        }
        Ok(())
    }
}

/// Checks that `net` has one input per observation component and one output per action.
pub fn check_fit(net: &Tth, env: &dyn Environment) -> Result<()> {
    let observations = env.observation_space().size();
    if net.inputs() != observations {
        return Err(RlError::Mismatch {
            what: "inputs",
            network: net.inputs(),
            env: observations,
        });
    }
    let actions = match env.action_space() {
        Space::Discrete { n } => n,
        other => other.size(),
    };
    if net.outputs() != actions {
        return Err(RlError::Mismatch {
            what: "outputs",
            network: net.outputs(),
            env: actions,
        });
    }
    Ok(())
}

/// The Q-learning target of an action: `r`, plus the discounted best next utility unless the
/// episode terminated there.
pub fn q_target(reward: f64, gamma: f64, next: Option<&[f64]>) -> f64 {
    match next {
        Some(next) => reward + gamma * next.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        None => reward,
    }
}
