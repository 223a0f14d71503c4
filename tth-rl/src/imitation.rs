//! Imitation (the paper's section 4): the teacher's demonstrations, sequences of
//! (sensation, action) events in temporal order, become supervised sequences (target 1 for the
//! teacher's action, 0 for the others) and train the network with Ring's supervised rule.
//!
//! Longer demonstrations need more epochs, and a learning rate that suits seven events can
//! overshoot on sixteen (a deep chain of units moves its output by `eta` times the chain's
//! length). So [`imitate_with_control`] trains within a budget that grows with the events
//! ([`ImitationConfig::budget`]) and, when training diverges or the budget passes without
//! convergence, starts again from the untrained network with a smaller learning rate; every
//! attempt is reported.

use crate::error::{Result, RlError};
use serde::{Deserialize, Serialize};
use tth_core::{
    Dataset, GrowthConfig, StatisticsMode, Step, SupervisedTrainer, TrainReport, TrainState,
    TrainerConfig, Tth, TthError,
};

/// One significant event: what the learner perceived and what the teacher did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DemoStep {
    /// What the learner perceived.
    pub observation: Vec<f64>,
    /// What the teacher did.
    pub action: usize,
}

/// One tour of the teacher, in temporal order.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Demonstration {
    /// The events, in temporal order.
    pub steps: Vec<DemoStep>,
}

/// The first decision at which two sequences of (observation, action) decisions, alike up to
/// there, decide the same observation differently: no greedy policy, whatever it remembers
/// of the sequence, can follow both past it. `None` if they never conflict (they part on an
/// observation, or one ends first).
pub fn first_conflict<'a>(
    a: impl IntoIterator<Item = (&'a [f64], usize)>,
    b: impl IntoIterator<Item = (&'a [f64], usize)>,
) -> Option<usize> {
    for (k, ((oa, aa), (ob, ab))) in a.into_iter().zip(b).enumerate() {
        if oa != ob {
            return None;
        }
        if aa != ab {
            return Some(k);
        }
    }
    None
}

impl Demonstration {
    /// The events as (observation, action) pairs.
    pub fn decisions(&self) -> impl Iterator<Item = (&[f64], usize)> {
        self.steps
            .iter()
            .map(|s| (s.observation.as_slice(), s.action))
    }

    /// Where this demonstration and `other` decide the same history differently
    /// ([`first_conflict`]): one network cannot solve both tasks.
    pub fn conflict_with(&self, other: &Demonstration) -> Option<usize> {
        first_conflict(self.decisions(), other.decisions())
    }
}

/// Turns demonstrations into a dataset: one sequence per demonstration (each starts from reset
/// activations), the order of events kept.
pub fn demonstrations_to_dataset(
    demos: &[Demonstration],
    inputs: usize,
    actions: usize,
) -> Result<Dataset> {
    let mut sequences = Vec::with_capacity(demos.len());
    for (d, demo) in demos.iter().enumerate() {
        let bad = |event: usize, reason: String| RlError::Demonstration {
            demo: d,
            event,
            reason,
        };
        if demo.steps.is_empty() {
            return Err(bad(0, "the demonstration is empty".into()));
        }
        let mut seq = Vec::with_capacity(demo.steps.len());
        for (e, step) in demo.steps.iter().enumerate() {
            if step.observation.len() != inputs {
                return Err(bad(
                    e,
                    format!(
                        "{} observation values, the network has {inputs} inputs",
                        step.observation.len()
                    ),
                ));
            }
            if step.action >= actions {
                return Err(bad(e, format!("action {} of only {actions}", step.action)));
            }
            let mut target = vec![0.0; actions];
            target[step.action] = 1.0;
            seq.push(Step {
                input: step.observation.clone(),
                target: Some(target),
            });
        }
        sequences.push(seq);
    }
    Ok(Dataset {
        inputs,
        outputs: actions,
        sequences,
    })
}

/// Trains `net` on the demonstrations with the supervised trainer (a failure comes back as
/// [`RlError::Training`], with where it happened and the report so far).
pub fn imitate(
    net: &mut Tth,
    demos: &[Demonstration],
    trainer: &TrainerConfig,
) -> Result<TrainReport> {
    let data = demonstrations_to_dataset(demos, net.inputs(), net.outputs())?;
    let trainer = SupervisedTrainer::new(trainer.clone());
    Ok(trainer.train(net, &data, &mut TrainState::default(), |_| {})?)
}

/// Whether a training error is learning gone numerically wrong (which a smaller rate may cure).
fn diverged(error: &TthError) -> bool {
    matches!(
        error,
        TthError::Diverged { .. } | TthError::Divergence { .. } | TthError::NonFinite { .. }
    )
}

/// How imitation trains, and how it recovers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ImitationConfig {
    /// The trainer; its `max_epochs` is the least budget.
    pub trainer: TrainerConfig,
    /// The budget grows by this many epochs per demonstrated event.
    pub epochs_per_event: u64,
    /// Attempts after the first, each from the untrained network.
    pub restarts: usize,
    /// Each restart's learning rate is the last one's times this.
    pub rate_factor: f64,
    /// The growth statistics of the restarts (`None`: the network's own, the paper's). An
    /// attempt that ends without converging is the learner's own evidence that the
    /// demonstration holds a conflict its units do not resolve; with every-step statistics
    /// a conflict met once per sequence is diluted by the sequence's other steps until the
    /// growth test never sees it, and on-change statistics let it through. A demonstration
    /// learned at the first attempt never meets them.
    pub retry_statistics: Option<StatisticsMode>,
}

