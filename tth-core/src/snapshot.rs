//! A plain image of a training run's state for compact binary formats.
//!
//! The public types are shaped for people (TOML and JSON): internally tagged enums
//! (`rule = { kind = "ratio", .. }`) and flattened records. Compact formats such as bincode and
//! postcard do not describe themselves, so they cannot decode those shapes. This image mirrors
//! the state field by field with plain serde shapes; building a `Tth` from it names every field,
//! so a field added to the network fails to compile here instead of being silently dropped.

use crate::clock::{Clock, ClockState};
use crate::config::{InitialWeights, KernelChoice, StepSize, TthConfig};
use crate::growth::{GrowthConfig, GrowthEvent, GrowthRule, StatisticsMode, UnitsPerStep};
use crate::history::InputHistory;
use crate::matrix::Matrix;
use crate::network::{Modifier, Tth};
use crate::output::OutputLayer;
use crate::trainer::{CreatedUnit, EpochRecord, TrainState};
use crate::unit::Node;
use serde::{Deserialize, Serialize};

/// The growth test, and how many units a step may grow. The choice of units per step came
/// after format 1 was fixed: it is a variant appended at the end (so files written before it
/// still read as one unit per step) rather than a field, which would change every file.
#[derive(Debug, Clone, Serialize, Deserialize)]
enum RuleImage {
    Never,
    Ratio { theta: f64, epsilon: f64 },
    Difference { theta: f64 },
    EveryWeight(Box<RuleImage>),
}

impl RuleImage {
    fn of(growth: &GrowthConfig) -> RuleImage {
        let rule = match growth.rule {
            GrowthRule::Never => RuleImage::Never,
            GrowthRule::Ratio { theta, epsilon } => RuleImage::Ratio { theta, epsilon },
            GrowthRule::Difference { theta } => RuleImage::Difference { theta },
        };
        match growth.units_per_step {
            UnitsPerStep::OnePerUnit => rule,
            UnitsPerStep::EveryWeight => RuleImage::EveryWeight(Box::new(rule)),
        }
    }

    fn rule(self) -> (GrowthRule, UnitsPerStep) {
        match self {
            RuleImage::Never => (GrowthRule::Never, UnitsPerStep::OnePerUnit),
            RuleImage::Ratio { theta, epsilon } => (
                GrowthRule::Ratio { theta, epsilon },
                UnitsPerStep::OnePerUnit,
            ),
            RuleImage::Difference { theta } => {
                (GrowthRule::Difference { theta }, UnitsPerStep::OnePerUnit)
            }
            RuleImage::EveryWeight(inner) => (inner.rule().0, UnitsPerStep::EveryWeight),
        }
    }
}

/// The step size, and the output layer. The softmax output came after format 4 was fixed: like
/// [`RuleImage::EveryWeight`] it is a variant appended at the end (files written before it
/// still read as linear outputs, the first two variants being `StepSize`'s own) rather than a
/// field, which would change every file.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
enum StepImage {
    Fixed,
    Normalised,
    Softmax(StepSize),
    /// Bounded steps came after the softmax: appended, so every earlier file reads as before.
    Bounded,
    /// Stable steps came after bounded steps: appended too.
    Stable,
}

impl StepImage {
    fn of(c: &TthConfig) -> StepImage {
        match (c.output, c.step_size) {
            (OutputLayer::Softmax, step) => StepImage::Softmax(step),
            (OutputLayer::Linear, StepSize::Fixed) => StepImage::Fixed,
            (OutputLayer::Linear, StepSize::Normalised) => StepImage::Normalised,
            (OutputLayer::Linear, StepSize::Bounded) => StepImage::Bounded,
            (OutputLayer::Linear, StepSize::Stable) => StepImage::Stable,
        }
    }

