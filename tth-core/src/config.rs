//! The validated configuration that builds a network. Configuration, learned state and the
//! learning loop are separate types: a [`TthConfig`] is checked once, then
//! [`TthConfig::build`] (next to the network, in `network.rs`, so that this module knows
//! nothing of it) makes a [`Tth`](crate::Tth) that is always valid.

use crate::clock::Clock;
use crate::error::{Result, TthError};
use crate::growth::{GrowthConfig, GrowthRule};
use crate::output::OutputLayer;
use serde::{Deserialize, Serialize};

/// How the initial weights are set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum InitialWeights {
    /// All zero: fully deterministic, the paper's choice.
    Zero,
    /// Uniform in `[-range, range]`, drawn from stream
    /// [`crate::rng::INITIAL_WEIGHTS_STREAM`] of `seed`.
    Uniform {
        /// The largest magnitude of an initial weight.
        range: f64,
        /// The seed of the stream the weights are drawn from.
        seed: u64,
    },
}

/// Which matrix-vector kernel the forward pass uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KernelChoice {
    /// A plain loop for small networks (faer's fixed cost per call dominates there), faer's
    /// product from [`Tth::FAER_THRESHOLD`](crate::Tth::FAER_THRESHOLD) weights up.
    Auto,
    /// Always the plain loop (skips inactive inputs: fast on one-hot data).
    Loop,
    /// Always faer's product.
    Faer,
}

/// How large a learn step is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepSize {
    /// Every weight moves by `eta` times its raw change (Ring's rule as published).
    Fixed,
    /// Normalised least mean squares: where the squared length `G` of an output's gradient
    /// (over its whole tree of high-level units) exceeds 1, that output's step is divided by
    /// `G`. A chain of `d` units all active moves its output by `eta * (d + 1)` times the error
    /// at a fixed step and overshoots once that passes 2; normalised, it moves by `eta` times
    /// the error whatever the depth. With one-hot inputs and no units `G` is 1: nothing changes.
    Normalised,
    /// The fixed step wherever it is stable, cut only where it is not: an output's step is
    /// `min(eta, 1 / G)`, so that the effective step `k = eta * G` (how far one update moves
    /// the output, as a fraction of its error) never exceeds 1. One update alone is stable
    /// for `k < 2`; a sensation learned at two decisions in a row with the lag-1 error of
    /// Q-learning (computed before the previous update) is the delayed iteration
    /// `e' = e - k * e_before`, whose error shrinks only for `k < 1` (its roots have
    /// modulus `sqrt(k)`). With the paper's `eta = 0.5` and one-hot inputs this leaves every
    /// update with at most one active unit exactly as a fixed step (`k` is 0.5 or 1) and
    /// holds deeper trees at `k = 1`.
    Bounded,
    /// The fixed step wherever its update is stable, the step to the target (`k = 1`) where
    /// it is not. An update is *coupled* when it moves its output's value at the newest step
    /// too (a delayed learn, `lag >= 1`, whose gradient overlaps the output's gradient at the
    /// newest step: the same weights serve both decisions, as when a sensation repeats). A
    /// bootstrapped target reads that value, so a coupled update also moves its own target,
    /// and the next update's prediction: it is held at `k <= 1`, as [`StepSize::Bounded`]
    /// holds every update. An uncoupled update alone shrinks its error for `k < 2`: it keeps
    /// the fixed step up to there, and only where `k` would reach 2 takes `k = 1`. With one-hot
    /// inputs a step is coupled only where the sensation at the newest step is the one
    /// learned, so a path that never learns one sensation at two decisions in a row is learned
    /// as with fixed steps while its trees keep `k < 2`. The learners that bootstrap (the
    /// Q-learner, the continual learner's short-term memory) read the next decision's
    /// utilities again after a coupled update ([`Tth::moved_newest`](crate::Tth::moved_newest),
    /// [`Tth::refresh`](crate::Tth::refresh)), so that its bound meets an error that is not
    /// stale, and keep the paper's errors after any other update.
    Stable,
}

