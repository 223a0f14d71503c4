//! The continual learner of the paper's Fig. 4: a long-term memory (LTM) that learns from
//! successful trials only, and a short-term memory (STM), a copy of LTM, that takes the
//! trial-and-error updates of the search. When a trial earns reward, the stored trial is
//! replayed into LTM until its outputs converge, and STM becomes a fresh copy of the new LTM.
//!
//! Details the paper leaves open, decided here (all in [`ContinualConfig`]; the medians are
//! true medians of the trials to adapt to the paper's Fig. 5 task over seeds 1-20, measured
//! with the path task by `tth sweep plans/continual_ablation.toml`):
//! - which network's utilities decide is drawn once per trial, LTM with `ltm_probability`
//!   0.5, so a trial follows one memory throughout (median 11.5). Drawing at every decision
//!   ([`NetworkChoice::PerDecision`], the literal reading of Fig. 4's loop) mixes the two
//!   memories within a trial: median 24;
//! - the choice is utility-proportional (negative utilities count as zero) with
//!   `min_probability` 0.02 for every action. The floor is the only way to try an action no
//!   memory favours, and every floor also spoils steps that are right already: 0.015-0.02
//!   gave medians 11.5-12, 0.01 gave 21.5, 0.025-0.03 gave 23.5-24.5;
//! - "the chosen action's utility must not be smaller than the others'" ([`Dominance`]): when
//!   the trial goes on after the action, every other action whose utility exceeds the chosen
//!   action's new target gets an error pulling it down to that target. After a failure it is
//!   not applied by default: it would push the right action down with the wrong one
//!   ([`Dominance::Always`] gave 21.5, and one seed in 20 did not adapt within 500 trials;
//!   [`Dominance::Never`] gave 11.5 as the default). On the path task only right actions
//!   survive and their targets are mostly the largest utilities already, so the rule rarely fires there; it
//!   matters where wrong actions do not end the trial;
//! - STM learns at LTM's rate (`stm_learning_rate` None); a faster STM (1.0) forgot the old
//!   path within a few failures: median 29.5;
//! - the trial ends at the first reward (the paper's "suspend learning process");
//! - replay is online Q-learning over the stored trial, sweep after sweep, until the largest
//!   error of a sweep is below `replay_tolerance` (at most `max_replay_sweeps` sweeps; not
//!   converging is reported in the [`ReplayReport`]).

use crate::env::{Environment, Episode};
use crate::error::{Result, RlError, check_utilities};
use crate::explore::{Exploration, UtilityProportional};
use crate::qlearn::{QConfig, check_fit, q_target};
use crate::record::{StepRecord, TrialEnd, TrialRecord};
use crate::rollout::{Rollout, greedy_rollout};
use crate::trial::{Flow, Learner, StepView, Trial, TrialError};
use rand::RngExt;
use serde::{Deserialize, Serialize};
use tth_core::{Rng, Tth};

/// The parameters of the continual learner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContinualConfig {
    /// The discount and the step limit of a trial.
    pub q: QConfig,
    /// The probability that a decision uses LTM's utilities rather than STM's.
    pub ltm_probability: f64,
    /// Whether that draw is made at every decision or once per trial.
    pub choice: NetworkChoice,
    /// The least probability of every action.
    pub min_probability: f64,
    /// When the chosen action's utility is kept at least the others' (the paper's exception).
    pub dominance: Dominance,
    /// STM's learning rate during the search (`None`: LTM's). A short-term memory may learn
    /// faster than the long-term one: one failure then takes the failed action's utility to
    /// about zero, and the proportional choice spreads over the other actions.
    pub stm_learning_rate: Option<f64>,
    /// Replay stops when a sweep's largest error is below this.
    pub replay_tolerance: f64,
    /// The most sweeps of one replay.
    pub max_replay_sweeps: usize,
}

impl Default for ContinualConfig {
    /// The choices the module documentation gives, with their measured medians.
    fn default() -> Self {
        ContinualConfig {
            q: QConfig::default(),
            ltm_probability: 0.5,
            choice: NetworkChoice::PerTrial,
            min_probability: 0.02,
            dominance: Dominance::WhenTrialGoesOn,
            stm_learning_rate: None,
            replay_tolerance: 1e-3,
            max_replay_sweeps: 1000,
        }
    }
}

impl ContinualConfig {
    /// Checks the parameters' ranges for a network with `actions` outputs.
    pub fn validate(&self, actions: usize) -> Result<()> {
        self.q.validate()?;
        let bad = |field, reason: String| Err(RlError::InvalidConfig { field, reason });
        if !(0.0..=1.0).contains(&self.ltm_probability) {
            return bad(
                "ltm_probability",
                format!("{} not in [0, 1]", self.ltm_probability),
            );
        }
        if !(self.min_probability >= 0.0 && self.min_probability * actions as f64 <= 1.0) {
            return bad(
                "min_probability",
                format!("{} not in [0, 1/{actions}]", self.min_probability),
            );
        }
        if !(self.replay_tolerance.is_finite() && self.replay_tolerance > 0.0) {
            return bad("replay_tolerance", "must be positive".into());
        }
        Ok(())
    }
}

