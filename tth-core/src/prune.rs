//! Pruning: removing high-level units whose effect is negligible.
//!
//! Ring's TTH never removes a unit, and under noise it builds more than it needs (the paper's
//! remark). A prune policy judges each high-level unit on a replay of recent experience; the
//! judged unit leaves together with the units stacked on its weights (they would feed a weight
//! that no longer exists), see [`Tth::remove_unit`]. Pruning is off unless called, and
//! [`PruneRule::Never`] is the default rule.
//!
//! Units are judged from the newest to the oldest, each on the network as already pruned, and
//! the output test compares with the outputs *before* pruning began: the removals together,
//! not each one alone, stay within the tolerance.

use crate::error::Result;
use crate::network::Tth;
use crate::unit::{Link, NodeId, NodeKind};
use serde::{Deserialize, Serialize};

/// What a policy is shown when it judges a unit.
#[derive(Debug)]
pub struct PruneCandidate<'a> {
    /// The network as pruned so far, still holding the unit.
    pub network: &'a Tth,
    /// The unit being judged.
    pub unit: NodeId,
    /// The network as it would be without the unit and the units above it.
    pub without: &'a Tth,
    /// The replay: input sequences, each from reset activations.
    pub replay: &'a [Vec<Vec<f64>>],
    /// The outputs of the unpruned network over the replay.
    pub reference: &'a [Vec<Vec<f64>>],
}

/// Decides whether a high-level unit may go, and says why.
pub trait PrunePolicy {
    /// `Some(reason)` if the candidate unit may go, `None` to keep it.
    fn judge(&self, candidate: &PruneCandidate<'_>) -> Result<Option<PruneReason>>;
}

/// Why a unit was removed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PruneReason {
    /// Without it the outputs over the replay moved by at most `max_change` from the unpruned
    /// network's.
    NegligibleEffect {
        /// The largest change of an output.
        max_change: f64,
    },
    /// Every weight into it, and every weight of the units above it, is at most `max_weight`
    /// in size.
    SmallWeights {
        /// The largest weight's magnitude.
        max_weight: f64,
    },
}

/// The prune policies shipped with the engine.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum PruneRule {
    /// Keep every unit.
    #[default]
    Never,
    /// Remove a unit if, without it, no output over the replay moves by more than `tolerance`.
    OutputEffect {
        /// The largest change of an output allowed.
        tolerance: f64,
    },
    /// Remove a unit whose incoming weights (and those of the units above it) all stayed
    /// within `threshold` of zero: its activation, and so its effect, is that small.
    SmallWeights {
        /// The largest weight's magnitude allowed.
        threshold: f64,
    },
}

impl PrunePolicy for PruneRule {
    fn judge(&self, c: &PruneCandidate<'_>) -> Result<Option<PruneReason>> {
        match *self {
            PruneRule::Never => Ok(None),
            PruneRule::OutputEffect { tolerance } => {
                let outputs = replay_outputs(c.without, c.replay)?;
                let max_change = largest_difference(&outputs, c.reference);
                Ok((max_change <= tolerance)
                    .then_some(PruneReason::NegligibleEffect { max_change }))
            }
            PruneRule::SmallWeights { threshold } => {
                let net = c.network;
                let mut rows = vec![c.unit];
                rows.extend(net.units_above(c.unit));
                let max_weight = rows
                    .iter()
                    .flat_map(|r| {
                        (0..net.input_width()).map(move |j| net.weights.get(r.0 as usize, j))
                    })
                    .fold(0.0f64, |m, w| m.max(w.abs()));
                Ok((max_weight <= threshold).then_some(PruneReason::SmallWeights { max_weight }))
            }
        }
    }
}

/// A removed unit, numbered as in the network before pruning.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PrunedUnit {
    /// The paper's number of the judged unit before pruning.
    pub number: usize,
    /// The weight it modified, by the paper's numbers before pruning (`to`, `from`).
    pub modified: (usize, usize),
    /// Its height.
    pub height: u32,
    /// The units above it that went with it (paper numbers before pruning).
    pub with_units_above: Vec<usize>,
    /// Why it went.
    pub reason: PruneReason,
}

/// What pruning did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PruneReport {
    /// High-level units before pruning.
    pub units_before: usize,
    /// High-level units after pruning.
    pub units_after: usize,
    /// The units judged removable, each with the units above it that went along.
    pub removed: Vec<PrunedUnit>,
}

/// The outputs of `net` (on a copy, from reset activations) over each input sequence.
pub fn replay_outputs(net: &Tth, replay: &[Vec<Vec<f64>>]) -> Result<Vec<Vec<Vec<f64>>>> {
    let mut net = net.clone();
    replay
        .iter()
        .map(|seq| {
            net.reset();
            seq.iter().map(|x| Ok(net.step(x)?.to_vec())).collect()
        })
        .collect()
}

fn largest_difference(a: &[Vec<Vec<f64>>], b: &[Vec<Vec<f64>>]) -> f64 {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).abs()))
        .fold(0.0, f64::max)
}

impl Tth {
    /// Removes the high-level units `policy` judges negligible on `replay` (input sequences,
    /// each from reset activations), newest first, and reports what went and why. Activations
    /// and input history are reset afterwards, as the old ones belong to the old structure.
    pub fn prune(
        &mut self,
        policy: &dyn PrunePolicy,
        replay: &[Vec<Vec<f64>>],
    ) -> Result<PruneReport> {
        let reference = replay_outputs(self, replay)?;
        let units_before = self.high_level_units();
        // The paper number before pruning of each current row.
        let mut original: Vec<usize> = (0..self.node_count())
            .map(|r| self.unit_number(NodeId(r as u32)))
            .collect();
        let mut removed = Vec::new();
        let mut row = self.node_count();
        while row > self.outputs() {
            row -= 1;
            let unit = NodeId(row as u32);
            let NodeKind::HighLevel { link } = self.nodes[row].kind else {
                continue;
            };
            let mut without = self.clone();
            let gone = without.remove_unit(unit)?;
            let candidate = PruneCandidate {
                network: self,
                unit,
                without: &without,
                replay,
                reference: &reference,
            };
            if let Some(reason) = policy.judge(&candidate)? {
                removed.push(self.record_removal(&original, &gone, link, reason));
                for g in gone.iter().rev() {
                    original.remove(g.0 as usize);
                }
                *self = without;
            }
        }
        self.reset();
        Ok(PruneReport {
            units_before,
            units_after: self.high_level_units(),
            removed,
        })
    }

    fn record_removal(
        &self,
        original: &[usize],
        gone: &[NodeId],
        link: Link,
        reason: PruneReason,
    ) -> PrunedUnit {
        let row = gone[0].0 as usize;
        PrunedUnit {
            number: original[row],
            modified: (original[link.to.0 as usize], link.from.0 as usize),
            height: self.nodes[row].height,
            with_units_above: gone[1..].iter().map(|g| original[g.0 as usize]).collect(),
            reason,
        }
    }
}

/// The input sequences of a dataset, for replay.
pub fn replay_of(data: &crate::data::Dataset) -> Vec<Vec<Vec<f64>>> {
    data.sequences
        .iter()
        .map(|seq| seq.iter().map(|s| s.input.clone()).collect())
        .collect()
}