/// Every parameter of the engine.
///
/// [`TthConfig::new`] gives the paper's parameters for any number of inputs and outputs, and
/// the `with_*` methods change one parameter each; every field is public too, and TOML files
/// ([`TthConfig::from_toml_str`]) name the fields. `Default` is the paper's imitation network
/// of Fig. 2: four sensations in, four actions out.
///
/// Input encoding matters: the paper's and Ring's tasks feed one-hot inputs (one input at 1,
/// the others 0), and the learning rates of the presets are tuned for that. With multi-hot
/// inputs (several inputs at 1) every active input moves its weights at once, so one step
/// changes an output by about `eta * active * error`; divide the learning rate by the number
/// of active inputs, or learning diverges (a [`TthError::Diverged`] error).
///
/// Long memories need a lower rate too: to carry a cue over `d` steps the network stacks a
/// chain of about `d + 1` units, and along a chain one step moves the output by about
/// `eta * (d + 1) * error`. The paper's `eta = 0.5` suits its one-step contexts; for a delay
/// of `d` start from `0.5 / (d + 1)` (delays 1 to 3 with `eta = 0.125` converge in 13 epochs
/// in `tests/library_user.rs`, while `eta = 0.5` grows 20 units and its outputs run away).
///
/// ```
/// use tth_core::TthConfig;
///
/// let config = TthConfig::new(6, 3).with_learning_rate(0.25);
/// assert_eq!((config.inputs, config.outputs, config.learning_rate), (6, 3, 0.25));
/// let net = config.build()?;
/// assert_eq!(net.inputs(), 6);
/// # Ok::<(), tth_core::TthError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TthConfig {
    /// Number of input units (observations, one-hot sensations in the paper).
    pub inputs: usize,
    /// Number of output units (actions or predictions).
    pub outputs: usize,
    /// A constant extra input with this value, or none (Ring found the net better without).
    pub bias: Option<f64>,
    /// The learning rate `eta`.
    pub learning_rate: f64,
    /// Fixed, normalised, bounded or stable steps.
    pub step_size: StepSize,
    /// When and how units are added.
    pub growth: GrowthConfig,
    /// The largest delay, in steps, of a delayed learn (1 suffices for Q-learning).
    pub max_lag: usize,
    /// The initial weights.
    pub initial_weights: InitialWeights,
    /// The forward kernel.
    pub kernel: KernelChoice,
    /// Linear outputs with squared error (Ring's) or a softmax with cross-entropy.
    pub output: OutputLayer,
    /// When the hierarchy's memory moves a step: every step (Ring's), or only when the input
    /// changes (see [`Clock`]).
    pub clock: Clock,
}

impl Default for TthConfig {
    /// The paper's imitation network (Fig. 2): four sensations, four actions, `eta = 0.5`,
    /// `sigma = 0.3`, the difference test with `Theta = 0.05`, zero initial weights.
    fn default() -> Self {
        TthConfig {
            inputs: 4,
            outputs: 4,
            bias: None,
            learning_rate: 0.5,
            step_size: StepSize::Fixed,
            growth: GrowthConfig::default(),
            max_lag: 1,
            initial_weights: InitialWeights::Zero,
            kernel: KernelChoice::Auto,
            output: OutputLayer::Linear,
            clock: Clock::EveryStep,
        }
    }
}

fn invalid(field: &str, reason: impl Into<String>) -> TthError {
    TthError::InvalidConfig {
        field: field.to_string(),
        reason: reason.into(),
    }
}

fn positive_finite(field: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be a positive number, got {value}"),
        ))
    }
}

impl TthConfig {
    /// The most inputs, and the most outputs, a network may have: unit handles are `u32`, and
    /// a checkpoint's decoded widths are checked against this before anything is sized from
    /// them. Programs put lower limits of their own on what users hand them.
    pub const MAX_WIDTH: usize = 1 << 20;

