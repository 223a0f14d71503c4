//! One trial of the continual learner (the paper's steps 2 to 8): its part of the one trial
//! driver ([`crate::driver`]): which memory decides, the search's restriction of the
//! choice, STM's update after every decision, and at the first reward the success handed
//! to LTM.

use super::aside::Follow;
use super::config::{Dominance, NetworkChoice};
use super::learner::ContinualLearner;
use super::success::Success;
use crate::driver::{Steps, drive, recorded_trial};
use crate::env::{Environment, Episode, Odometry, Outcome};
use crate::error::{Result, check_utilities};
use crate::explore::{Exploration, UtilityProportional, draw_weights};
use crate::qrule::{check_fit, q_target};
use crate::record::{TrialEnd, TrialRecord};
use crate::replay::Experience;
use crate::rollout::{Rollout, greedy_rollout};
use crate::trial::{Flow, Learner, StepView, Trial, TrialError};
use rand::RngExt;
use tth_core::Tth;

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

/// The utilities of `net` for `observation`, refused if not finite.
fn utilities(net: &mut Tth, observation: &[f64], name: &'static str) -> Result<Vec<f64>> {
    let outputs = net.step(observation)?;
    check_utilities(outputs, name)?;
    Ok(outputs.to_vec())
}

impl ContinualLearner {
    /// One trial (the paper's steps 2 to 8), recording into `record`; a success is returned
    /// (its decisions and, where the task reports odometry and loops are erased, the
    /// robot's poses), to be kept once the trial's record is closed.
    pub(super) fn run(
        &mut self,
        env: &mut dyn Environment,
        trial: Trial,
        hook: &mut dyn FnMut(&StepView<'_>) -> Flow,
        record: &mut TrialRecord,
    ) -> Result<Option<Success>> {
        check_fit(&self.ltm, env)?;
        let choose = UtilityProportional {
            min_probability: self.config.min_probability,
        };
        self.ltm.reset();
        self.stm.reset();
        if let Some(search) = &mut self.search {
            search.start_from(trial.episode.start);
        }
        let mut observation = vec![0.0; self.ltm.inputs()];
        let mut next_observation = observation.clone();
        let mut steps = ContinualSteps {
            learner: self,
            choose,
            memory: Vec::new(),
            poses: Vec::new(),
            pose: None,
            ltm_out: Vec::new(),
            stm_out: Vec::new(),
            from_ltm: false,
            next: None,
            errors: Vec::new(),
            follow: None,
            rewarded: false,
        };
        drive(
            &mut steps,
            env,
            trial,
            hook,
            record,
            &mut observation,
            &mut next_observation,
        )?;
        Ok(steps.rewarded.then_some(Success {
            memory: steps.memory,
            poses: steps.poses,
        }))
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
        let mut success = None;
        let mut record = recorded_trial(trial, env, |env, record| {
            let result = self.run(env, trial, hook, record);
            record.high_level_units = self.ltm.high_level_units();
            result.map(|s| success = s)
        })?;
        // After the record is closed: cutting the success's detours runs episodes of the
        // task, and the record keeps the trial's own ending.
        if let Some(success) = success {
            if let Err(error) = self.keep_success(env, trial, success) {
                return Err(TrialError::new(error, record));
            }
            record.high_level_units = self.ltm.high_level_units();
        }
        Ok(record)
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

/// The continual learner's part of a trial: the trial so far (kept for replay if it
/// succeeds), both memories' utilities, and which of them decides.
struct ContinualSteps<'a> {
    learner: &'a mut ContinualLearner,
    choose: UtilityProportional,
    memory: Vec<Experience>,
    /// The robot's odometry at each decision, while the task reports it and loops are
    /// erased or detours cut.
    poses: Vec<Odometry>,
    /// The odometry of the decision being made, for the search (where the task reports it).
    pose: Option<Odometry>,
    ltm_out: Vec<f64>,
    stm_out: Vec<f64>,
    from_ltm: bool,
    /// LTM's and STM's utilities of the next observation (none after a terminal step).
    next: Option<(Vec<f64>, Vec<f64>)>,
    errors: Vec<f64>,
    /// A way set aside that this trial follows while the robot sees what it saw on it.
    follow: Option<Follow>,
    /// The trial earned reward (it ends there): `memory` is a success.
    rewarded: bool,
}

impl Steps for ContinualSteps<'_> {
    const ENDS_ON_REWARD: bool = true;

    fn max_steps(&self) -> usize {
        self.learner.config.q.max_steps
    }

    fn start(&mut self, observation: &[f64]) -> Result<()> {
        let l = &mut *self.learner;
        self.ltm_out = utilities(&mut l.ltm, observation, "LTM")?;
        self.stm_out = utilities(&mut l.stm, observation, "STM")?;
        self.from_ltm = l.rng.random_bool(l.config.ltm_probability);
        self.follow = l.aside.candidate(observation);
        Ok(())
    }

    fn pose(&mut self, odometry: Odometry) {
        self.pose = Some(odometry);
        if self.learner.config.erase_loops || self.learner.config.cut_detours {
            self.poses.push(odometry);
        }
    }

    fn choose(&mut self, step: usize, observation: &[f64]) -> usize {
        let l = &mut *self.learner;
        if step > 0 && l.config.choice == NetworkChoice::PerDecision {
            self.from_ltm = l.rng.random_bool(l.config.ltm_probability);
        }
        let deciding = if self.from_ltm {
            &self.ltm_out
        } else {
            &self.stm_out
        };
        if let Some(action) = self.follow.as_mut().and_then(|f| f.action(observation)) {
            if let Some(search) = &mut l.search {
                search.observe_at(observation, self.pose.take());
            }
            return action;
        }
        match &mut l.search {
            None => self.choose.choose(deciding, &mut l.rng),
            Some(search) => {
                search.observe_at(observation, self.pose.take());
                let mut weights = self.choose.probabilities(deciding);
                search.restrict(&mut weights);
                draw_weights(&weights, &mut l.rng)
            }
        }
    }

    fn utilities(&self) -> &[f64] {
        if self.from_ltm {
            &self.ltm_out
        } else {
            &self.stm_out
        }
    }

    fn error(
        &mut self,
        observation: &[f64],
        action: usize,
        outcome: Outcome,
        next: &[f64],
    ) -> Result<f64> {
        let l = &mut *self.learner;
        if let Some(search) = &mut l.search {
            search.acted(action, !outcome.ended());
        }
        self.memory.push(Experience {
            observation: observation.to_vec(),
            action,
            reward: outcome.reward,
            terminal: outcome.terminated,
        });
        self.next = if outcome.terminated {
            None
        } else {
            let n = utilities(&mut l.ltm, next, "LTM")?;
            Some((n, utilities(&mut l.stm, next, "STM")?))
        };
        let next_stm = self.next.as_ref().map(|n| n.1.as_slice());
        let target = q_target(outcome.reward, l.config.q.gamma, next_stm);
        let survived = self.next.is_some() || outcome.reward > 0.0;
        let dominate = match l.config.dominance {
            Dominance::Never => false,
            Dominance::WhenTrialGoesOn => survived,
            Dominance::Always => true,
        };
        self.errors = step_errors(&self.stm_out, action, target, dominate);
        Ok(self.errors[action])
    }

    fn learn(&mut self, _: &[f64], _: usize, _: Outcome) -> Result<()> {
        let lag = usize::from(self.next.is_some());
        self.learner.stm.learn_errors(&self.errors, lag)?;
        if let Some((_, stm)) = &mut self.next
            && crate::qlearn::refreshes(&self.learner.stm, lag)
        {
            // The next decision's STM utilities as the weights now stand, as Q-learning's.
            stm.copy_from_slice(self.learner.stm.refresh());
        }
        Ok(())
    }

    fn units(&self) -> usize {
        self.learner.ltm.high_level_units()
    }

    fn recorded(&mut self, outcome: Outcome) -> Result<()> {
        self.rewarded |= outcome.reward > 0.0;
        Ok(())
    }

    fn network(&self) -> Option<&Tth> {
        Some(&self.learner.ltm)
    }

    fn advance(&mut self) {
        if let Some((l, s)) = self.next.take() {
            self.ltm_out = l;
            self.stm_out = s;
        }
    }

    fn end(&mut self, end: TrialEnd, rewarded: bool, _last: &[f64]) {
        self.learner.search_failed(rewarded, end);
    }
}
