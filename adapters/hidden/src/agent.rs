//! The learners `tth bench-rl` compares, behind one interface: a TTH learning utilities by
//! Lin's Q-learning, and the windowed tabular baseline.

use super::task::Task;
use super::ties::{TieOrder, Ties};
use serde::{Deserialize, Serialize};
use tth_core::{Clock, GrowthRule, Preset, StatisticsMode, TthConfig};
use tth_rl::tabular::TableGreedy;
use tth_rl::windowed::Window;
use tth_rl::{
    Environment, ExplorationConfig, GreedyPolicy, Learner, QConfig, QLearner, Result, Rng, Trial,
    TthPolicy, WindowedConfig, WindowedQ,
};

/// A learner and its settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LearnerSpec {
    /// Q-learning on a TTH; the configuration's inputs and outputs are set from the task.
    Tth {
        network: TthConfig,
        exploration: ExplorationConfig,
        /// How ties between equally good actions are broken.
        #[serde(default)]
        ties: Ties,
    },
    /// Tabular Q-learning on the last `window` observations and actions.
    Windowed {
        config: WindowedConfig,
        exploration: ExplorationConfig,
    },
}

/// The settings of a TTH Q-learner searched over: the paper's utility network with these
/// changes, epsilon-greedy exploration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TthSettings {
    /// The learning rate.
    pub eta: f64,
    /// The difference growth test's Theta.
    pub theta: f64,
    /// The averaging rate of the growth statistics.
    pub sigma: f64,
    /// Statistics only when a weight's input is active (else every step).
    pub active_only: bool,
    /// The probability of a random action.
    pub epsilon: f64,
    /// When the hierarchy's memory moves: every step (Ring's), or only when the observation
    /// changes.
    #[serde(default)]
    pub clock: Clock,
    /// Ties broken at every step (the engine's exploration) or by one order per trial.
    #[serde(default)]
    pub ties: Ties,
}

impl TthSettings {
    /// The settings, in the order of the fields.
    pub const fn new(eta: f64, theta: f64, sigma: f64, active_only: bool, epsilon: f64) -> Self {
        TthSettings {
            eta,
            theta,
            sigma,
            active_only,
            epsilon,
            clock: Clock::EveryStep,
            ties: Ties::EachStep,
        }
    }

    /// The same settings with ties broken as `ties` says.
    pub const fn with_ties(self, ties: Ties) -> Self {
        TthSettings { ties, ..self }
    }

    /// The same settings with another clock.
    pub const fn with_clock(self, clock: Clock) -> Self {
        TthSettings { clock, ..self }
    }

    /// The learner.
    pub fn spec(&self) -> LearnerSpec {
        let mut network = Preset::PaperUtilities.config(1, 1);
        network.learning_rate = self.eta;
        network.growth.rule = GrowthRule::Difference { theta: self.theta };
        network.growth.sigma = self.sigma;
        if self.active_only {
            network.growth.statistics = StatisticsMode::ActiveOnly;
        }
        network.clock = self.clock;
        LearnerSpec::Tth {
            network,
            exploration: ExplorationConfig::EpsilonGreedy {
                epsilon: self.epsilon,
            },
            ties: self.ties,
        }
    }
}

impl TthSettings {
    /// The settings chosen for `task` on seeds 101-110: the cheese maze with eta 0.3, Theta
    /// 0.01, sigma 0.3, epsilon 0.2; the T-maze, whose signal must cross the corridor, with
    /// the hierarchy's clock moving only when the observation changes (so the corridor is one
    /// step of memory, not `N`), ties broken by one order per trial (so that before any reward
    /// the learner does not random-walk the corridor), statistics only when a weight's input
    /// is active, eta 0.02, Theta 0.03, sigma 0.1, epsilon 0.1 (see [`TthSettings::ring_tmaze`]
    /// for the setting chosen under Ring's clock and ties); the Tiger problem with eta 0.3,
    /// Theta 0.2, sigma 0.3, epsilon 0.2.
    pub fn chosen(task: &Task) -> TthSettings {
        match task {
            Task::Cheese => TthSettings::new(0.3, 0.01, 0.3, false, 0.2),
            Task::TMaze { .. } => TthSettings::new(0.02, 0.03, 0.1, true, 0.1)
                .with_clock(Clock::InputChanges)
                .with_ties(Ties::EachTrial),
            Task::Tiger { .. } => TthSettings::new(0.3, 0.2, 0.3, false, 0.2),
        }
    }

    /// The T-maze's settings chosen on seeds 101-110 among those with Ring's clock and ties
    /// broken at every step (the engine's rules as published), judged at N = 2, 8 and 16 (none
    /// of them passes at 40): a chain of units, one per move of corridor, carries the signal
    /// (larger rates diverge along it).
    pub const fn ring_tmaze() -> TthSettings {
        TthSettings::new(0.02, 0.03, 0.05, true, 0.1)
    }
}

