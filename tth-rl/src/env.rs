//! The environment interface: the shape reinforcement-learning users know from Gymnasium,
//! with discrete actions (the paper's medium-level behaviours) and real-valued observations
//! (the pre-processed sensations fed to the network's input units).
//!
//! Nothing is allocated per step: the learner owns the observation buffer and the environment
//! writes into it, so a step of Q-learning through this interface allocates nothing.
//! Gymnasium's `reset(seed=..., options=...) -> (obs, info)` is [`Environment::reset`] with an
//! [`Episode`] (a seed and a start state), its `step(a) -> (obs, reward, terminated,
//! truncated, info)` is [`Environment::step`] returning an [`Outcome`], and its
//! `observation_space` and `action_space` are the methods of those names ([`Space`] is
//! `Box` or `Discrete`).

use serde::{Deserialize, Serialize};

/// What an environment's observations or actions look like.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Space {
    /// `n` discrete choices, numbered `0..n` (names, for tables, come from
    /// [`Environment::action_names`]).
    Discrete {
        /// The number of choices.
        n: usize,
    },
    /// A real vector of `dim` components, each within `[low, high]`.
    Box {
        /// The number of components.
        dim: usize,
        /// The least value of a component.
        low: f64,
        /// The greatest value of a component.
        high: f64,
    },
}

impl Space {
    /// A Box of `dim` components in `[0, 1]` (one-hot or multi-hot observations).
    pub fn unit_box(dim: usize) -> Space {
        Space::Box {
            dim,
            low: 0.0,
            high: 1.0,
        }
    }

    /// The number of components (Box) or choices (Discrete).
    pub fn size(&self) -> usize {
        match *self {
            Space::Discrete { n } => n,
            Space::Box { dim, .. } => dim,
        }
    }

    /// Whether `value` is a member of a Box space (length and bounds) or a valid choice index.
    pub fn contains(&self, value: &[f64]) -> bool {
        match *self {
            Space::Discrete { n } => value.len() == 1 && value[0] >= 0.0 && (value[0] as usize) < n,
            Space::Box { dim, low, high } => {
                value.len() == dim
                    && value
                        .iter()
                        .all(|v| v.is_finite() && *v >= low && *v <= high)
            }
        }
    }
}

/// How an episode starts: the seed of every random choice the environment makes in it, and
/// which of its start states it starts from (evaluation from every start state is
/// `0..env.start_states()`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Episode {
    /// Seeds the environment's random choices in this episode.
    pub seed: u64,
    /// The start state, `0..start_states()`.
    pub start: usize,
}

impl Episode {
    /// An episode from the first start state, seeded with `seed`.
    pub fn seeded(seed: u64) -> Self {
        Episode { seed, start: 0 }
    }

    /// The same episode from start state `start`.
    pub fn from_start(self, start: usize) -> Self {
        Episode { start, ..self }
    }
}

/// What one step of an environment reports besides the observation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// The reward for the action.
    pub reward: f64,
    /// The episode ended by the task's own logic (goal reached, stop chosen, failure).
    pub terminated: bool,
    /// The episode was cut short from outside the task (a limit on steps or time).
    pub truncated: bool,
}

impl Outcome {
    /// A step's outcome by the task's own logic: its reward, and whether it ended the episode
    /// (not truncated).
    pub fn new(reward: f64, terminated: bool) -> Self {
        Outcome {
            reward,
            terminated,
            truncated: false,
        }
    }

    /// Whether the episode is over (terminated or truncated).
    pub fn ended(&self) -> bool {
        self.terminated || self.truncated
    }
}

/// Errors an environment may report to the learner.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnvError {
    /// The action index is not in the action space.
    #[error("action {action} is outside the action space of {actions} actions")]
    InvalidAction {
        /// The action asked for.
        action: usize,
        /// The number of actions.
        actions: usize,
    },
    /// The start state is not one of the environment's.
    #[error("start state {start} does not exist (the environment has {starts})")]
    InvalidStart {
        /// The start state asked for.
        start: usize,
        /// The number of start states.
        starts: usize,
    },
    /// `step` was called on an episode that already ended, or before `reset`.
    #[error("step called on an episode that has ended; call reset first")]
    EpisodeOver,
    /// Anything the environment itself could not do (a simulator failure, say).
    #[error("environment failure: {0}")]
    Failure(String),
}

