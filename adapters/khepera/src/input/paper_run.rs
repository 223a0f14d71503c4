//! A `tth paper` phase checkpoint (`DIR/checkpoint-N-PHASE.bin`, read by `--resume`): the
//! frame and every network inside are checked by the engine as they are decoded; this checks
//! every part of the saved run against the others and against the limits, so that a file
//! with a valid checksum but inconsistent content is refused as `FILE: damaged: what is
//! inconsistent` instead of resumed: the mazes; the perception networks and their report;
//! the demonstration against the recorded events and the network's widths; the phases in
//! order, each one's network against the run's configuration and the phase before it (units
//! only grow); each phase's trial records against its limits and its network; the continual
//! learner's two memories, configuration and replays; every greedy path and every number.
//!
//! This run's unit cap is applied to the resumed run's growth, as to a new run's.

use crate::paper::PaperRun;
use tth_core::Tth;
use tth_core::input::checkpoint::{check_network, damaged};
use tth_input::{InputError, Limits};
use tth_rl::continual::KEPT_REPLAYS;
use tth_rl::phases::PhasesConfig;
use tth_rl::{ContinualLearner, Rollout, TrialLog};

/// Decodes and checks a paper checkpoint, and caps its growth at `limits`.
pub fn load(file: &str, bytes: &[u8], limits: &Limits) -> Result<PaperRun, InputError> {
    limits.check_size(file, bytes.len() as u64)?;
    let mut run = PaperRun::from_bytes(bytes).map_err(|e| InputError::file(file, e.to_string()))?;
    let check = Check { file, limits };
    check.mazes(&run)?;
    check.senses(&run)?;
    check.config(&run.run.config)?;
    check.demonstration(&run)?;
    check.phases(&run)?;
    check.ensure(run.env.max_decisions > 0 && run.env.max_steps > 0, || {
        "its trial rule has an empty decision or time budget".into()
    })?;
    let finite_trails = [&run.trails.after_imitation, &run.trails.after_bootstrap]
        .into_iter()
        .chain([&run.trails.after_adaptation, &run.trails.original_check])
        .all(|t| t.iter().all(|(x, y)| x.is_finite() && y.is_finite()));
    check.ensure(finite_trails, || {
        "a phase's trail has a non-finite point".into()
    })?;
    cap_growth(&mut run, limits).map_err(|e| damaged(file, format!("its growth: {e}")))?;
    Ok(run)
}

/// This run's unit cap on the growth still to come: the configuration's, and the
/// bootstrapped network's that adaptation starts from.
fn cap_growth(run: &mut PaperRun, limits: &Limits) -> tth_core::Result<()> {
    let config = &mut run.run.config;
    config.network.growth = limits.cap_growth(config.network.growth.clone());
    config.utilities_growth = limits.cap_growth(config.utilities_growth.clone());
    if let Some((net, _)) = &mut run.run.bootstrap {
        net.set_growth(limits.cap_growth(net.config().growth.clone()))?;
    }
    Ok(())
}

struct Check<'a> {
    file: &'a str,
    limits: &'a Limits,
}

