//! Imitation (the paper's section 4): the teacher's demonstrations, sequences of
//! (sensation, action) events in temporal order, become supervised sequences (target 1 for the
//! teacher's action, 0 for the others) and train the network with Ring's supervised rule.

use crate::error::{Result, RlError};
use serde::{Deserialize, Serialize};
use tth_core::{Dataset, Step, SupervisedTrainer, TrainReport, TrainState, TrainerConfig, Tth};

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
}
