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
//! [`ExplorationConfig`] can be chosen instead. It stops after the first trial after which
//! the greedy path solves the task with every chosen utility within `tolerance` of its
//! Q-learning target (judged without learning, so no trial is run only to check). A trial that diverges is taken back (the
//! network as it was before it) and bootstrapping goes on at half the rate, at most
//! `rate_restarts` times, each reported. A budget run out without converging may be followed
//! by a second one with other growth statistics (`BootstrapConfig::retry_statistics`),
//! reported too.
//!
//! Three presets ([`Preset`](crate::preset::Preset), `preset.rs`): the standard one ([`PhasesConfig::standard`],
//! the default), which prints the paper's Figs. 2, 3 and 6 with its units and learns nearly
//! every solvable changed maze; the paper's own parameters ([`PhasesConfig::paper`]); and a
//! robust setting for long paths and changed mazes that grows more units
//! ([`PhasesConfig::robust`]).

use crate::continual::{ContinualConfig, ContinualLearner};
use crate::env::{Environment, Episode};
use crate::error::{Result, RlError};
use crate::explore::ExplorationConfig;
use crate::imitation::{Demonstration, ImitationAttempt, ImitationConfig, imitate_with_control};
use crate::qlearn::QLearner;
use crate::qrule::QConfig;
use crate::record::TrialLog;
use crate::replay::{ReplayConfig, StoredTrial, is_divergence};
use crate::rollout::{Rollout, greedy_rollout};
use crate::trial::{Learner, Trial};
use rand::RngExt;
use serde::{Deserialize, Serialize};
use tth_core::rng::stream;
use tth_core::{GrowthConfig, StatisticsMode, TrainReport, Tth, TthConfig};

/// Everything the three phases need.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
// A file that leaves a setting out means the paper's, as before the standard preset became
// the default ([`PhasesConfig::paper`] says why).
#[serde(default = "PhasesConfig::paper", deny_unknown_fields)]
pub struct PhasesConfig {
    /// The network before imitation (the paper's: eta 0.5, sigma 0.3, Theta 0.05).
    pub network: TthConfig,
    /// The imitation phase: its trainer, its budget and its restarts.
    pub imitation: ImitationConfig,
    /// Growth while utilities form (the paper's: the difference test, Theta 0.01).
    pub utilities_growth: GrowthConfig,
    /// Bootstrapping by Q-learning.
    pub bootstrap: BootstrapConfig,
    /// The continual learner of the adaptation phase.
    pub continual: ContinualConfig,
    /// The most trials of the adaptation phase.
    pub adaptation_max_trials: usize,
}

pub use crate::limits::{MAX_RESTARTS, MAX_TRIALS};

/// An error of part `field`: a part's own field named inside the reason.
fn invalid(field: &'static str, e: impl Into<Nested>) -> RlError {
    RlError::InvalidConfig {
        field,
        reason: e.into().0,
    }
}

/// The reason of an inner error, naming the inner field.
struct Nested(String);

impl From<String> for Nested {
    fn from(s: String) -> Self {
        Nested(s)
    }
}

impl From<RlError> for Nested {
    fn from(e: RlError) -> Self {
        Nested(match e {
            RlError::InvalidConfig { field, reason } => format!("{field}: {reason}"),
            RlError::Engine(inner) => Nested::from(inner).0,
            other => other.to_string(),
        })
    }
}

impl From<tth_core::TthError> for Nested {
    fn from(e: tth_core::TthError) -> Self {
        Nested(match e {
            tth_core::TthError::InvalidConfig { field, reason } => format!("{field}: {reason}"),
            other => other.to_string(),
        })
    }
}