impl Check<'_> {
    fn ensure(&self, ok: bool, what: impl FnOnce() -> String) -> Result<(), InputError> {
        if ok {
            Ok(())
        } else {
            Err(damaged(self.file, what()))
        }
    }

    fn mazes(&self, run: &PaperRun) -> Result<(), InputError> {
        for maze in [&run.maze, &run.changed] {
            tth_maze::input::parse(&maze.name, &maze.text)
                .map_err(|e| damaged(self.file, format!("its maze {e}")))?;
        }
        Ok(())
    }

    fn senses(&self, run: &PaperRun) -> Result<(), InputError> {
        let a = &run.apprenticeship;
        a.senses
            .validate()
            .map_err(|e| damaged(self.file, format!("its senses: {e}")))?;
        let r = &a.senses_report;
        let share = |v: f64| (0.0..=1.0).contains(&v);
        self.ensure(
            share(r.light_accuracy)
                && share(r.turn_recall)
                && [r.distance_mean_error_mm, r.distance_max_error_mm]
                    .iter()
                    .all(|v| v.is_finite() && *v >= 0.0),
            || "the perception report's figures are out of range".into(),
        )?;
        let (mean, max) = a.follow_error_mm;
        self.ensure(
            mean.is_finite() && max.is_finite() && 0.0 <= mean && mean <= max,
            || format!("the following error (mean {mean}, max {max} mm) is impossible"),
        )?;
        let trails = [&a.teacher_trail, &a.learner_trail];
        self.ensure(
            trails
                .iter()
                .all(|t| t.iter().all(|(x, y)| x.is_finite() && y.is_finite())),
            || "a trail behind the teacher has a non-finite point".into(),
        )?;
        // A run starts only once the learner has followed the teacher to the goal.
        self.ensure(a.reached_goal && !a.events.is_empty(), || {
            "the learner did not follow the teacher to the goal".into()
        })
    }

    /// Every setting through tth-rl's one validation of them (the one `tth paper`, plans
    /// and the Python package use).
    fn config(&self, config: &PhasesConfig) -> Result<(), InputError> {
        config
            .validate()
            .map_err(|e| damaged(self.file, format!("its configuration: {e}")))
    }

    fn demonstration(&self, run: &PaperRun) -> Result<(), InputError> {
        let phases = &run.run;
        let (inputs, outputs) = (phases.config.network.inputs, phases.config.network.outputs);
        for (t, step) in phases.demo.steps.iter().enumerate() {
            self.ensure(
                step.observation.len() == inputs && step.action < outputs,
                || {
                    format!(
                        "demonstration step {} does not fit a network of {inputs} inputs and \
                         {outputs} outputs",
                        t + 1
                    )
                },
            )?;
        }
        self.ensure(phases.demo == run.apprenticeship.demonstration(), || {
            "the demonstration is not the events the learner recorded".into()
        })
    }

    /// The phases in order, each against the configuration and the one before.
    fn phases(&self, run: &PaperRun) -> Result<(), InputError> {
        let phases = &run.run;
        self.ensure(
            (phases.bootstrap.is_none() || phases.imitation.is_some())
                && (phases.adaptation.is_none() || phases.bootstrap.is_some()),
            || "a phase is saved without the phase before it".into(),
        )?;
        let units = self.imitation_phase(run)?;
        let units = self.bootstrap_phase(run, units)?;
        self.adaptation_phase(run, units)
    }

    /// Imitation's network, report and rollout, if saved; the high-level units it left.
    fn imitation_phase(&self, run: &PaperRun) -> Result<usize, InputError> {
        let phases = &run.run;
        let config = &phases.config;
        let mut units = 0;
        if let Some((net, outcome)) = &phases.imitation {
            self.network("imitation", net, config, units)?;
            let train = &outcome.train;
            self.ensure(
                train.converged && train.high_level_units == net.high_level_units(),
                || "imitation's report does not fit its network".into(),
            )?;
            let evaluation = &train.final_evaluation.outputs;
            self.ensure(
                evaluation.len() == 1
                    && evaluation[0].len() == phases.demo.steps.len()
                    && evaluation[0]
                        .iter()
                        .all(|o| o.len() == net.outputs() && o.iter().all(|v| v.is_finite())),
                || "imitation's outputs do not fit the demonstration".into(),
            )?;
            self.rollout(
                "imitation",
                &outcome.rollout,
                net,
                config.bootstrap.q.max_steps,
            )?;
            units = net.high_level_units();
        }
        Ok(units)
    }

    /// Bootstrapping's network, trials and rollout, if saved, after imitation's `units`; the
    /// high-level units it left.
    fn bootstrap_phase(&self, run: &PaperRun, mut units: usize) -> Result<usize, InputError> {
        let phases = &run.run;
        let config = &phases.config;
        if let Some((net, outcome)) = &phases.bootstrap {
            self.network("bootstrapping", net, config, units)?;
            let boot = &config.bootstrap;
            let n = outcome.log.len();
            self.trials(
                "bootstrapping",
                &outcome.log,
                boot.max_trials,
                boot.q.max_steps,
            )?;
            self.units("bootstrapping", &outcome.log, units, net)?;
            self.ensure(
                // The phase stops after the trial its utilities converged after.
                outcome.converged_at.is_none_or(|t| t == n),
                || "bootstrapping converged at a trial that is not its last".into(),
            )?;
            self.rollout("bootstrapping", &outcome.rollout, net, boot.q.max_steps)?;
            units = net.high_level_units();
        }
        Ok(units)
    }

    /// Adaptation's learner, trials, replays and rollout, if saved, after bootstrapping's
    /// `units`.
    fn adaptation_phase(&self, run: &PaperRun, units: usize) -> Result<(), InputError> {
        let phases = &run.run;
        let config = &phases.config;
        if let Some(outcome) = &phases.adaptation {
            let learner = &outcome.learner;
            self.learner(learner, config, units)?;
            let max_steps = config.continual.q.max_steps;
            let log = &outcome.log;
            self.trials("adaptation", log, config.adaptation_max_trials, max_steps)?;
            self.units("adaptation", log, units, learner.ltm())?;
            self.ensure(
                outcome
                    .solved_at
                    .is_none_or(|t| (1..=log.len()).contains(&t) && log.trials[t - 1].solved),
                || "adaptation was solved at a trial that earned no reward".into(),
            )?;
            let replays = learner.replays();
            let solved = log.trials.iter().filter(|t| t.solved).count();
            self.ensure(
                replays.len() <= solved.min(KEPT_REPLAYS)
                    && replays.iter().all(|r| {
                        (1..=log.len()).contains(&r.trial)
                            && log.trials[r.trial - 1].solved
                            && (1..=config.continual.max_replay_sweeps).contains(&r.sweeps)
                            && r.largest_error.is_finite()
                            && r.high_level_units <= learner.ltm().high_level_units()
                    }),
                || "a replay does not fit the trials and the long-term memory".into(),
            )?;
            self.ensure(outcome.solves_earlier.len() == 1, || {
                "adaptation checked another number of earlier tasks than one".into()
            })?;
            self.rollout("adaptation", &outcome.rollout, learner.ltm(), max_steps)?;
        }
        Ok(())
    }

    /// A phase's network: within the limits, of the configured widths, with at least the
    /// units the phase started from.
    fn network(
        &self,
        phase: &str,
        net: &Tth,
        config: &PhasesConfig,
        units_before: usize,
    ) -> Result<(), InputError> {
        check_network(self.file, net, self.limits)?;
        let widths = (config.network.inputs, config.network.outputs);
        self.ensure((net.inputs(), net.outputs()) == widths, || {
            format!("{phase}'s network does not fit the run's configuration")
        })?;
        self.ensure(net.high_level_units() >= units_before, || {
            format!("{phase}'s network has fewer units than the phase started with")
        })
    }

    /// The continual learner: both memories, and its configuration the run's.
    fn learner(
        &self,
        learner: &ContinualLearner,
        config: &PhasesConfig,
        units_before: usize,
    ) -> Result<(), InputError> {
        self.network("adaptation", learner.ltm(), config, units_before)?;
        self.network("the short-term memory", learner.stm(), config, 0)?;
        self.ensure(learner.config == config.continual, || {
            "the continual learner's configuration is not the run's".into()
        })
    }

    /// Trials numbered from 1, no more than the phase runs, each within the step limit, its
    /// figures finite and its verdict its reward's.
    fn trials(
        &self,
        phase: &str,
        log: &TrialLog,
        max_trials: usize,
        max_steps: usize,
    ) -> Result<(), InputError> {
        self.ensure(!log.is_empty() && log.len() <= max_trials, || {
            format!("{phase} has {} trials, not 1 to {max_trials}", log.len())
        })?;
        for (i, t) in log.trials.iter().enumerate() {
            let ok = t.trial == i + 1
                && t.step_count <= max_steps
                && (t.steps.is_empty() || t.steps.len() == t.step_count)
                && t.reward.is_finite()
                && t.solved == (t.reward > 0.0)
                && t.largest_error.is_finite()
                && t.largest_error >= 0.0;
            self.ensure(ok, || {
                format!("{phase}'s trial record {} is inconsistent", i + 1)
            })?;
        }
        Ok(())
    }

    /// Units after every trial: from the phase's start, never fewer, ending at the network's.
    fn units(
        &self,
        phase: &str,
        log: &TrialLog,
        units_before: usize,
        net: &Tth,
    ) -> Result<(), InputError> {
        let units = log.units();
        let grows = units.windows(2).all(|w| w[0] <= w[1]);
        let ends = units.first().is_some_and(|&u| u >= units_before)
            && units.last() == Some(&net.high_level_units());
        self.ensure(grows && ends, || {
            format!("{phase}'s units after each trial do not lead to its network's")
        })
    }

    /// A greedy path of `net`: its widths and actions, within the step limit, every number
    /// finite.
    fn rollout(
        &self,
        phase: &str,
        rollout: &Rollout,
        net: &Tth,
        max_steps: usize,
    ) -> Result<(), InputError> {
        let rows_fit = rollout.rows.iter().all(|r| {
            r.input.len() == net.inputs()
                && r.outputs.len() == net.outputs()
                && r.action < net.outputs()
                && r.reward.is_finite()
                && r.input.iter().chain(&r.outputs).all(|v| v.is_finite())
        });
        self.ensure(
            rows_fit
                && rollout.rows.len() <= max_steps
                && rollout.tied_decisions <= rollout.rows.len()
                && rollout.reward.is_finite(),
            || format!("{phase}'s greedy path does not fit its network"),
        )
    }
}
