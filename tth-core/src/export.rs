//! The network described for people and for drawing: every unit with the paper's number, its
//! height, the weight it modifies and its incoming weights. Serialises to JSON as is; the
//! `tth` binary draws it as SVG.
//!
//! The paper numbers inputs first (`0..width`, the bias last), then outputs, then high-level
//! units in creation order ([`Tth::unit_number`]); so do these records.

use crate::network::Tth;
use crate::unit::{NodeId, NodeKind};
use serde::{Deserialize, Serialize};

/// An input unit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InputRecord {
    /// The paper's number (the column of the weight matrix).
    pub number: usize,
    /// The constant value of the bias input, for the bias only.
    pub bias: Option<f64>,
}

/// A weight, by the paper's numbers of its ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct LinkRecord {
    /// The unit the weight feeds.
    pub to: usize,
    /// The input it comes from.
    pub from: usize,
}

/// A non-input unit: an output or a high-level unit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UnitRecord {
    /// The paper's number.
    pub number: usize,
    /// `"output"` or `"high_level"`.
    pub kind: String,
    /// The output's index among the outputs (outputs only).
    pub output: Option<usize>,
    /// 0 for outputs, 1 + the height of the unit fed for high-level units.
    pub height: u32,
    /// The weight this high-level unit modifies (high-level units only).
    pub modifies: Option<LinkRecord>,
    /// The weights from every input into this unit, in input order.
    pub weights: Vec<f64>,
}

/// The whole network.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NetworkRecord {
    /// The inputs, the bias last.
    pub inputs: Vec<InputRecord>,
    /// Outputs first, in output order, then high-level units in creation order.
    pub units: Vec<UnitRecord>,
    /// The greatest unit height.
    pub max_height: usize,
}

impl NetworkRecord {
    /// The unit with the paper's number `number`.
    pub fn unit(&self, number: usize) -> Option<&UnitRecord> {
        self.units.iter().find(|u| u.number == number)
    }
}

impl Tth {
    /// The network as a record for export (JSON, pictures).
    pub fn export(&self) -> NetworkRecord {
        let width = self.input_width();
        let inputs = (0..width)
            .map(|j| InputRecord {
                number: j,
                bias: self.config.bias.filter(|_| j == self.config.inputs),
            })
            .collect();
        let mut units: Vec<UnitRecord> = self
            .nodes
            .iter()
            .enumerate()
            .map(|(row, node)| {
                let number = self.unit_number(NodeId(row as u32));
                let weights = (0..width).map(|j| self.weights.get(row, j)).collect();
                match node.kind {
                    NodeKind::Output { index } => UnitRecord {
                        number,
                        kind: "output".into(),
                        output: Some(index as usize),
                        height: 0,
                        modifies: None,
                        weights,
                    },
                    NodeKind::HighLevel { link } => UnitRecord {
                        number,
                        kind: "high_level".into(),
                        output: None,
                        height: node.height,
                        modifies: Some(LinkRecord {
                            to: self.unit_number(link.to),
                            from: link.from.0 as usize,
                        }),
                        weights,
                    },
                }
            })
            .collect();
        // Rows already list outputs first in this engine; sort anyway so that the promise holds
        // whatever the row order.
        units.sort_by_key(|u| (u.kind != "output", u.output, u.number));
        NetworkRecord {
            inputs,
            units,
            max_height: self.max_height(),
        }
    }
}
