//! The `tth paper --json` report (docs/reference/reports.md) and the text the command prints: the three
//! tables in the paper's layout and a summary of trials and units. Names of sensations and
//! actions come from the caller, so any environment's vocabulary fits.

use crate::continual::ReplayReport;
use crate::fewest::{FewestConfig, FewestUnits, fewest_units};
use crate::imitation::{Demonstration, ImitationAttempt};
use crate::phases::PhasesOutcome;
use crate::record::{TrialLog, TrialRecord};
use crate::rollout::Rollout;
use serde::{Deserialize, Serialize};

/// A significant event by name.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct NamedEvent {
    /// The observation's name.
    pub sensation: String,
    /// The action's name.
    pub action: String,
}

/// One trial in the report: its decisions, its reward and how it ended (the environment's
/// word, [`TrialRecord::ending`]; else how the learner's loop ended it, as
/// [`TrialEnd`](crate::TrialEnd) names it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialSummary {
    /// Decisions taken.
    pub decisions: usize,
    /// The trial's reward.
    pub reward: f64,
    /// How it ended.
    pub end: String,
}

impl TrialSummary {
    /// The summary of `record`.
    pub fn of(record: &TrialRecord) -> Self {
        let end = match &record.ending {
            Some(e) => e.to_string(),
            None => record.end.name().to_string(),
        };
        TrialSummary {
            decisions: record.step_count,
            reward: record.reward,
            end,
        }
    }

    /// Every trial of `log`.
    pub fn list(log: &TrialLog) -> Vec<TrialSummary> {
        log.trials.iter().map(TrialSummary::of).collect()
    }
}

/// Phase 1 in the report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImitationReport {
    /// Epochs trained.
    pub epochs: u64,
    /// The demonstration was learned.
    pub converged: bool,
    /// High-level units after imitation.
    pub high_level_units: usize,
    /// The demonstration trained on.
    pub events: Vec<NamedEvent>,
    /// Outputs at each decision of the greedy path after imitation.
    pub outputs: Vec<Vec<f64>>,
    /// Every attempt (more than one when training diverged or ran out of budget and started
    /// again at a smaller rate).
    pub attempts: Vec<ImitationAttempt>,
}

/// Phase 2 in the report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BootstrapReport {
    /// Trials until the utilities converged (all trials run if they did not).
    pub trials: usize,
    /// The utilities converged.
    pub converged: bool,
    /// High-level units after bootstrapping.
    pub high_level_units: usize,
    /// Outputs at each decision of the greedy path.
    pub outputs: Vec<Vec<f64>>,
    /// The utility of the action taken at each decision of the greedy path.
    pub chosen_utilities: Vec<f64>,
    /// The greedy path solves the task: earns the reward with no tie for the best utility
    /// broken on the way ([`Rollout::solved`](crate::Rollout::solved)).
    pub solved: bool,
    /// Reward after every trial.
    pub rewards: Vec<f64>,
    /// High-level units after every trial.
    pub units: Vec<usize>,
    /// Diverging trials taken back, each halving the learning rate.
    pub rate_restarts: usize,
    /// Second budgets of trials run with on-change growth statistics after a first that did
    /// not converge (0 or 1).
    #[serde(default)]
    pub statistics_retries: usize,
    /// Every trial: decisions, reward, how it ended.
    #[serde(default)]
    pub trial_list: Vec<TrialSummary>,
}

/// Phase 3 in the report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdaptationReport {
    /// Trials until LTM's greedy path solved the changed task (all trials run if it did not).
    pub trials: usize,
    /// LTM's greedy path solved the changed task (after a rewarded trial, with no tie broken
    /// on the way: [`Rollout::solved`](crate::Rollout::solved)).
    pub solved: bool,
    /// The first trial that earned reward.
    pub first_success: Option<usize>,
    /// LTM's high-level units after adaptation.
    pub high_level_units: usize,
    /// LTM's greedy path on the changed task.
    pub events: Vec<NamedEvent>,
    /// Outputs at each decision of that path.
    pub outputs: Vec<Vec<f64>>,
    /// The utility of the action taken at each decision of that path.
    pub chosen_utilities: Vec<f64>,
    /// LTM's greedy path still solves the original task (no tie broken on the way).
    pub solves_original: bool,
    /// Every replay into LTM (the latest [`KEPT_REPLAYS`](crate::continual::KEPT_REPLAYS)
    /// of a longer life).
    pub replays: Vec<ReplayReport>,
    /// Unit creations LTM's caps refused (none without caps).
    pub refused_growth: u64,
    /// Reward after every trial.
    pub rewards: Vec<f64>,
    /// LTM's high-level units after every trial.
    pub units: Vec<usize>,
    /// Every trial: decisions, reward, how it ended.
    #[serde(default)]
    pub trial_list: Vec<TrialSummary>,
}