/// How often the network whose utilities decide is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NetworkChoice {
    /// At every decision (the paper's Fig. 4 draws inside the decision loop).
    PerDecision,
    /// Once per trial: a trial follows one memory throughout.
    PerTrial,
}

/// When STM applies the paper's rule "the utility of the selected action must not be smaller
/// than the utilities of the other actions" (replay into LTM always applies it: every step of
/// a successful trial went on).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dominance {
    /// Never: plain Q-learning in STM.
    Never,
    /// Only on steps after which the trial went on (or earned reward).
    WhenTrialGoesOn,
    /// On every step, failures included: after a failed action every other action is pulled
    /// down to its target too, so STM forgets the context's preference and explores it evenly.
    Always,
}

/// One replay of a successful trial into LTM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReplayReport {
    /// The trial replayed.
    pub trial: usize,
    /// Sweeps over the stored trial.
    pub sweeps: usize,
    /// The last sweep's largest error was below the tolerance.
    pub converged: bool,
    /// The largest error of the last sweep.
    pub largest_error: f64,
    /// LTM's high-level units after the replay.
    pub high_level_units: usize,
}

/// A stored experience `(s, a, r)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Experience {
    observation: Vec<f64>,
    action: usize,
    reward: f64,
    terminal: bool,
}

/// The Fig. 4 learner: its two networks, its random stream and its replays so far. Driven
/// one trial at a time through [`Learner`]; a greedy evaluation uses LTM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContinualLearner {
    /// The learner's parameters.
    pub config: ContinualConfig,
    ltm: Tth,
    stm: Tth,
    rng: Rng,
    replays: Vec<ReplayReport>,
}

/// The errors of one step: the Q error of the chosen action and, if asked, errors pulling the
/// others down to its target.
fn step_errors(outputs: &[f64], action: usize, target: f64, dominate: bool) -> Vec<f64> {
    let mut errors = vec![0.0; outputs.len()];
    errors[action] = target - outputs[action];
    if dominate {
        for (b, (&o, e)) in outputs.iter().zip(errors.iter_mut()).enumerate() {
            if b != action && o > target {
                *e = target - o;
            }
        }
    }
    errors
}

fn largest(errors: &[f64]) -> f64 {
    errors.iter().fold(0.0, |m, e| m.max(e.abs()))
}

/// The utilities of `net` for `observation`, refused if not finite.
fn utilities(net: &mut Tth, observation: &[f64], name: &'static str) -> Result<Vec<f64>> {
    let outputs = net.step(observation)?;
    check_utilities(outputs, name)?;
    Ok(outputs.to_vec())
}

impl ContinualLearner {
    /// Starts from a trained network: LTM is it, STM a copy (the paper's step 1); every
    /// random choice comes from `rng`.
    pub fn new(ltm: Tth, config: ContinualConfig, rng: Rng) -> Result<Self> {
        config.validate(ltm.outputs())?;
        let mut learner = ContinualLearner {
            config,
            stm: ltm.clone(),
            ltm,
            rng,
            replays: Vec::new(),
        };
        learner.copy_ltm_to_stm()?;
        Ok(learner)
    }

    /// STM = a fresh copy of LTM, with STM's learning rate.
    fn copy_ltm_to_stm(&mut self) -> Result<()> {
        self.stm = self.ltm.clone();
        if let Some(eta) = self.config.stm_learning_rate {
            self.stm.set_learning_rate(eta)?;
        }
        Ok(())
    }

    /// The long-term memory: the network that has learned from successes only.
    pub fn ltm(&self) -> &Tth {
        &self.ltm
    }

    /// The short-term memory: the copy of LTM that takes the search's updates.
    pub fn stm(&self) -> &Tth {
        &self.stm
    }

    /// LTM, giving up the learner.
    pub fn into_ltm(self) -> Tth {
        self.ltm
    }

    /// Every replay so far.
    pub fn replays(&self) -> &[ReplayReport] {
        &self.replays
    }

    /// The random stream, at its current position.
    pub fn rng(&self) -> &Rng {
        &self.rng
    }