    fn parts(self) -> (StepSize, OutputLayer) {
        match self {
            StepImage::Fixed => (StepSize::Fixed, OutputLayer::Linear),
            StepImage::Normalised => (StepSize::Normalised, OutputLayer::Linear),
            StepImage::Softmax(step) => (step, OutputLayer::Softmax),
            StepImage::Bounded => (StepSize::Bounded, OutputLayer::Linear),
            StepImage::Stable => (StepSize::Stable, OutputLayer::Linear),
        }
    }
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
enum InitialImage {
    Zero,
    Uniform { range: f64, seed: u64 },
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct ConfigImage {
    inputs: usize,
    outputs: usize,
    bias: Option<f64>,
    learning_rate: f64,
    step_size: StepImage,
    rule: RuleImage,
    sigma: f64,
    statistics: StatisticsMode,
    reset_on_creation: bool,
    max_units: Option<usize>,
    max_height: Option<usize>,
    max_lag: usize,
    initial_weights: InitialImage,
    kernel: KernelChoice,
    clock: Clock,
}

/// Every field of a [`Tth`], in plain shapes.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct NetworkImage {
    config: ConfigImage,
    weights: Matrix,
    nodes: Vec<Node>,
    output_rows: Vec<u32>,
    modifier_of: Vec<u32>,
    modifiers: Vec<Modifier>,
    act: Vec<f64>,
    prev: Vec<f64>,
    out: Vec<f64>,
    history: InputHistory,
    clock_state: ClockState,
    mean: Matrix,
    mabs: Matrix,
    pending: Option<Matrix>,
    delta: Vec<f64>,
    step_scale: Vec<f64>,
    source_slot: Vec<usize>,
    growth_log: Vec<GrowthEvent>,
    refused_growth: u64,
    steps: u64,
    learn_steps: u64,
    max_height: u32,
}

/// A [`TrainState`] with the created units as plain pairs.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct TrainStateImage {
    epochs: u64,
    converged_at: Option<u64>,
    history: Vec<EpochRecord>,
    created: Vec<(u64, GrowthEvent)>,
}

impl From<&TthConfig> for ConfigImage {
    fn from(c: &TthConfig) -> Self {
        ConfigImage {
            inputs: c.inputs,
            outputs: c.outputs,
            bias: c.bias,
            learning_rate: c.learning_rate,
            step_size: StepImage::of(c),
            rule: RuleImage::of(&c.growth),
            sigma: c.growth.sigma,
            statistics: c.growth.statistics,
            reset_on_creation: c.growth.reset_on_creation,
            max_units: c.growth.max_units,
            max_height: c.growth.max_height,
            max_lag: c.max_lag,
            initial_weights: match c.initial_weights {
                InitialWeights::Zero => InitialImage::Zero,
                InitialWeights::Uniform { range, seed } => InitialImage::Uniform { range, seed },
            },
            kernel: c.kernel,
            clock: c.clock,
        }
    }
}

impl From<ConfigImage> for TthConfig {
    fn from(c: ConfigImage) -> Self {
        let (rule, units_per_step) = c.rule.rule();
        let (step_size, output) = c.step_size.parts();
        TthConfig {
            inputs: c.inputs,
            outputs: c.outputs,
            bias: c.bias,
            learning_rate: c.learning_rate,
            step_size,
            growth: GrowthConfig {
                rule,
                sigma: c.sigma,
                statistics: c.statistics,
                reset_on_creation: c.reset_on_creation,
                units_per_step,
                max_units: c.max_units,
                max_height: c.max_height,
            },
            max_lag: c.max_lag,
            initial_weights: match c.initial_weights {
                InitialImage::Zero => InitialWeights::Zero,
                InitialImage::Uniform { range, seed } => InitialWeights::Uniform { range, seed },
            },
            kernel: c.kernel,
            output,
            clock: c.clock,
        }
    }
}