/// The whole report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperReport {
    /// The run's seed.
    pub seed: u64,
    /// The named parameter set, if the run used one (`paper`, `robust`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// The environment (`khepera` or `abstract`).
    pub env: String,
    /// How the environment ended trials (`paper`, `no-progress`), if the caller says.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial_rule: Option<String>,
    /// Phase 1.
    pub imitation: ImitationReport,
    /// Phase 2.
    pub bootstrap: BootstrapReport,
    /// Phase 3.
    pub adaptation: AdaptationReport,
    /// The fewest units a network needs for the tasks (absent where the caller did not
    /// search, and in reports written before it was added).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fewest: Option<PaperFewest>,
}

/// The fewest units found ([`crate::fewest`]) for the run's tasks: the original alone (what
/// Figs. 2 and 3 are on), and the original then the changed task (what Fig. 6's network
/// holds).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PaperFewest {
    /// The original task alone.
    pub original: FewestUnits,
    /// The original, then the changed task, in one network.
    pub both: FewestUnits,
}

impl PaperFewest {
    /// The search's defaults ([`FewestConfig::default`]) on the two tasks' taught paths.
    pub fn of(original: &Demonstration, changed: &Demonstration) -> PaperFewest {
        let config = FewestConfig::default();
        PaperFewest {
            original: fewest_units(std::slice::from_ref(original), &config),
            both: fewest_units(&[original.clone(), changed.clone()], &config),
        }
    }

    /// The text's lines: each figure's units beside the fewest for its tasks.
    fn text(&self, report: &PaperReport) -> String {
        let fewest = |f: &FewestUnits| f.units.map_or("none fitted".into(), |u| u.to_string());
        let excess = |units: usize, f: &FewestUnits| {
            f.units.map_or(String::new(), |u| {
                format!(" ({:+})", units as i64 - u as i64)
            })
        };
        let (imit, boot) = (
            report.imitation.high_level_units,
            report.bootstrap.high_level_units,
        );
        let adapt = report.adaptation.high_level_units;
        format!(
            "\nUnits against the fewest found (exact utilities fitted by supervised training \
             with growth; an upper bound on the true minimum)\n\
             original task alone: fewest {}; imitation (Fig. 2) {imit}{}, bootstrapping \
             (Fig. 3) {boot}{}\noriginal and changed task together: fewest {}; adaptation \
             (Fig. 6) {adapt}{}\n",
            fewest(&self.original),
            excess(imit, &self.original),
            excess(boot, &self.original),
            fewest(&self.both),
            excess(adapt, &self.both),
        )
    }
}

/// How to name observations and actions.
pub struct Vocabulary<'a> {
    /// The name of an observation.
    pub observation: &'a dyn Fn(&[f64]) -> String,
    /// The name of an action.
    pub action: &'a dyn Fn(usize) -> String,
}

impl std::fmt::Debug for Vocabulary<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Vocabulary")
    }
}

fn rollout_events(rollout: &Rollout, names: &Vocabulary) -> Vec<NamedEvent> {
    rollout
        .rows
        .iter()
        .map(|r| NamedEvent {
            sensation: (names.observation)(&r.input),
            action: (names.action)(r.action),
        })
        .collect()
}

