//! A TTH and how it learns ([`TthSetup`]): the published parameters of each benchmark, the
//! engine's variants on Ring's Reber experiment, and the setup each [`ReberReading`] gives.

use super::error::SequenceError;
use super::gap::GapTask;
use super::learner::{GrowthGate, Targets, TthLearner};
use super::reading::ReberReading;
use super::reber::SYMBOLS;
use tth_core::{
    GrowthRule, OutputLayer, Preset, StatisticsMode, TthConfig, UnitsPerStep, UpdateMode,
};

/// The learning rate of [`TthSetup::reber_softmax`].
pub const SOFTMAX_REBER_ETA: f64 = 0.4;

/// The parameters of [`TthSetup::reber_surprise`], chosen together on seeds 101-140 by
/// `cargo run --release --example reber_surprise` (the lowest mean strings with all 40 runs
/// solved and 128 of 128 fresh strings in every run): the learning rate, sigma, the ratio
/// test's Theta (epsilon stays Ring's 0.1) and the gate's rank.
pub const SURPRISE_REBER: SurpriseParameters = SurpriseParameters {
    eta: 0.4,
    sigma: 0.16,
    theta: 0.6,
    rank: 2,
};

/// The parameters of a softmax TTH whose growth is gated by its own surprise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurpriseParameters {
    pub eta: f64,
    pub sigma: f64,
    pub theta: f64,
    pub rank: usize,
}
/// A TTH and how it learns.
#[derive(Debug, Clone, PartialEq)]
pub struct TthSetup {
    pub config: TthConfig,
    pub update: UpdateMode,
    /// What the outputs learn towards.
    pub targets: Targets,
    /// When the learner may add units ([`GrowthGate::Always`]: whenever the test passes).
    pub gate: GrowthGate,
}

impl TthSetup {
    /// The default for the Reber grammar: Ring's stated reading ([`ReberReading::ring_stated`]),
    /// his parameters and linear outputs, learning towards the symbol that came.
    pub fn reber() -> TthSetup {
        ReberReading::ring_stated().setup(0)
    }

    /// A variant of the engine on Ring's stated reading: the same task and parameters with a
    /// softmax output layer learned by cross-entropy ([`OutputLayer::Softmax`]), at the
    /// learning rate [`SOFTMAX_REBER_ETA`] (chosen on seeds 101-130 by
    /// `cargo run --release --example reber_outputs`).
    pub fn reber_softmax() -> TthSetup {
        let mut setup = TthSetup::reber();
        setup.config.output = OutputLayer::Softmax;
        setup.config.learning_rate = SOFTMAX_REBER_ETA;
        setup
    }

    /// A variant on Ring's stated reading: softmax outputs (cross-entropy) and growth only at
    /// steps where the symbol that came was outside the learner's `rank` most active outputs
    /// ([`GrowthGate::Surprised`]), with the learning rate and growth thresholds of `p`
    /// (softmax errors are not the linear outputs' for which Ring chose his). The same task,
    /// criterion and cap; no legal set is consulted in training.
    pub fn reber_surprise_with(p: SurpriseParameters) -> TthSetup {
        let mut setup = TthSetup::reber_softmax();
        setup.config.learning_rate = p.eta;
        setup.config.growth.sigma = p.sigma;
        if let GrowthRule::Ratio { epsilon, .. } = setup.config.growth.rule {
            setup.config.growth.rule = GrowthRule::Ratio {
                theta: p.theta,
                epsilon,
            };
        }
        setup.gate = GrowthGate::Surprised { rank: p.rank };
        setup
    }

    /// [`TthSetup::reber_surprise_with`] at the chosen [`SURPRISE_REBER`].
    pub fn reber_surprise() -> TthSetup {
        TthSetup::reber_surprise_with(SURPRISE_REBER)
    }

    /// Ring's Reber parameters exactly as published ([`Preset::Reber`], online), learning
    /// towards the symbol that came.
    pub fn reber_published() -> TthSetup {
        TthSetup {
            config: Preset::Reber.config(SYMBOLS.len(), SYMBOLS.len()),
            update: UpdateMode::Online,
            targets: Targets::Observed,
            gate: GrowthGate::Always,
        }
    }

    /// The gap tasks: [`Preset::Gap`] (eta 1.5) with updates averaged over each sequence and
    /// applied at its end. Online updates at eta 1.5 diverge: along a chain of units the
    /// output moves by about `eta * (depth + 1) * delta` in one step, and a gap of `n` needs a
    /// chain `n` deep. Averaging divides the step by the sequence's length (12 steps up to
    /// gap 10, `gap + 2` beyond), which keeps Ring's eta and is stable for every gap tried.
    pub fn gap(task: GapTask) -> TthSetup {
        TthSetup {
            config: Preset::Gap.config(task.alphabet(), task.alphabet()),
            update: UpdateMode::PerSequenceMean,
            targets: Targets::Observed,
            gate: GrowthGate::Always,
        }
    }

