//! Lin's connectionist Q-learning on a TTH: one output per action, read as its utility in the
//! context the high-level units hold. After acting at `t` and seeing `r` and the next
//! observation, the action taken is pulled towards `r + gamma * max_b O_b(t+1)` (or `r` when the
//! trial ends); the other actions get no error. The target is known only after the next
//! forward step, so the engine's delayed learn applies it to step `t` (`lag = 1`).

use crate::env::{Environment, Space};
use crate::error::{Result, RlError};
use crate::explore::Exploration;
use crate::record::{StepRecord, TrialRecord};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use tth_core::Tth;

/// The parameters of Q-learning.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct QConfig {
    /// The discount; the paper uses 0.91.
    pub gamma: f64,
    /// A trial is cut short after this many decisions.
    pub max_steps: usize,
}

impl Default for QConfig {
    fn default() -> Self {
        QConfig {
            gamma: 0.91,
            max_steps: 100,
        }
    }
}

impl QConfig {
    pub fn validate(&self) -> Result<()> {
        if !(0.0..=1.0).contains(&self.gamma) {
            return Err(RlError::InvalidConfig {
                field: "gamma",
                reason: format!("{} must be in [0, 1]", self.gamma),
            });
        }
        if self.max_steps == 0 {
            return Err(RlError::InvalidConfig {
                field: "max_steps",
                reason: "must be at least 1".into(),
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
        Space::Discrete { names } => names.len(),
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

/// Fails on a non-finite utility instead of carrying it on.
pub(crate) fn finite_outputs(outputs: &[f64], what: &str) -> Result<Vec<f64>> {
    match outputs.iter().position(|o| !o.is_finite()) {
        Some(i) => Err(RlError::NonFinite(format!("{what}, output {i}"))),
        None => Ok(outputs.to_vec()),
    }
}

/// The Q-learning target of an action: `r`, plus the discounted best next utility unless the
/// trial ended there.
pub fn q_target(reward: f64, gamma: f64, next: Option<&[f64]>) -> f64 {
    match next {
        Some(next) => reward + gamma * next.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        None => reward,
    }
}

/// One trial of online Q-learning on `net` in `env`, reset with `env_seed`.
pub fn q_learning_trial(
    net: &mut Tth,
    env: &mut dyn Environment,
    exploration: &dyn Exploration,
    rng: &mut ChaCha8Rng,
    env_seed: u64,
    config: &QConfig,
    trial: usize,
) -> Result<TrialRecord> {
    check_fit(net, env)?;
    net.reset();
    let mut observation = env.reset(env_seed);
    let mut outputs = finite_outputs(net.step(&observation)?, "Q-learning")?;
    let mut record = TrialRecord::new(trial);
    let mut errors = vec![0.0; net.outputs()];
    for _ in 0..config.max_steps {
        let action = exploration.choose(&outputs, rng);
        let t = env.step(action)?;
        record.reward += t.reward;
        errors.fill(0.0);
        let ends = t.terminated || t.truncated;
        let next = if t.terminated {
            None
        } else {
            Some(finite_outputs(net.step(&t.observation)?, "Q-learning")?)
        };
        let target = q_target(t.reward, config.gamma, next.as_deref());
        errors[action] = target - outputs[action];
        record.largest_error = record.largest_error.max(errors[action].abs());
        // A terminal step is learned at once; otherwise the next step has been taken.
        net.learn_errors(&errors, usize::from(next.is_some()))?;
        record.steps.push(StepRecord {
            observation,
            outputs,
            action,
            reward: t.reward,
        });
        record.terminated = t.terminated;
        match next {
            Some(n) if !ends => {
                observation = t.observation;
                outputs = n;
            }
            _ => break,
        }
    }
    record.solved = record.reward > 0.0;
    record.high_level_units = net.high_level_units();
    Ok(record)
}