    /// The largest initial weight range: units are linear, so weights far beyond the scale of
    /// any target only make the first steps diverge (and past about 9e307 the range itself
    /// overflows).
    pub const MAX_INITIAL_RANGE: f64 = 1e3;

    /// The most weights the first layer may have (input width times outputs): each width
    /// alone may be within [`TthConfig::MAX_WIDTH`] and their product still ask for
    /// terabytes (a million by a million is 8 TB of weights before any statistics). About
    /// 16 million weights, with the statistics each keeps, stay under a gigabyte.
    pub const MAX_WEIGHTS: usize = 1 << 24;

    /// The most high-level units a configuration may ask for as its cap.
    pub const MAX_UNITS: usize = 1 << 20;

    /// The most epochs or steps of any count a configuration names: far beyond any run,
    /// low enough that a budget times a few parameters never overflows.
    pub const MAX_COUNT: u64 = 1 << 32;

    /// The paper's parameters (those of `default()`) for `inputs` inputs and `outputs` outputs.
    pub fn new(inputs: usize, outputs: usize) -> Self {
        TthConfig {
            inputs,
            outputs,
            ..TthConfig::default()
        }
    }

    /// The same configuration with learning rate `eta`.
    pub fn with_learning_rate(self, learning_rate: f64) -> Self {
        TthConfig {
            learning_rate,
            ..self
        }
    }

    /// The same configuration with other growth parameters.
    pub fn with_growth(self, growth: GrowthConfig) -> Self {
        TthConfig { growth, ..self }
    }

    /// The same configuration with a constant extra input of value `bias` (or none).
    pub fn with_bias(self, bias: Option<f64>) -> Self {
        TthConfig { bias, ..self }
    }

    /// The same configuration with other initial weights.
    pub fn with_initial_weights(self, initial_weights: InitialWeights) -> Self {
        TthConfig {
            initial_weights,
            ..self
        }
    }

    /// The same configuration with another output layer.
    pub fn with_output(self, output: OutputLayer) -> Self {
        TthConfig { output, ..self }
    }

    /// The same configuration allowing delayed learns of up to `max_lag` steps.
    pub fn with_max_lag(self, max_lag: usize) -> Self {
        TthConfig { max_lag, ..self }
    }

    /// The same configuration with another clock (see [`Clock`]).
    pub fn with_clock(self, clock: Clock) -> Self {
        TthConfig { clock, ..self }
    }

