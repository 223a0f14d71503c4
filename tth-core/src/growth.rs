//! When to add a high-level unit: a weight that is pulled both ways, large changes on average in
//! size but small on average in sign, cannot be right with one value and wants a unit that lets
//! it vary with context. The test is a pluggable policy; Ring's ratio test and the difference
//! test are provided.

use crate::unit::{Link, NodeId};
use serde::{Deserialize, Serialize};

/// Decides from a weight's running statistics whether it wants a high-level unit.
///
/// `mean` is the running average of the weight's raw changes, `mabs` that of their magnitudes.
/// Return `Some(score)` when the weight should grow a unit: when several weights into one unit
/// want one in the same step, the highest score wins.
pub trait GrowthPolicy {
    /// `Some(score)` if the weight with these statistics wants a unit.
    fn score(&self, mean: f64, mabs: f64) -> Option<f64>;
}

/// The growth tests shipped with the engine (serialisable, so they live in configurations and
/// checkpoints). Custom tests implement [`GrowthPolicy`] and go through
/// [`Tth::learn_errors_with`](crate::Tth::learn_errors_with).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum GrowthRule {
    /// Never add units: a fixed network.
    Never,
    /// Ring's test: `mabs / (|mean| + epsilon) > theta`.
    Ratio {
        /// The threshold on the ratio.
        theta: f64,
        /// Keeps the ratio finite when the mean is near zero.
        epsilon: f64,
    },
    /// The difference test: `mabs > theta + |mean|`.
    Difference {
        /// The margin by which the magnitude must exceed the mean.
        theta: f64,
    },
}

impl GrowthPolicy for GrowthRule {
    fn score(&self, mean: f64, mabs: f64) -> Option<f64> {
        match *self {
            GrowthRule::Never => None,
            GrowthRule::Ratio { theta, epsilon } => {
                let ratio = mabs / (mean.abs() + epsilon);
                (ratio > theta).then_some(ratio)
            }
            GrowthRule::Difference { theta } => {
                let excess = mabs - mean.abs() - theta;
                (excess > 0.0).then_some(excess)
            }
        }
    }
}

/// When the running statistics of a weight are updated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StatisticsMode {
    /// Every learn step, zero changes included: suits dense streams (the Reber grammar).
    EveryStep,
    /// Only when the weight's input was active (non-zero) at the step it served: suits sparse
    /// inputs and long gaps, where a weight used once per sequence would otherwise never pass.
    ActiveOnly,
    /// Only when the weight's raw change is non-zero: its input was active and an error
    /// reached its unit. A high-level unit's weights carry error only at steps where the weight
    /// it modifies was in use, and in Q-learning an action's weights only where it was chosen;
    /// counting the other steps, even with the input active, dilutes a conflict that happens
    /// once per sequence until the test never sees it.
    OnChange,
}

/// How many units one unit's incoming weights may grow in one learn step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UnitsPerStep {
    /// One: the weight with the highest score among those that pass (the statistics of the
    /// unit's weights are then reset, so one conflict grows one unit).
    #[default]
    OnePerUnit,
    /// A unit on every weight that passes the test (caps permitting).
    EveryWeight,
}

/// Everything about growth: the test, the averaging, the caps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GrowthConfig {
    /// The growth test.
    pub rule: GrowthRule,
    /// The averaging rate of the running statistics, in (0, 1].
    pub sigma: f64,
    /// When the statistics are updated.
    pub statistics: StatisticsMode,
    /// Reset the statistics of every weight into the destination unit when a unit is created
    /// (`mabs = 0`, `mean = 1`), as Ring does, so that one conflict grows one unit.
    pub reset_on_creation: bool,
    /// One unit per destination unit and step, or one on every weight that passes.
    pub units_per_step: UnitsPerStep,
    /// The most high-level units the network may hold; `None` for no cap.
    pub max_units: Option<usize>,
    /// The greatest height a unit may have (outputs are height 0); `None` for no cap.
    pub max_height: Option<usize>,
}

impl Default for GrowthConfig {
    fn default() -> Self {
        GrowthConfig {
            rule: GrowthRule::Difference { theta: 0.05 },
            sigma: 0.3,
            statistics: StatisticsMode::EveryStep,
            reset_on_creation: true,
            units_per_step: UnitsPerStep::OnePerUnit,
            max_units: None,
            max_height: None,
        }
    }
}

/// A unit the network created by itself, and when.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GrowthEvent {
    /// The network's learn-step counter when the unit was made.
    pub learn_step: u64,
    /// The new unit (its paper number is [`Tth::unit_number`](crate::Tth::unit_number)).
    pub node: NodeId,
    /// The weight it modifies.
    pub link: Link,
    /// Its height (1 + the height of the unit it feeds).
    pub height: u32,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratio_and_difference_tests() {
        let ratio = GrowthRule::Ratio {
            theta: 1.0,
            epsilon: 0.1,
        };
        // Pulled both ways: large magnitude, small mean.
        assert!(ratio.score(0.0, 0.2).is_some());
        // Pulled one way: magnitude equals the mean.
        assert!(ratio.score(0.2, 0.2).is_none());
        let diff = GrowthRule::Difference { theta: 0.05 };
        assert!(diff.score(0.1, 0.2).is_some());
        assert!(diff.score(0.16, 0.2).is_none());
        assert!(GrowthRule::Never.score(0.0, 100.0).is_none());
    }
}