impl From<&Tth> for NetworkImage {
    fn from(n: &Tth) -> Self {
        NetworkImage {
            config: (&n.config).into(),
            weights: n.weights.clone(),
            nodes: n.nodes.clone(),
            output_rows: n.output_rows.clone(),
            modifier_of: n.modifier_of.clone(),
            modifiers: n.modifiers.clone(),
            act: n.act.clone(),
            prev: n.prev.clone(),
            out: n.out.clone(),
            history: n.history.clone(),
            clock_state: n.clock,
            mean: n.mean.clone(),
            mabs: n.mabs.clone(),
            pending: n.pending.clone(),
            delta: n.delta.clone(),
            step_scale: n.step_scale.clone(),
            source_slot: n.source_slot.clone(),
            growth_log: n.growth_log.clone(),
            refused_growth: n.refused_growth,
            steps: n.steps,
            learn_steps: n.learn_steps,
            max_height: n.max_height,
        }
    }
}

impl From<Tth> for NetworkImage {
    fn from(n: Tth) -> Self {
        (&n).into()
    }
}

impl TryFrom<NetworkImage> for Tth {
    type Error = String;

    fn try_from(image: NetworkImage) -> Result<Self, String> {
        image.into_network()
    }
}

impl NetworkImage {
    /// The network, after checking that its configuration is valid and its tables agree.
    pub(crate) fn into_network(self) -> Result<Tth, String> {
        let config: TthConfig = self.config.into();
        config.validate().map_err(|e| e.to_string())?;
        let net = Tth {
            config,
            weights: self.weights,
            nodes: self.nodes,
            output_rows: self.output_rows,
            modifier_of: self.modifier_of,
            modifiers: self.modifiers,
            act: self.act,
            prev: self.prev,
            out: self.out,
            history: self.history,
            clock: self.clock_state,
            mean: self.mean,
            mabs: self.mabs,
            pending: self.pending,
            delta: self.delta,
            step_scale: self.step_scale,
            source_slot: self.source_slot,
            growth_log: self.growth_log,
            refused_growth: self.refused_growth,
            steps: self.steps,
            learn_steps: self.learn_steps,
            max_height: self.max_height,
        };
        net.check_shape()?;
        Ok(net)
    }
}

impl From<&TrainState> for TrainStateImage {
    fn from(s: &TrainState) -> Self {
        TrainStateImage {
            epochs: s.epochs,
            converged_at: s.converged_at,
            history: s.history.clone(),
            created: s
                .created
                .iter()
                .map(|c| (c.epoch, c.event.clone()))
                .collect(),
        }
    }
}

impl From<TrainStateImage> for TrainState {
    fn from(s: TrainStateImage) -> Self {
        TrainState {
            epochs: s.epochs,
            converged_at: s.converged_at,
            history: s.history,
            created: s
                .created
                .into_iter()
                .map(|(epoch, event)| CreatedUnit { epoch, event })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Files of format 4 stored a `StepSize` where `StepImage` now stands: its first two
    /// variants must encode to the same bytes, so those files read as linear outputs.
    #[test]
    fn step_image_reads_the_step_sizes_of_earlier_files() {
        for (step, image) in [
            (StepSize::Fixed, StepImage::Fixed),
            (StepSize::Normalised, StepImage::Normalised),
        ] {
            let old = crate::codec::encode(&step).unwrap();
            assert_eq!(old, crate::codec::encode(&image).unwrap());
            let read: StepImage = crate::codec::decode(&old).unwrap();
            assert_eq!(read.parts(), (step, OutputLayer::Linear));
        }
        let bounded = TthConfig {
            step_size: StepSize::Bounded,
            ..TthConfig::default()
        };
        let read: StepImage =
            crate::codec::decode(&crate::codec::encode(&StepImage::of(&bounded)).unwrap()).unwrap();
        assert_eq!(read.parts(), (StepSize::Bounded, OutputLayer::Linear));
        let softmax = StepImage::Softmax(StepSize::Normalised);
        let read: StepImage =
            crate::codec::decode(&crate::codec::encode(&softmax).unwrap()).unwrap();
        assert_eq!(read.parts(), (StepSize::Normalised, OutputLayer::Softmax));
    }
}
