//! Sequences for supervised training: the engine's side of the `tth fit` data format. Each
//! sequence starts from reset activations; steps are in time order; a step may have no target.

use crate::error::{Result, TthError};
use serde::{Deserialize, Serialize};

/// One time step: an input and, optionally, the outputs wanted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// One value per input unit.
    pub input: Vec<f64>,
    /// One value per output unit, or none for a step that is only fed.
    #[serde(default)]
    pub target: Option<Vec<f64>>,
}

/// Sequences with their declared input and output widths.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dataset {
    /// The length of every input.
    pub inputs: usize,
    /// The length of every target.
    pub outputs: usize,
    /// The sequences, each a list of steps in time order.
    pub sequences: Vec<Vec<Step>>,
}

impl Dataset {
    /// Checks widths and values; the error names the sequence and step (0-based).
    pub fn validate(&self) -> Result<()> {
        let bad = |sequence, step, reason: String| TthError::Data {
            sequence,
            step,
            reason,
        };
        for (field, width) in [("inputs", self.inputs), ("outputs", self.outputs)] {
            if width == 0 {
                return Err(TthError::DataShape {
                    field,
                    reason: "must be at least 1".into(),
                });
            }
        }
        if self.sequences.is_empty() {
            return Err(TthError::DataShape {
                field: "sequences",
                reason: "is empty: there is nothing to learn (give at least one sequence)".into(),
            });
        }
        for (s, seq) in self.sequences.iter().enumerate() {
            if seq.is_empty() {
                return Err(bad(s, 0, "the sequence is empty".into()));
            }
            for (t, step) in seq.iter().enumerate() {
                if step.input.len() != self.inputs {
                    return Err(bad(
                        s,
                        t,
                        format!(
                            "input has {} values, `inputs` is {}",
                            step.input.len(),
                            self.inputs
                        ),
                    ));
                }
                if let Some(i) = step.input.iter().position(|v| !v.is_finite()) {
                    return Err(bad(s, t, format!("input value {i} is not finite")));
                }
                if let Some(target) = &step.target {
                    if target.len() != self.outputs {
                        return Err(bad(
                            s,
                            t,
                            format!(
                                "target has {} values, `outputs` is {}",
                                target.len(),
                                self.outputs
                            ),
                        ));
                    }
                    if let Some(i) = target.iter().position(|v| !v.is_finite()) {
                        return Err(bad(s, t, format!("target value {i} is not finite")));
                    }
                }
            }
        }
        Ok(())
    }

    /// Total number of steps.
    pub fn steps(&self) -> usize {
        self.sequences.iter().map(Vec::len).sum()
    }
}
