//! The greedy path: what a network does when it always takes its best action, without learning.
//! This is what the paper's tables print (inputs, reward, all outputs at each decision) and how
//! "the task is solved" is judged.

use crate::env::Environment;
use crate::error::{Result, RlError};
use crate::explore::argmax;
use serde::{Deserialize, Serialize};
use tth_core::Tth;

/// One row of a paper table: `t=k: In ... / r=.. Out ...`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableRow {
    pub input: Vec<f64>,
    pub outputs: Vec<f64>,
    pub action: usize,
    pub reward: f64,
}

/// A greedy run through the task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rollout {
    pub rows: Vec<TableRow>,
    /// Positive reward was earned.
    pub solved: bool,
}

impl Rollout {
    /// The utility of the action taken at each decision (the paper's figures' numbers).
    pub fn chosen_utilities(&self) -> Vec<f64> {
        self.rows.iter().map(|r| r.outputs[r.action]).collect()
    }

    /// The outputs at each decision.
    pub fn outputs(&self) -> Vec<Vec<f64>> {
        self.rows.iter().map(|r| r.outputs.clone()).collect()
    }

    /// Prints the rows in the paper's layout (Figs. 3 and 6), two decimals.
    pub fn paper_table(&self) -> String {
        let fmt = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x:5.2}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let mut text = String::new();
        for (t, row) in self.rows.iter().enumerate() {
            text.push_str(&format!("t={}:\tIn\t{}\n", t + 1, fmt(&row.input)));
            text.push_str(&format!("r={}\tOut\t{}\n", row.reward, fmt(&row.outputs)));
        }
        text
    }
}

/// Runs `net` (a copy: the network itself is untouched) greedily through `env` from the reset
/// with `seed`, for at most `max_steps` decisions.
pub fn greedy_rollout(
    net: &Tth,
    env: &mut dyn Environment,
    seed: u64,
    max_steps: usize,
) -> Result<Rollout> {
    let mut net = net.clone();
    net.reset();
    let mut observation = env.reset(seed);
    let mut rows = Vec::new();
    let mut reward = 0.0;
    for _ in 0..max_steps {
        let outputs = net.step(&observation)?.to_vec();
        if let Some(i) = outputs.iter().position(|o| !o.is_finite()) {
            return Err(RlError::NonFinite(format!("output {i} on the greedy path")));
        }
        let action = argmax(&outputs);
        let t = env.step(action)?;
        reward += t.reward;
        rows.push(TableRow {
            input: observation,
            outputs,
            action,
            reward: t.reward,
        });
        observation = t.observation;
        if t.terminated || t.truncated {
            break;
        }
    }
    Ok(Rollout {
        rows,
        solved: reward > 0.0,
    })
}