impl LearnerSpec {
    /// The TTH learner's settings for `task`, chosen on seeds 101-110 (docs/hidden-state-benchmarks.md's
    /// hidden-state section gives the search; `examples/hidden_state_search.rs` repeats it).
    pub fn tth_for(task: &Task) -> LearnerSpec {
        TthSettings::chosen(task).spec()
    }

    /// The windowed baseline's settings for `task` and `window`, chosen on seeds 101-110:
    /// learning rate 1 (0.3 for window 2 on the noisy Tiger problem), epsilon 0.2 (0.1 on the
    /// T-maze).
    pub fn windowed_for(task: &Task, window: usize) -> LearnerSpec {
        let (learning_rate, epsilon) = match task {
            Task::Cheese => (1.0, 0.2),
            Task::TMaze { .. } => (1.0, 0.1),
            Task::Tiger { .. } if window == 2 => (0.3, 0.2),
            Task::Tiger { .. } => (1.0, 0.2),
        };
        LearnerSpec::windowed(window, learning_rate, epsilon)
    }

    /// The windowed baseline with epsilon-greedy exploration.
    pub fn windowed(window: usize, learning_rate: f64, epsilon: f64) -> LearnerSpec {
        LearnerSpec::Windowed {
            config: WindowedConfig {
                window,
                learning_rate,
            },
            exploration: ExplorationConfig::EpsilonGreedy { epsilon },
        }
    }

    /// A short name for tables: `tth`, `window-1`, ...
    pub fn name(&self) -> String {
        match self {
            LearnerSpec::Tth { .. } => "tth".into(),
            LearnerSpec::Windowed { config, .. } => format!("window-{}", config.window),
        }
    }

    /// A fresh learner for a task of `observations` and `actions`, with the discount and the
    /// step limit of `config`, exploring from `rng` (and drawing the TTH's per-trial tie
    /// orders, if any, from `orders`).
    pub fn build(
        &self,
        observations: usize,
        actions: usize,
        config: QConfig,
        rng: Rng,
        orders: Rng,
    ) -> Result<Agent> {
        Ok(match self {
            LearnerSpec::Tth {
                network,
                exploration,
                ties,
            } => {
                let exploration = TieOrder::new(*exploration, *ties, actions, orders)?;
                let network = TthConfig {
                    inputs: observations,
                    outputs: actions,
                    ..network.clone()
                };
                Agent::Tth(Box::new(QLearner::new(
                    network.build()?,
                    config,
                    exploration,
                    rng,
                )?))
            }
            LearnerSpec::Windowed {
                config: windowed,
                exploration,
            } => {
                exploration.validate(actions)?;
                Agent::Windowed(Box::new(WindowedQ::new(
                    actions,
                    *windowed,
                    config,
                    *exploration,
                    rng,
                )?))
            }
        })
    }
}

/// A learner in the middle of its life (boxed: a network or a table is large, the handle small).
#[derive(Debug, Clone)]
pub enum Agent {
    Tth(Box<QLearner<TieOrder>>),
    Windowed(Box<WindowedQ<ExplorationConfig>>),
}

impl Agent {
    /// One learning trial; returns the environment steps it took.
    pub fn trial(&mut self, env: &mut dyn Environment, trial: Trial) -> Result<usize> {
        let record = match self {
            Agent::Tth(q) => {
                q.exploration.start_trial();
                q.trial(env, trial)
            }
            Agent::Windowed(q) => q.trial(env, trial),
        };
        record.map(|r| r.step_count).map_err(|e| e.error)
    }

    /// What the learner has grown: high-level units of the TTH, entries of the table.
    pub fn units(&self) -> usize {
        match self {
            Agent::Tth(q) => q.network().high_level_units(),
            Agent::Windowed(q) => q.entries(),
        }
    }

    /// The TTH's greatest unit height (the window for the table).
    pub fn height(&self) -> usize {
        match self {
            Agent::Tth(q) => q.network().max_height(),
            Agent::Windowed(q) => q.context().size(),
        }
    }

    /// The greedy policy as it is now.
    pub fn policy(&self) -> AgentPolicy<'_> {
        match self {
            Agent::Tth(q) => AgentPolicy::Tth(TthPolicy::new(q.network())),
            Agent::Windowed(q) => AgentPolicy::Windowed(q.greedy_policy()),
        }
    }
}

/// The greedy policy of an [`Agent`].
#[derive(Debug, Clone)]
pub enum AgentPolicy<'a> {
    Tth(TthPolicy<'a>),
    Windowed(TableGreedy<'a, ExplorationConfig, Window>),
}

impl GreedyPolicy for AgentPolicy<'_> {
    fn reset(&mut self) {
        match self {
            AgentPolicy::Tth(p) => p.reset(),
            AgentPolicy::Windowed(p) => p.reset(),
        }
    }

    fn act(&mut self, observation: &[f64]) -> Result<Option<usize>> {
        match self {
            AgentPolicy::Tth(p) => p.act(observation),
            AgentPolicy::Windowed(p) => p.act(observation),
        }
    }
}