    /// One trial (the paper's steps 2 to 8), recording into `record`.
    fn run(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
        record: &mut TrialRecord,
    ) -> Result<()> {
        check_fit(&self.ltm, env)?;
        let cfg = self.config;
        let choose = UtilityProportional {
            min_probability: cfg.min_probability,
        };
        self.ltm.reset();
        self.stm.reset();
        let mut memory: Vec<Experience> = Vec::new();
        let mut observation = vec![0.0; self.ltm.inputs()];
        let mut next_observation = observation.clone();
        env.reset(trial.episode, &mut observation)?;
        let mut ltm_out = utilities(&mut self.ltm, &observation, "LTM")?;
        let mut stm_out = utilities(&mut self.stm, &observation, "STM")?;
        let mut from_ltm = self.rng.random_bool(cfg.ltm_probability);
        for step in 0..cfg.q.max_steps {
            if step > 0 && cfg.choice == NetworkChoice::PerDecision {
                from_ltm = self.rng.random_bool(cfg.ltm_probability);
            }
            let deciding = if from_ltm { &ltm_out } else { &stm_out };
            let action = choose.choose(deciding, &mut self.rng);
            let outcome = env.step(action, &mut next_observation)?;
            record.reward += outcome.reward;
            memory.push(Experience {
                observation: observation.clone(),
                action,
                reward: outcome.reward,
                terminal: outcome.terminated,
            });
            let next = if outcome.terminated {
                None
            } else {
                let l = utilities(&mut self.ltm, &next_observation, "LTM")?;
                let s = utilities(&mut self.stm, &next_observation, "STM")?;
                Some((l, s))
            };
            let target = q_target(
                outcome.reward,
                cfg.q.gamma,
                next.as_ref().map(|n| n.1.as_slice()),
            );
            let survived = next.is_some() || outcome.reward > 0.0;
            let dominate = match cfg.dominance {
                Dominance::Never => false,
                Dominance::WhenTrialGoesOn => survived,
                Dominance::Always => true,
            };
            let errors = step_errors(&stm_out, action, target, dominate);
            record.largest_error = record.largest_error.max(errors[action].abs());
            self.stm
                .learn_errors(&errors, usize::from(next.is_some()))?;
            record.step_count += 1;
            if trial.keep_steps {
                record.steps.push(StepRecord {
                    observation: observation.clone(),
                    outputs: deciding.clone(),
                    action,
                    reward: outcome.reward,
                });
            }
            let rewarded = outcome.reward > 0.0;
            if rewarded {
                self.replay(&memory, trial.number)?;
                self.copy_ltm_to_stm()?;
            }
            let flow = hook(&StepView {
                trial: trial.number,
                step: record.step_count,
                observation: &observation,
                utilities: deciding,
                action,
                outcome,
                error: errors[action],
                network: Some(&self.ltm),
            });
            let end = if outcome.terminated {
                Some(TrialEnd::Terminated)
            } else if outcome.truncated {
                Some(TrialEnd::Truncated)
            } else if rewarded {
                Some(TrialEnd::Rewarded)
            } else if flow == Flow::Stop {
                Some(TrialEnd::Stopped)
            } else {
                None
            };
            match (end, next) {
                (None, Some((l, s))) => {
                    std::mem::swap(&mut observation, &mut next_observation);
                    ltm_out = l;
                    stm_out = s;
                }
                (end, _) => {
                    record.end = end.unwrap_or(TrialEnd::Terminated);
                    return Ok(());
                }
            }
        }
        record.end = TrialEnd::StepLimit;
        Ok(())
    }

    /// Replays a successful trial into LTM until its outputs converge (the paper's step 6).
    fn replay(&mut self, memory: &[Experience], trial: usize) -> Result<()> {
        let cfg = self.config;
        let mut report = ReplayReport {
            trial,
            sweeps: 0,
            converged: false,
            largest_error: f64::INFINITY,
            high_level_units: 0,
        };
        while report.sweeps < cfg.max_replay_sweeps && !report.converged {
            self.ltm.reset();
            let mut sweep_error: f64 = 0.0;
            let mut outputs = utilities(&mut self.ltm, &memory[0].observation, "LTM")?;
            for (i, exp) in memory.iter().enumerate() {
                let next = match memory.get(i + 1) {
                    Some(n) if !exp.terminal => {
                        Some(utilities(&mut self.ltm, &n.observation, "LTM")?)
                    }
                    _ => None,
                };
                let target = q_target(exp.reward, cfg.q.gamma, next.as_deref());
                let errors = step_errors(&outputs, exp.action, target, true);
                sweep_error = sweep_error.max(largest(&errors));
                self.ltm
                    .learn_errors(&errors, usize::from(next.is_some()))?;
                match next {
                    Some(n) => outputs = n,
                    None => break,
                }
            }
            report.sweeps += 1;
            report.largest_error = sweep_error;
            report.converged = sweep_error < cfg.replay_tolerance;
        }
        report.high_level_units = self.ltm.high_level_units();
        self.replays.push(report);
        Ok(())
    }
}

impl Learner for ContinualLearner {
    /// One trial; the record's units are LTM's.
    fn trial_with(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
    ) -> Result<TrialRecord, TrialError> {
        let mut record = TrialRecord::new(trial.number, trial.episode);
        let result = self.run(env, trial, hook, &mut record);
        record.solved = record.reward > 0.0;
        record.high_level_units = self.ltm.high_level_units();
        match result {
            Ok(()) => Ok(record),
            Err(error) => Err(TrialError::new(error, record)),
        }
    }

    /// LTM's greedy path.
    fn greedy(
        &self,
        env: &mut dyn Environment,
        episode: Episode,
        max_steps: usize,
    ) -> Result<Rollout> {
        greedy_rollout(&self.ltm, env, episode, max_steps)
    }
}