impl PhasesConfig {
    /// Checks every setting of the three phases: the one validation `tth paper`, plans and
    /// the Python package share, so that a setting checked in one place is checked in all.
    /// Every float finite and in its range, every count bounded, the network's size (inputs
    /// times outputs) within [`TthConfig::MAX_WEIGHTS`]. Errors name the field as a plan
    /// writes it (`bootstrap.tolerance`, `utilities_growth`...).
    pub fn validate(&self) -> Result<()> {
        self.network.validate().map_err(|e| invalid("network", e))?;
        // The utilities grow on the same network: its growth checked as the network's.
        TthConfig {
            growth: self.utilities_growth.clone(),
            ..self.network.clone()
        }
        .validate()
        .map_err(|e| invalid("utilities_growth", e))?;
        self.imitation
            .validate()
            .map_err(|e| invalid("imitation", e))?;
        let actions = self.network.outputs;
        self.bootstrap.validate(actions)?;
        self.continual
            .validate(actions)
            .map_err(|e| invalid("continual", e))?;
        if self.adaptation_max_trials > MAX_TRIALS {
            return Err(invalid(
                "adaptation_max_trials",
                format!("must be at most {MAX_TRIALS}"),
            ));
        }
        Ok(())
    }

    /// [`PhasesConfig::validate`], and the network's widths those of the task: `inputs`
    /// observations and `outputs` actions (the paper's four sensations and four actions).
    pub fn validate_for(&self, inputs: usize, outputs: usize) -> Result<()> {
        for (what, network, task) in [
            ("inputs", self.network.inputs, inputs),
            ("outputs", self.network.outputs, outputs),
        ] {
            if network != task {
                return Err(RlError::InvalidConfig {
                    field: if what == "inputs" {
                        "network.inputs"
                    } else {
                        "network.outputs"
                    },
                    reason: format!("the network has {network} {what}, the task {task}"),
                });
            }
        }
        self.validate()
    }
}

impl BootstrapConfig {
    /// Bootstrapping's criterion on the greedy path after a trial: the task solved (no tie
    /// broken on the way, [`Rollout::solved`]) and every chosen utility within `tolerance`
    /// of its Q-learning target.
    pub fn converged(&self, path: &Rollout) -> bool {
        path.solved() && path.td_error(self.q.gamma) < self.tolerance
    }

    /// Checks bootstrapping's settings for `actions` actions.
    pub fn validate(&self, actions: usize) -> Result<()> {
        self.q.validate().map_err(|e| invalid("bootstrap.q", e))?;
        self.exploration
            .validate(actions)
            .map_err(|e| invalid("bootstrap.exploration", e))?;
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(invalid(
                "bootstrap.tolerance",
                format!("must be a positive number, got {}", self.tolerance),
            ));
        }
        if self.max_trials > MAX_TRIALS {
            return Err(invalid(
                "bootstrap.max_trials",
                format!("must be at most {MAX_TRIALS}"),
            ));
        }
        if self.rate_restarts > MAX_RESTARTS {
            return Err(invalid(
                "bootstrap.rate_restarts",
                format!("must be at most {MAX_RESTARTS}"),
            ));
        }
        self.replay
            .validate()
            .map_err(|e| invalid("bootstrap.replay", e))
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
    /// Converged: after a trial, the greedy path solves the task (no tie broken on the way)
    /// and every action it takes is within this of its Q-learning target
    /// ([`Rollout::td_error`], [`BootstrapConfig::converged`]), judged without learning.
    pub tolerance: f64,
    /// Experience replay and lesson replay after each trial (none in the paper).
    pub replay: ReplayConfig,
    /// Times a diverging trial may be taken back and bootstrapping go on at half the rate.
    pub rate_restarts: usize,
    /// The growth statistics of a second budget of trials after a first that did not
    /// converge (`None`: no second budget, the paper's). Running the budget out is the
    /// learner's own evidence that its units do not fit the utilities it must learn; with
    /// every-step statistics a conflict met once per trial is diluted by the trial's other
    /// steps until the growth test never sees it, and on-change statistics let it through,
    /// as for imitation's restarts ([`ImitationConfig::retry_statistics`]). Bootstrapping
    /// that converges in its first budget never meets them.
    pub retry_statistics: Option<StatisticsMode>,
}