    /// The embedded Reber grammar (nothing published): Ring's Reber parameters without the
    /// unit cap, reset after each string.
    pub fn embedded_reber() -> TthSetup {
        let mut config = Preset::Reber.config(SYMBOLS.len(), SYMBOLS.len());
        config.growth.max_units = None;
        TthSetup {
            config,
            update: UpdateMode::Online,
            targets: Targets::Observed,
            gate: GrowthGate::Always,
        }
    }

    /// The parameters, in words, for reports.
    pub fn describe(&self) -> String {
        let c = &self.config;
        let g = &c.growth;
        let rule = match g.rule {
            GrowthRule::Never => "no growth".to_string(),
            GrowthRule::Ratio { theta, epsilon } => {
                format!("ratio test Theta {theta} epsilon {epsilon}")
            }
            GrowthRule::Difference { theta } => format!("difference test Theta {theta}"),
        };
        let cap = g
            .max_units
            .map_or("no cap".to_string(), |n| format!("cap {n} units"));
        let stats = match g.statistics {
            StatisticsMode::EveryStep => "every-step statistics",
            StatisticsMode::ActiveOnly => "active-only statistics",
            StatisticsMode::OnChange => "on-change statistics",
        };
        let per_step = match g.units_per_step {
            UnitsPerStep::OnePerUnit => "one unit per unit and step",
            UnitsPerStep::EveryWeight => "a unit on every passing weight",
        };
        let targets = match self.targets {
            Targets::Observed => "targets on the symbol that came",
            Targets::LegalSet => "targets 1 on every legal successor",
            Targets::LegalShare => "targets 1/k on each of k legal successors",
        };
        let initial = match c.initial_weights {
            tth_core::InitialWeights::Zero => "zero initial weights".to_string(),
            tth_core::InitialWeights::Uniform { range, .. } => {
                format!("initial weights uniform in +-{range}")
            }
        };
        let update = match self.update {
            UpdateMode::Online => "online updates",
            UpdateMode::PerSequence => "updates summed per sequence",
            UpdateMode::PerSequenceMean => "updates averaged per sequence",
        };
        let output = match c.output {
            OutputLayer::Linear => "linear outputs (squared error)",
            OutputLayer::Softmax => "softmax outputs (cross-entropy)",
        };
        let gate = match self.gate {
            GrowthGate::Always => String::new(),
            GrowthGate::Surprised { rank } => format!(
                ", growth only when the symbol that came was not among the {rank} most active outputs"
            ),
        };
        format!(
            "eta {}, sigma {}, {rule}, {cap}, {per_step}, {stats}, {update}, {output}, {targets}, \
             {initial}{gate}",
            c.learning_rate, g.sigma
        )
    }

    pub(super) fn learner(&self) -> Result<TthLearner, SequenceError> {
        Ok(
            TthLearner::with_targets(self.config.build()?, self.update, self.targets)
                .with_gate(self.gate),
        )
    }
}

impl ReberReading {
    /// The TTH of a run with `seed` (the seed draws the random initial weights, if any).
    pub fn setup(&self, seed: u64) -> TthSetup {
        let mut setup = TthSetup::reber_published();
        let config = &mut setup.config;
        config.growth.rule = self.test.rule();
        config.growth.units_per_step = self.units_per_step;
        config.initial_weights = self.initial_weights(seed);
        setup.targets = self.targets;
        setup
    }

    /// As [`setup`](ReberReading::setup), with the engine's softmax output layer (cross-entropy)
    /// at its own learning rate ([`TthSetup::reber_softmax`]).
    pub fn with_softmax(&self, seed: u64) -> TthSetup {
        let mut setup = self.setup(seed);
        let softmax = TthSetup::reber_softmax().config;
        setup.config.output = softmax.output;
        setup.config.learning_rate = softmax.learning_rate;
        setup
    }

    /// As [`setup`](ReberReading::setup), with the softmax outputs and surprise-gated growth
    /// of [`TthSetup::reber_surprise`]: its eta, sigma and ratio test replace the reading's
    /// growth test; the targets, criterion, units per step and initial weights stay the
    /// reading's.
    pub fn with_surprise(&self, seed: u64) -> TthSetup {
        let mut setup = TthSetup::reber_surprise();
        setup.config.growth.units_per_step = self.units_per_step;
        setup.config.initial_weights = self.initial_weights(seed);
        setup.targets = self.targets;
        setup
    }
}
