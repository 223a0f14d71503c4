//! The environment interface: the shape reinforcement-learning users know from Gym-style
//! libraries, with discrete actions (the paper's medium-level behaviours) and real-valued
//! observations (the pre-processed sensations fed to the network's input units).

use serde::{Deserialize, Serialize};

/// What an environment's observations or actions look like.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Space {
    /// `n` discrete choices, each with a name for tables and reports.
    Discrete { names: Vec<String> },
    /// A real vector of `dim` components, each within `[low, high]`.
    Box { dim: usize, low: f64, high: f64 },
}

impl Space {
    /// The number of components (Box) or choices (Discrete).
    pub fn size(&self) -> usize {
        match self {
            Space::Discrete { names } => names.len(),
            Space::Box { dim, .. } => *dim,
        }
    }

    /// Whether `value` is a member of a Box space (length and bounds) or a valid choice index.
    pub fn contains(&self, value: &[f64]) -> bool {
        match self {
            Space::Discrete { names } => {
                value.len() == 1 && value[0] >= 0.0 && (value[0] as usize) < names.len()
            }
            Space::Box { dim, low, high } => {
                value.len() == *dim
                    && value
                        .iter()
                        .all(|v| v.is_finite() && *v >= *low && *v <= *high)
            }
        }
    }
}

/// What one step of an environment returns.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Transition {
    /// The observation after the action.
    pub observation: Vec<f64>,
    /// The reward for the action.
    pub reward: f64,
    /// The episode ended by the task's own logic (goal reached, stop chosen, failure).
    pub terminated: bool,
    /// The episode was cut short from outside the task (a limit on steps or time).
    pub truncated: bool,
}

/// Errors an environment may report to the learner.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnvError {
    /// The action index is not in the action space.
    #[error("action {action} is outside the action space of {actions} actions")]
    InvalidAction { action: usize, actions: usize },
    /// `step` was called on an episode that already ended, or before `reset`.
    #[error("step called on an episode that has ended; call reset first")]
    EpisodeOver,
    /// Anything the environment itself could not do (a simulator failure, say).
    #[error("environment failure: {0}")]
    Failure(String),
}

/// A task a learner acts in, one decision at a time.
///
/// Implementations must be deterministic given the seed passed to `reset`: the same seed and
/// the same actions give the same observations and rewards.
pub trait Environment {
    /// The observations' shape.
    fn observation_space(&self) -> Space;
    /// The actions: always discrete here.
    fn action_space(&self) -> Space;
    /// Starts a new episode, seeding every random choice of the environment, and returns the
    /// first observation.
    fn reset(&mut self, seed: u64) -> Vec<f64>;
    /// Carries out `action` and reports what happened.
    fn step(&mut self, action: usize) -> Result<Transition, EnvError>;
}