impl PaperReport {
    /// The report of `outcome`, trained on `demo` in `env`, named with `names`.
    pub fn new(
        outcome: &PhasesOutcome,
        demo: &Demonstration,
        env: &str,
        names: &Vocabulary,
    ) -> Self {
        let (imit, boot, adapt) = (&outcome.imitation, &outcome.bootstrap, &outcome.adaptation);
        PaperReport {
            seed: outcome.seed,
            preset: None,
            env: env.to_string(),
            trial_rule: None,
            imitation: ImitationReport {
                epochs: imit.train.epochs,
                converged: imit.train.converged,
                high_level_units: imit.train.high_level_units,
                events: demo
                    .steps
                    .iter()
                    .map(|s| NamedEvent {
                        sensation: (names.observation)(&s.observation),
                        action: (names.action)(s.action),
                    })
                    .collect(),
                outputs: imit.rollout.outputs(),
                attempts: imit.attempts.clone(),
            },
            bootstrap: BootstrapReport {
                trials: boot.converged_at.unwrap_or(boot.log.len()),
                converged: boot.converged_at.is_some(),
                high_level_units: boot.log.units().last().copied().unwrap_or(0),
                outputs: boot.rollout.outputs(),
                chosen_utilities: boot.rollout.chosen_utilities(),
                solved: boot.rollout.solved(),
                rewards: boot.log.rewards(),
                units: boot.log.units(),
                rate_restarts: boot.rate_restarts,
                statistics_retries: boot.statistics_retries,
                trial_list: TrialSummary::list(&boot.log),
            },
            adaptation: AdaptationReport {
                trials: adapt.solved_at.unwrap_or(adapt.log.len()),
                solved: adapt.solved_at.is_some(),
                first_success: adapt.log.first_solution(),
                high_level_units: adapt.learner.ltm().high_level_units(),
                events: rollout_events(&adapt.rollout, names),
                outputs: adapt.rollout.outputs(),
                chosen_utilities: adapt.rollout.chosen_utilities(),
                solves_original: adapt.solves_earlier.iter().all(|&s| s),
                replays: adapt.learner.replays().iter().cloned().collect(),
                refused_growth: adapt.learner.ltm().refused_growth(),
                rewards: adapt.log.rewards(),
                units: adapt.log.units(),
                trial_list: TrialSummary::list(&adapt.log),
            },
            fewest: None,
        }
    }

    /// The tables and summary `tth paper` prints.
    pub fn text(outcome: &PhasesOutcome, report: &PaperReport) -> String {
        let (imit, boot, adapt) = (&report.imitation, &report.bootstrap, &report.adaptation);
        let mut s = String::new();
        s.push_str(&format!(
            "Imitation (Fig. 2): {} epochs, converged {}, {} high-level units\n",
            imit.epochs, imit.converged, imit.high_level_units
        ));
        s.push_str(&outcome.imitation.rollout.paper_table());
        s.push_str(&format!(
            "\nBootstrapping by Q-learning (Fig. 3): {} trials, converged {}, {} high-level units\n",
            boot.trials, boot.converged, boot.high_level_units
        ));
        if boot.statistics_retries > 0 {
            s.push_str(
                "(the first budget of trials did not converge: a second one ran with the \
                 retry's growth statistics)\n",
            );
        }
        s.push_str(&outcome.bootstrap.rollout.paper_table());
        s.push_str(&format!(
            "\nAdaptation, continual learner (Fig. 6): {} trials, solved {}, {} high-level units, \
             original task still solved: {}\n",
            adapt.trials, adapt.solved, adapt.high_level_units, adapt.solves_original
        ));
        s.push_str(&outcome.adaptation.rollout.paper_table());
        let fmt = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x:.2}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        s.push_str(&format!(
            "\nSummary (imitation counts epochs, the others trials)\nphase       trials  units  chosen utilities\n\
             imitation   {:>6}  {:>5}  -\nbootstrap   {:>6}  {:>5}  {}\nadaptation  {:>6}  {:>5}  {}\n",
            imit.epochs,
            imit.high_level_units,
            boot.trials,
            boot.high_level_units,
            fmt(&boot.chosen_utilities),
            adapt.trials,
            adapt.high_level_units,
            fmt(&adapt.chosen_utilities),
        ));
        if let Some(fewest) = &report.fewest {
            s.push_str(&fewest.text(report));
        }
        s
    }
}
