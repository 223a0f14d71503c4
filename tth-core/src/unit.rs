//! Typed handles for the units of a network.
//!
//! Inputs are columns of the weight matrix; every other unit (outputs and high-level units) is a
//! row, in creation order, which is also a valid bottom-up order for learning: a high-level unit
//! always feeds a unit created before it.

use serde::{Deserialize, Serialize};
use std::fmt;

/// An input unit: a column of the weight matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct InputId(pub u32);

/// A non-input unit (an output or a high-level unit): a row of the weight matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct NodeId(pub u32);

/// A weight: from input `from` into non-input unit `to`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Link {
    pub to: NodeId,
    pub from: InputId,
}

/// What a non-input unit is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum NodeKind {
    /// Output number `index` (an action or a prediction).
    Output { index: u32 },
    /// A high-level unit modifying the weight `link`.
    HighLevel { link: Link },
}

/// A non-input unit's place in the hierarchy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Node {
    pub kind: NodeKind,
    /// 0 for outputs, 1 + the height of the unit fed for high-level units: the delay in steps
    /// before a change of this unit's activation reaches an output.
    pub height: u32,
}

impl fmt::Display for InputId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "input {}", self.0)
    }
}

impl fmt::Display for NodeId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "node {}", self.0)
    }
}

impl fmt::Display for Link {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} <- {}", self.to, self.from)
    }
}
