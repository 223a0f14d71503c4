//! Typed handles for the units of a network, and the one numbering people read.
//!
//! Inputs are columns of the weight matrix; every other unit (outputs and high-level units) is a
//! row, in creation order, which is also a valid bottom-up order for learning: a high-level unit
//! always feeds a unit created before it.
//!
//! The handles hold matrix indices (an [`InputId`] is a column, a [`NodeId`] a row). People read
//! the paper's numbering instead, everywhere: error messages, `tth fit`, exports and pictures
//! number the inputs `0..width` (the bias last) and then the non-input units in row order, so
//! in the paper's 4x4 network the outputs are units 4-7 and the first high-level unit is 8.
//! [`NodeId::unit_number`] and [`Link::numbered`] convert (they need the input width, which
//! [`Tth::input_width`](crate::Tth::input_width) gives); the handles have no `Display` of their
//! own, so a row is never printed as if it were a unit number.

use serde::{Deserialize, Serialize};
use std::fmt;

/// An input unit: a column of the weight matrix. Its index is also its unit number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct InputId(pub u32);

/// A non-input unit (an output or a high-level unit): a row of the weight matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct NodeId(pub u32);

/// A weight: from input `from` into non-input unit `to`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Link {
    /// The unit the weight feeds.
    pub to: NodeId,
    /// The input the weight comes from.
    pub from: InputId,
}

/// What a non-input unit is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum NodeKind {
    /// Output number `index` (an action or a prediction).
    Output {
        /// The output's position among the outputs.
        index: u32,
    },
    /// A high-level unit modifying the weight `link`.
    HighLevel {
        /// The weight the unit's activation is added to.
        link: Link,
    },
}

/// A non-input unit's place in the hierarchy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Node {
    /// Output or high-level unit.
    pub kind: NodeKind,
    /// 0 for outputs, 1 + the height of the unit fed for high-level units: the delay in steps
    /// before a change of this unit's activation reaches an output.
    pub height: u32,
}

impl NodeId {
    /// The paper's number of this unit in a network whose input width (inputs and bias) is
    /// `input_width`.
    pub fn unit_number(self, input_width: usize) -> usize {
        input_width + self.0 as usize
    }
}

impl Link {
    /// The weight named by the paper's unit numbers: displays as `weight 4 <- input 0`.
    pub fn numbered(self, input_width: usize) -> NumberedLink {
        NumberedLink {
            to: self.to.unit_number(input_width),
            from: self.from.0 as usize,
        }
    }
}

/// A weight by the paper's unit numbers of its ends (see [`Link::numbered`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NumberedLink {
    /// The unit number of the unit the weight feeds.
    pub to: usize,
    /// The unit number of the input it comes from.
    pub from: usize,
}

impl fmt::Display for InputId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "input {}", self.0)
    }
}

impl fmt::Display for NumberedLink {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "weight {} <- input {}", self.to, self.from)
    }
}
