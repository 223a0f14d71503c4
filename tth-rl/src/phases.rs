//! The paper's three phases as a runner over any [`Environment`] and any demonstration:
//! imitation (Fig. 2), bootstrapping Q-learning (Fig. 3), then continual adaptation to a changed
//! task (Fig. 6) with a check that every earlier task is still solved (backward transfer).
//!
//! Greedy paths (the tables, "solved" checks) reset the environment to the default episode
//! (seed 0, the first start state); trials draw their environment seeds from their own streams
//! and keep summaries only.
//!
//! Bootstrapping explores greedily by default: after imitation the net already follows the
//! teacher's path, and the paper's Fig. 3 shows the utilities of that path only; any
//! [`ExplorationConfig`] can be chosen instead. It stops at the first solved trial whose
//! largest chosen-action error is below `tolerance`.

use crate::continual::{ContinualConfig, ContinualLearner};
use crate::env::{Environment, Episode};
use crate::error::{Result, RlError};
use crate::explore::ExplorationConfig;
use crate::imitation::{Demonstration, imitate};
use crate::qlearn::{QConfig, QLearner};
use crate::record::TrialLog;
use crate::rollout::{Rollout, greedy_rollout};
use crate::trial::{Learner, Trial};
use rand::RngExt;
use serde::{Deserialize, Serialize};
use tth_core::rng::stream;
use tth_core::{GrowthConfig, Preset, TrainReport, TrainerConfig, Tth, TthConfig};

/// Everything the three phases need.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PhasesConfig {
    /// The network before imitation (the paper's: eta 0.5, sigma 0.3, Theta 0.05).
    pub network: TthConfig,
    /// The supervised trainer of the imitation phase.
    pub imitation: TrainerConfig,
    /// Growth while utilities form (the paper's: the difference test, Theta 0.01).
    pub utilities_growth: GrowthConfig,
    /// Bootstrapping by Q-learning.
    pub bootstrap: BootstrapConfig,
    /// The continual learner of the adaptation phase.
    pub continual: ContinualConfig,
    /// The most trials of the adaptation phase.
    pub adaptation_max_trials: usize,
}

impl Default for PhasesConfig {
    /// The paper's parameters.
    fn default() -> Self {
        PhasesConfig {
            network: TthConfig::default(),
            imitation: TrainerConfig {
                max_epochs: 30,
                ..TrainerConfig::default()
            },
            utilities_growth: Preset::PaperUtilities.config(4, 4).growth,
            bootstrap: BootstrapConfig::default(),
            continual: ContinualConfig::default(),
            adaptation_max_trials: 500,
        }
    }
}

/// Bootstrapping by Q-learning.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BootstrapConfig {
    /// The discount and the step limit.
    pub q: QConfig,
    /// How actions are chosen (greedy by default: imitation has found the path already).
    pub exploration: ExplorationConfig,
    /// The most trials.
    pub max_trials: usize,
    /// Converged: a solved trial whose chosen actions' errors are all below this.
    pub tolerance: f64,
}

impl Default for BootstrapConfig {
    /// Greedy, at most 100 trials, tolerance 0.01.
    fn default() -> Self {
        BootstrapConfig {
            q: QConfig::default(),
            exploration: ExplorationConfig::Greedy,
            max_trials: 100,
            tolerance: 0.01,
        }
    }
}

/// What imitation did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImitationOutcome {
    /// The supervised trainer's report.
    pub train: TrainReport,
    /// The greedy path after imitation.
    pub rollout: Rollout,
}

/// What bootstrapping did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BootstrapOutcome {
    /// Every trial.
    pub log: TrialLog,
    /// The trial after which the utilities had converged.
    pub converged_at: Option<usize>,
    /// The greedy path after bootstrapping.
    pub rollout: Rollout,
}

/// What adaptation did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdaptationOutcome {
    /// Every trial.
    pub log: TrialLog,
    /// The first trial after which LTM's greedy path solves the changed task.
    pub solved_at: Option<usize>,
    /// LTM's greedy path on the changed task.
    pub rollout: Rollout,
    /// Whether LTM still solves each earlier task, in the order given.
    pub solves_earlier: Vec<bool>,
    /// The learner as the phase left it.
    pub learner: ContinualLearner,
}

/// All three phases.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhasesOutcome {
    /// The run's seed.
    pub seed: u64,
    /// Phase 1.
    pub imitation: ImitationOutcome,
    /// Phase 2.
    pub bootstrap: BootstrapOutcome,
    /// Phase 3.
    pub adaptation: AdaptationOutcome,
}