impl Default for ImitationConfig {
    /// At least 30 epochs (the paper's "less than 30"), 20 more per event beyond 1.5, and up to
    /// three restarts at half the rate. On the paper's seven events the budget is 140 epochs
    /// and the first attempt converges in 13, so the paper's Fig. 2 is unchanged.
    fn default() -> Self {
        ImitationConfig {
            trainer: TrainerConfig {
                max_epochs: 30,
                ..TrainerConfig::default()
            },
            epochs_per_event: 20,
            restarts: 3,
            rate_factor: 0.5,
            retry_statistics: None,
        }
    }
}

impl ImitationConfig {
    /// The epochs one attempt may take on `events` demonstrated events in all.
    pub fn budget(&self, events: usize) -> u64 {
        self.trainer
            .max_epochs
            .max(self.epochs_per_event.saturating_mul(events as u64))
    }

    /// The trainer of one attempt on `demos`, its epochs within [`ImitationConfig::budget`].
    pub fn trainer_for(&self, demos: &[Demonstration]) -> TrainerConfig {
        let events = demos.iter().map(|d| d.steps.len()).sum();
        TrainerConfig {
            max_epochs: self.budget(events),
            ..self.trainer.clone()
        }
    }

    /// Checks the parameters' ranges.
    pub fn validate(&self) -> Result<()> {
        if !(self.rate_factor > 0.0 && self.rate_factor < 1.0) {
            return Err(RlError::InvalidConfig {
                field: "rate_factor",
                reason: format!("{} must be in (0, 1)", self.rate_factor),
            });
        }
        self.trainer
            .validate()
            .map_err(|e| RlError::InvalidConfig {
                field: "trainer",
                reason: match e {
                    TthError::InvalidConfig { field, reason } => format!("{field}: {reason}"),
                    other => other.to_string(),
                },
            })?;
        if self.epochs_per_event > tth_core::TthConfig::MAX_COUNT {
            return Err(RlError::InvalidConfig {
                field: "epochs_per_event",
                reason: format!("must be at most {}", tth_core::TthConfig::MAX_COUNT),
            });
        }
        if self.restarts > crate::limits::MAX_RESTARTS {
            return Err(RlError::InvalidConfig {
                field: "restarts",
                reason: format!("must be at most {}", crate::limits::MAX_RESTARTS),
            });
        }
        Ok(())
    }
}

/// How one attempt ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AttemptEnd {
    /// Every event learned within the tolerance.
    Converged,
    /// The budget passed first.
    NotConverged,
    /// A weight or output became non-finite; the message says where.
    Diverged(String),
}

/// One attempt at imitation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImitationAttempt {
    /// The attempt's learning rate.
    pub learning_rate: f64,
    /// Epochs it ran.
    pub epochs: u64,
    /// How it ended.
    pub end: AttemptEnd,
}