impl Default for BootstrapConfig {
    /// Greedy, at most 100 trials, tolerance 0.01.
    fn default() -> Self {
        BootstrapConfig {
            q: QConfig::default(),
            exploration: ExplorationConfig::Greedy,
            max_trials: 100,
            tolerance: 0.01,
            replay: ReplayConfig::default(),
            rate_restarts: 3,
            retry_statistics: None,
        }
    }
}

/// What imitation did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImitationOutcome {
    /// The supervised trainer's report (of the last attempt).
    pub train: TrainReport,
    /// Every attempt: its learning rate, epochs and how it ended.
    pub attempts: Vec<ImitationAttempt>,
    /// The greedy path after imitation.
    pub rollout: Rollout,
}

impl ImitationOutcome {
    /// An error unless imitation converged (the next phase needs it), naming the attempts.
    pub fn require_converged(&self) -> Result<()> {
        if self.train.converged {
            return Ok(());
        }
        let rates: Vec<String> = self
            .attempts
            .iter()
            .map(|a| format!("{} ({} epochs)", a.learning_rate, a.epochs))
            .collect();
        Err(RlError::NotConverged(format!(
            "imitation did not converge in {} attempts at learning rates {}",
            self.attempts.len(),
            rates.join(", ")
        )))
    }
}

/// What bootstrapping did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BootstrapOutcome {
    /// Every trial.
    pub log: TrialLog,
    /// The trial after which the utilities had converged (the last trial run): the trials
    /// bootstrapping needed, none of them a check.
    pub converged_at: Option<usize>,
    /// Diverging trials taken back (each halved the rate).
    pub rate_restarts: usize,
    /// Second budgets run with [`BootstrapConfig::retry_statistics`] (0 or 1).
    pub statistics_retries: usize,
    /// The learning rate at the end.
    pub learning_rate: f64,
    /// The greedy path after bootstrapping.
    pub rollout: Rollout,
}

impl BootstrapOutcome {
    /// The demonstration as a success for the continual learner to keep: it ends with the
    /// reward of the last trial, if that trial solved the task.
    pub fn lesson(&self, demo: &Demonstration) -> Option<StoredTrial> {
        let last = self.log.trials.last().filter(|t| t.solved)?;
        Some(StoredTrial::from_demonstration(demo, last.reward))
    }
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
    let fresh = config.network.build()?;
    let (net, train, attempts) =
        imitate_with_control(&fresh, std::slice::from_ref(demo), &config.imitation)?;
    let Some(train) = train else {
        return Err(RlError::NotConverged(format!(
            "imitation diverged in all {} attempts (the last at learning rate {})",
            attempts.len(),
            attempts.last().map_or(0.0, |a| a.learning_rate)
        )));
    };
    let rollout = greedy_rollout(&net, env, Episode::default(), config.bootstrap.q.max_steps)?;
    Ok((
        net,
        ImitationOutcome {
            train,
            attempts,
            rollout,
        },
    ))
}

/// Phase 2: Q-learning on `net` in `env` until its utilities converge; returns the network
/// and what happened.
pub fn bootstrap_phase(
    net: Tth,
    env: &mut dyn Environment,
    demo: &Demonstration,
    config: &BootstrapConfig,
    seed: u64,
) -> Result<(Tth, BootstrapOutcome)> {
    config.exploration.validate(net.outputs())?;
    let mut learner = QLearner::new(
        net,
        config.q,
        config.exploration,
        stream(seed, streams::BOOTSTRAP),
    )?
    .with_replay(config.replay, vec![demo.clone()]);
    let mut run = BudgetRun {
        env_seeds: stream(seed, streams::BOOTSTRAP_ENV),
        log: TrialLog::default(),
        rate_restarts: 0,
    };
    let mut converged_at = run.budget(&mut learner, env, config, 1)?;
    let mut statistics_retries = 0;
    if let Some(statistics) = config.retry_statistics.filter(|_| converged_at.is_none()) {
        statistics_retries = 1;
        let growth = learner.network().config().growth.clone();
        learner.network_mut().set_growth(GrowthConfig {
            statistics,
            ..growth.clone()
        })?;
        converged_at = run.budget(&mut learner, env, config, config.max_trials + 1)?;
        // The retry's statistics end with bootstrapping: adaptation learns as configured.
        learner.network_mut().set_growth(growth)?;
    }
    let rollout = learner.greedy(env, Episode::default(), config.q.max_steps)?;
    let outcome = BootstrapOutcome {
        log: run.log,
        converged_at,
        rate_restarts: run.rate_restarts,
        statistics_retries,
        learning_rate: learner.network().config().learning_rate,
        rollout,
    };
    Ok((learner.into_network(), outcome))
}