    /// Parses a TOML configuration; missing keys take their defaults, unknown keys are errors.
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let config: TthConfig =
            toml::from_str(text).map_err(|e| TthError::ConfigParse(e.to_string()))?;
        config.validate()?;
        Ok(config)
    }

    /// Checks every parameter's range (in this order: the shape and step, the growth, the
    /// memory and the initial weights; the first one wrong is the error).
    pub fn validate(&self) -> Result<()> {
        self.validate_shape()?;
        self.validate_growth()?;
        self.validate_memory()
    }

    /// The widths, the weights they make, the bias and the learning rate.
    fn validate_shape(&self) -> Result<()> {
        for (field, width) in [("inputs", self.inputs), ("outputs", self.outputs)] {
            if width == 0 {
                return Err(invalid(field, "must be at least 1"));
            }
            if width > Self::MAX_WIDTH {
                return Err(invalid(
                    field,
                    format!("must be at most {}, got {width}", Self::MAX_WIDTH),
                ));
            }
        }
        let weights = self.input_width().saturating_mul(self.outputs);
        if weights > Self::MAX_WEIGHTS {
            return Err(invalid(
                "inputs",
                format!(
                    "{} inputs (with the bias, if any) times {} outputs is {weights} weights, over \
                     the limit of {}",
                    self.input_width(),
                    self.outputs,
                    Self::MAX_WEIGHTS
                ),
            ));
        }
        if let Some(b) = self.bias
            && !b.is_finite()
        {
            return Err(invalid("bias", format!("must be finite, got {b}")));
        }
        positive_finite("learning_rate", self.learning_rate)
    }

    /// The growth's smoothing, its rule's thresholds and its caps.
    fn validate_growth(&self) -> Result<()> {
        let g = &self.growth;
        if !(g.sigma.is_finite() && g.sigma > 0.0 && g.sigma <= 1.0) {
            return Err(invalid(
                "growth.sigma",
                format!("must be in (0, 1], got {}", g.sigma),
            ));
        }
        match g.rule {
            GrowthRule::Never => {}
            GrowthRule::Ratio { theta, epsilon } => {
                positive_finite("growth.rule.theta", theta)?;
                positive_finite("growth.rule.epsilon", epsilon)?;
            }
            GrowthRule::Difference { theta } => {
                if !(theta.is_finite() && theta >= 0.0) {
                    return Err(invalid(
                        "growth.rule.theta",
                        format!("must be a non-negative number, got {theta}"),
                    ));
                }
            }
        }
        if g.max_height == Some(0) {
            return Err(invalid(
                "growth.max_height",
                "must be at least 1 (use rule = never for a fixed network)",
            ));
        }
        if g.max_units.is_some_and(|u| u > Self::MAX_UNITS) {
            return Err(invalid(
                "growth.max_units",
                format!("must be at most {}", Self::MAX_UNITS),
            ));
        }
        if g.max_height.is_some_and(|h| h > Self::MAX_UNITS) {
            return Err(invalid(
                "growth.max_height",
                format!("must be at most {}", Self::MAX_UNITS),
            ));
        }
        Ok(())
    }

    /// The longest lag (with the clock that moves the memory) and the initial weights' range.
    fn validate_memory(&self) -> Result<()> {
        if self.max_lag > 1024 {
            return Err(invalid("max_lag", "must be at most 1024"));
        }
        if self.clock == Clock::InputChanges && self.max_lag > Clock::MAX_LAG_ON_CHANGES {
            return Err(invalid(
                "max_lag",
                format!(
                    "must be at most {} with clock = input_changes, got {}",
                    Clock::MAX_LAG_ON_CHANGES,
                    self.max_lag
                ),
            ));
        }
        if let InitialWeights::Uniform { range, .. } = self.initial_weights
            && !(range.is_finite() && (0.0..=Self::MAX_INITIAL_RANGE).contains(&range))
        {
            return Err(invalid(
                "initial_weights.range",
                format!(
                    "must be a number from 0 to {}, got {range}",
                    Self::MAX_INITIAL_RANGE
                ),
            ));
        }
        Ok(())
    }

    /// The width of the input vector the weights see (inputs plus the bias, if any).
    pub fn input_width(&self) -> usize {
        self.inputs + usize::from(self.bias.is_some())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_defaults_and_errors() {
        let c = TthConfig::from_toml_str("learning_rate = 0.25\n[growth]\nsigma = 0.5\n").unwrap();
        assert_eq!(c.learning_rate, 0.25);
        assert_eq!(c.growth.sigma, 0.5);
        assert_eq!(c.inputs, 4);
        let c = TthConfig::from_toml_str(
            "[growth]\nrule = { ratio = { theta = 1.0, epsilon = 0.1 } }\n",
        )
        .unwrap();
        assert!(matches!(c.growth.rule, GrowthRule::Ratio { .. }));
        assert!(matches!(
            TthConfig::from_toml_str("learning_rat = 0.5"),
            Err(TthError::ConfigParse(_))
        ));
        let e = TthConfig::from_toml_str("learning_rate = -1.0").unwrap_err();
        assert!(e.to_string().contains("learning_rate"), "{e}");
        let e = TthConfig::from_toml_str("[growth]\nsigma = 2.0").unwrap_err();
        assert!(e.to_string().contains("growth.sigma"), "{e}");
    }
}