/// Imitation with the budget and the restarts of `config`, from the untrained `fresh`
/// network. Returns the trained network (the last attempt's, converged or not), the last
/// attempt's report (`None` if it diverged) and every attempt.
pub fn imitate_with_control(
    fresh: &Tth,
    demos: &[Demonstration],
    config: &ImitationConfig,
) -> Result<(Tth, Option<TrainReport>, Vec<ImitationAttempt>)> {
    config.validate()?;
    let data = demonstrations_to_dataset(demos, fresh.inputs(), fresh.outputs())?;
    let trainer = SupervisedTrainer::new(config.trainer_for(demos));
    let mut attempts = Vec::new();
    let mut rate = fresh.config().learning_rate;
    let growth = fresh.config().growth.clone();
    loop {
        let mut net = fresh.clone();
        net.set_learning_rate(rate)?;
        if let Some(statistics) = config.retry_statistics.filter(|_| !attempts.is_empty()) {
            net.set_growth(GrowthConfig {
                statistics,
                ..growth.clone()
            })?;
        }
        let mut state = TrainState::default();
        let (end, report) = match trainer.train(&mut net, &data, &mut state, |_| {}) {
            Ok(r) if r.converged => (AttemptEnd::Converged, Some(r)),
            Ok(r) => (AttemptEnd::NotConverged, Some(r)),
            Err(failure) if diverged(&failure.error) => {
                (AttemptEnd::Diverged(failure.error.to_string()), None)
            }
            Err(failure) => return Err(failure.into()),
        };
        let done = end == AttemptEnd::Converged || attempts.len() >= config.restarts;
        attempts.push(ImitationAttempt {
            learning_rate: rate,
            epochs: state.epochs,
            end,
        });
        if done {
            // The network keeps the rate that worked for what follows; the restarts'
            // statistics end with imitation.
            if net.config().growth != growth {
                net.set_growth(growth)?;
            }
            return Ok((net, report, attempts));
        }
        rate *= config.rate_factor;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dataset_keeps_order_and_checks_widths() {
        let demo = Demonstration {
            steps: vec![
                DemoStep {
                    observation: vec![1.0, 0.0],
                    action: 1,
                },
                DemoStep {
                    observation: vec![0.0, 1.0],
                    action: 0,
                },
            ],
        };
        let data = demonstrations_to_dataset(std::slice::from_ref(&demo), 2, 2).unwrap();
        assert_eq!(data.sequences[0][0].target, Some(vec![0.0, 1.0]));
        assert_eq!(data.sequences[0][1].input, vec![0.0, 1.0]);
        let e = demonstrations_to_dataset(std::slice::from_ref(&demo), 3, 2).unwrap_err();
        assert!(e.to_string().starts_with("demonstration 0, event 0"), "{e}");
        let e = demonstrations_to_dataset(&[demo], 2, 1).unwrap_err();
        assert!(e.to_string().contains("action 1 of only 1"), "{e}");
    }

    #[test]
    fn a_rate_that_overshoots_is_halved_until_imitation_converges() {
        let one_hot = |i: usize| (0..4).map(|j| f64::from(u8::from(i == j))).collect();
        let demo = Demonstration {
            steps: [(0, 0), (2, 2), (0, 2), (2, 2), (1, 1), (0, 1), (3, 3)]
                .iter()
                .map(|&(s, a)| DemoStep {
                    observation: one_hot(s),
                    action: a,
                })
                .collect(),
        };
        let fresh = tth_core::TthConfig {
            learning_rate: 4.0,
            ..tth_core::TthConfig::default()
        }
        .build()
        .unwrap();
        let config = ImitationConfig::default();
        assert_eq!(config.budget(7), 140);
        assert_eq!(config.budget(1), 30);
        let (net, report, attempts) = imitate_with_control(&fresh, &[demo], &config).unwrap();
        let rates: Vec<f64> = attempts.iter().map(|a| a.learning_rate).collect();
        assert_eq!(rates, [4.0, 2.0, 1.0, 0.5][..attempts.len()]);
        assert!(attempts.len() > 1, "{attempts:?}");
        assert!(
            attempts[..attempts.len() - 1]
                .iter()
                .all(|a| a.end != AttemptEnd::Converged)
        );
        assert_eq!(attempts.last().unwrap().end, AttemptEnd::Converged);
        assert!(report.unwrap().converged);
        assert_eq!(net.config().learning_rate, *rates.last().unwrap());
    }
}