/// A task a learner acts in, one decision at a time.
///
/// Implementations must be deterministic given the [`Episode`] passed to `reset`: the same
/// episode and the same actions give the same observations and outcomes. `observation` is
/// always a buffer of `observation_space().size()` values, owned by the caller; `reset` and
/// `step` fill all of it. [`crate::env_suite::check_environment`] checks an implementation.
pub trait Environment {
    /// The observations' shape.
    fn observation_space(&self) -> Space;

    /// The actions: always [`Space::Discrete`] here.
    fn action_space(&self) -> Space;

    /// The actions' names, for tables and reports (numbers by default).
    fn action_names(&self) -> Vec<String> {
        (0..self.action_space().size())
            .map(|a| a.to_string())
            .collect()
    }

    /// How many start states `reset` can start from (1 by default).
    fn start_states(&self) -> usize {
        1
    }

    /// Starts a new episode and writes its first observation into `observation`.
    ///
    /// Errors with [`EnvError::InvalidStart`] if `episode.start >= start_states()`.
    fn reset(&mut self, episode: Episode, observation: &mut [f64]) -> Result<(), EnvError>;

    /// Carries out `action`, writes the observation after it into `observation`, and reports
    /// the reward and whether the episode ended.
    fn step(&mut self, action: usize, observation: &mut [f64]) -> Result<Outcome, EnvError>;

    /// Why the episode ended, in the task's own words (`stop_rewarded`, `collision`, ...: the
    /// names belong to the task), once `step` has reported it terminated or truncated; `None`
    /// while it runs, before the first `reset`, or from an environment that does not say (the
    /// default). A trial's record keeps it ([`TrialRecord::ending`](crate::TrialRecord)).
    fn ending(&self) -> Option<&'static str> {
        None
    }

    /// Where the robot believes it is, by its own dead reckoning since the episode's reset
    /// (wheel encoders in a simulator; the moves made, on a grid), after `reset` and after
    /// each `step`; `None` from a task without odometry (the default). Never the task's
    /// ground truth: the continual learner compares two of these to find the loops of a
    /// successful trial ([`crate::loops`]).
    fn odometry(&self) -> Option<Odometry> {
        None
    }
}

/// A pose by dead reckoning, relative to where the episode started, and how precisely two
/// poses can be told apart.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Odometry {
    /// Travelled along the start heading (any unit, the same as `resolution`).
    pub x: f64,
    /// Travelled to the left of the start heading.
    pub y: f64,
    /// Turned since the start, radians, counter-clockwise.
    pub heading: f64,
    /// Two poses nearer than this, facing within an eighth of a turn of each other, are the
    /// same place (half a cell in a maze: decision points are a cell apart at least).
    pub resolution: f64,
}

impl Odometry {
    /// Whether `self` and `other` are the same place, facing the same way.
    pub fn same_place(&self, other: &Odometry) -> bool {
        let tolerance = self.resolution.min(other.resolution);
        let turn = std::f64::consts::TAU;
        let dh = (self.heading - other.heading).rem_euclid(turn);
        let dh = dh.min(turn - dh);
        (self.x - other.x).hypot(self.y - other.y) < tolerance && dh < std::f64::consts::FRAC_PI_4
    }
}

/// The [`EnvError::InvalidStart`] check, for implementations: `Ok` if `episode.start` is
/// below `starts`.
pub fn check_start(episode: Episode, starts: usize) -> Result<(), EnvError> {
    if episode.start < starts {
        Ok(())
    } else {
        Err(EnvError::InvalidStart {
            start: episode.start,
            starts,
        })
    }
}