/// What bootstrapping's budgets share: the environment seeds, the trials run and the
/// diverging trials taken back.
struct BudgetRun {
    env_seeds: tth_core::rng::Rng,
    log: TrialLog,
    rate_restarts: usize,
}

impl BudgetRun {
    /// One budget of `config.max_trials` trials numbered from `first`, until the utilities
    /// converge; returns the trial after which they did.
    fn budget(
        &mut self,
        learner: &mut QLearner,
        env: &mut dyn Environment,
        config: &BootstrapConfig,
        first: usize,
    ) -> Result<Option<usize>> {
        let mut trial = first;
        while trial < first + config.max_trials {
            let before = learner.clone();
            let seeded = Trial::new(trial).seeded(self.env_seeds.random());
            let record = match learner.trial(env, seeded) {
                Ok(record) => record,
                Err(e) if is_divergence(&e.error) && self.rate_restarts < config.rate_restarts => {
                    self.rate_restarts += 1;
                    let rate = before.network().config().learning_rate * 0.5;
                    *learner = before;
                    learner.network_mut().set_learning_rate(rate)?;
                    continue;
                }
                Err(e) => return Err(e.into()),
            };
            self.log.push(record);
            // Judged on the greedy path after the trial, without learning: running one more
            // trial to see its errors small would count a trial that only checks.
            let path = learner.greedy(env, Episode::default(), config.q.max_steps)?;
            if config.converged(&path) {
                return Ok(Some(trial));
            }
            trial += 1;
        }
        Ok(None)
    }
}

/// Phase 3: the continual learner on the changed task, then a greedy check of every earlier
/// task.
pub fn adaptation_phase(
    net: Tth,
    changed: &mut dyn Environment,
    earlier: &mut [&mut dyn Environment],
    lesson: Option<StoredTrial>,
    config: &PhasesConfig,
    seed: u64,
) -> Result<AdaptationOutcome> {
    let mut learner =
        ContinualLearner::new(net, config.continual, stream(seed, streams::ADAPTATION))?;
    if let Some(lesson) = lesson {
        learner = learner.with_lesson(lesson);
    }
    let mut env_seeds = stream(seed, streams::ADAPTATION_ENV);
    let max_steps = config.continual.q.max_steps;
    let start = Episode::default();
    let mut log = TrialLog::default();
    let mut solved_at = None;
    for trial in 1..=config.adaptation_max_trials {
        let record = learner.trial(changed, Trial::new(trial).seeded(env_seeds.random()))?;
        let solved = record.solved;
        log.push(record);
        if solved && learner.greedy(changed, start, max_steps)?.solved() {
            solved_at = Some(trial);
            break;
        }
    }
    let rollout = learner.greedy(changed, start, max_steps)?;
    let mut solves_earlier = Vec::with_capacity(earlier.len());
    for env in earlier.iter_mut() {
        solves_earlier.push(learner.greedy(&mut **env, start, max_steps)?.solved());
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
    imitation.require_converged()?;
    net.set_growth(config.utilities_growth.clone())?;
    let (net, bootstrap) = bootstrap_phase(net, original, demo, &config.bootstrap, seed)?;
    let lesson = bootstrap.lesson(demo);
    let adaptation = adaptation_phase(net, changed, &mut [original], lesson, config, seed)?;
    Ok(PhasesOutcome {
        seed,
        imitation,
        bootstrap,
        adaptation,
    })
}