/// Random streams: one per component, all from the run's seed.
pub mod streams {
    /// Exploration while bootstrapping.
    pub const BOOTSTRAP: u64 = 1;
    /// The continual learner's draws.
    pub const ADAPTATION: u64 = 2;
    /// The environment seeds of the bootstrapping trials.
    pub const BOOTSTRAP_ENV: u64 = 3;
    /// The environment seeds of the adaptation trials.
    pub const ADAPTATION_ENV: u64 = 4;
}

/// Phase 1: a fresh network imitates the demonstration.
pub fn imitation_phase(
    env: &mut dyn Environment,
    demo: &Demonstration,
    config: &PhasesConfig,
) -> Result<(Tth, ImitationOutcome)> {
    let mut net = config.network.build()?;
    let train = imitate(&mut net, std::slice::from_ref(demo), &config.imitation)?;
    let rollout = greedy_rollout(&net, env, Episode::default(), config.bootstrap.q.max_steps)?;
    Ok((net, ImitationOutcome { train, rollout }))
}

/// Phase 2: Q-learning on `net` in `env` until its utilities converge; returns the network
/// and what happened.
pub fn bootstrap_phase(
    net: Tth,
    env: &mut dyn Environment,
    config: &BootstrapConfig,
    seed: u64,
) -> Result<(Tth, BootstrapOutcome)> {
    config.exploration.validate(net.outputs())?;
    let mut learner = QLearner::new(
        net,
        config.q,
        config.exploration,
        stream(seed, streams::BOOTSTRAP),
    )?;
    let mut env_seeds = stream(seed, streams::BOOTSTRAP_ENV);
    let mut log = TrialLog::default();
    let mut converged_at = None;
    for trial in 1..=config.max_trials {
        let record = learner.trial(env, Trial::new(trial).seeded(env_seeds.random()))?;
        let done = record.solved && record.largest_error < config.tolerance;
        log.push(record);
        if done {
            converged_at = Some(trial);
            break;
        }
    }
    let rollout = learner.greedy(env, Episode::default(), config.q.max_steps)?;
    let outcome = BootstrapOutcome {
        log,
        converged_at,
        rollout,
    };
    Ok((learner.into_network(), outcome))
}

/// Phase 3: the continual learner on the changed task, then a greedy check of every earlier
/// task.
pub fn adaptation_phase(
    net: Tth,
    changed: &mut dyn Environment,
    earlier: &mut [&mut dyn Environment],
    config: &PhasesConfig,
    seed: u64,
) -> Result<AdaptationOutcome> {
    let mut learner =
        ContinualLearner::new(net, config.continual, stream(seed, streams::ADAPTATION))?;
    let mut env_seeds = stream(seed, streams::ADAPTATION_ENV);
    let max_steps = config.continual.q.max_steps;
    let start = Episode::default();
    let mut log = TrialLog::default();
    let mut solved_at = None;
    for trial in 1..=config.adaptation_max_trials {
        let record = learner.trial(changed, Trial::new(trial).seeded(env_seeds.random()))?;
        let solved = record.solved;
        log.push(record);
        if solved && learner.greedy(changed, start, max_steps)?.solved {
            solved_at = Some(trial);
            break;
        }
    }
    let rollout = learner.greedy(changed, start, max_steps)?;
    let mut solves_earlier = Vec::with_capacity(earlier.len());
    for env in earlier.iter_mut() {
        solves_earlier.push(learner.greedy(&mut **env, start, max_steps)?.solved);
    }
    Ok(AdaptationOutcome {
        log,
        solved_at,
        rollout,
        solves_earlier,
        learner,
    })
}

/// The whole paper: imitate `demo` in `original`, bootstrap there, adapt to `changed`, and
/// check that `original` is still solved.
pub fn run_phases(
    original: &mut dyn Environment,
    demo: &Demonstration,
    changed: &mut dyn Environment,
    config: &PhasesConfig,
    seed: u64,
) -> Result<PhasesOutcome> {
    let (mut net, imitation) = imitation_phase(original, demo, config)?;
    if !imitation.train.converged {
        return Err(RlError::NotConverged(format!(
            "imitation did not converge in {} epochs",
            imitation.train.epochs
        )));
    }
    net.set_growth(config.utilities_growth.clone())?;
    let (net, bootstrap) = bootstrap_phase(net, original, &config.bootstrap, seed)?;
    let adaptation = adaptation_phase(net, changed, &mut [original], config, seed)?;
    Ok(PhasesOutcome {
        seed,
        imitation,
        bootstrap,
        adaptation,
    })
}
